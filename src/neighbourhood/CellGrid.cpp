#include "neighbourhood/CellGrid.hpp"

#include "core/FatalError.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace isph
{

void CellGrid::fit(const std::vector<Vector>& positions, scalar cellSize)
{
    if (!(cellSize > 0))
    {
        throw FatalError("cell size must be positive");
    }
    Vector lo = Vector::Constant(std::numeric_limits<scalar>::max());
    Vector hi = Vector::Constant(std::numeric_limits<scalar>::lowest());
    for (const Vector& r : positions)
    {
        if (!r.allFinite())
        {
            throw FatalError("a particle position is not finite (NaN or infinity)");
        }
        lo = lo.cwiseMin(r);
        hi = hi.cwiseMax(r);
    }
    if (positions.empty())
    {
        lo.setZero();
        hi.setZero();
    }
    origin_ = lo.array() - cellSize;
    invCell_ = 1 / cellSize;
    cellCount_ = 1;
    for (int d = 0; d < dim; ++d)
    {
        n_[d] = static_cast<long>(std::floor((hi[d] - origin_[d]) * invCell_)) + 2;
        end_[d] = origin_[d] + static_cast<scalar>(n_[d]) * cellSize;
        cellCount_ *= static_cast<std::size_t>(n_[d]);
    }
    if (cellCount_ > std::size_t(1) << 31)
    {
        throw FatalError("neighbour grid would need " + std::to_string(cellCount_) +
                         " cells: particles are spread far beyond the kernel radius "
                         "(set a domain in system/particleSetupDict to remove escaping particles)");
    }
}

std::array<long, dim> CellGrid::cellCoordinates(const Vector& r) const
{
    std::array<long, dim> c{};
    for (int d = 0; d < dim; ++d)
    {
        c[d] = static_cast<long>((r[d] - origin_[d]) * invCell_);
    }
    return c;
}

std::size_t CellGrid::linearIndex(const std::array<long, dim>& c) const
{
    std::size_t index = 0;
    for (int d = dim - 1; d >= 0; --d)
    {
        index = index * static_cast<std::size_t>(n_[d]) + static_cast<std::size_t>(c[d]);
    }
    return index;
}

bool CellGrid::inside(const std::array<long, dim>& c) const
{
    for (int d = 0; d < dim; ++d)
    {
        if (c[d] < 0 || c[d] >= n_[d])
            return false;
    }
    return true;
}

std::size_t CellGrid::cellOf(const Vector& r) const
{
    return linearIndex(cellCoordinates(r));
}

void CellGrid::sortByCell(const std::vector<Vector>& positions, std::vector<std::size_t>& order,
                          std::vector<std::size_t>& cellStart) const
{
    const std::size_t n = positions.size();
    std::vector<std::size_t> cell(n);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
    {
        cell[i] = cellOf(positions[i]);
    }
    cellStart.assign(cellCount_ + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        ++cellStart[cell[i] + 1];
    }
    for (std::size_t c = 0; c < cellCount_; ++c)
    {
        cellStart[c + 1] += cellStart[c];
    }
    std::vector<std::size_t> next(cellStart.begin(), cellStart.end() - 1);
    order.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        order[next[cell[i]]++] = i;
    }
}

} // namespace isph
