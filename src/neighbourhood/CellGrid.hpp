#pragma once
// A uniform grid of cells of side >= the search radius over the particles'
// bounding box.  Particles sorted by cell sit contiguously, so a neighbour
// query visits the 3^dim surrounding cells and nothing else (no O(N^2)).
#include "core/Types.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace isph
{

class CellGrid
{
public:
    // Fits the grid to the positions' bounding box with cells of side cellSize.
    void fit(const std::vector<Vector>& positions, scalar cellSize);

    std::size_t cellCount() const { return cellCount_; }
    std::size_t cellOf(const Vector& r) const;
    std::array<long, dim> cellCoordinates(const Vector& r) const;
    std::size_t linearIndex(const std::array<long, dim>& c) const;
    bool inside(const std::array<long, dim>& c) const;
    // c with each coordinate moved into the grid's range: the nearest cell.
    std::array<long, dim> clamped(std::array<long, dim> c) const
    {
        for (int d = 0; d < dim; ++d)
            c[d] = std::clamp(c[d], 0L, n_[d] - 1);
        return c;
    }
    // Whether r lies in the grid's cells: the fitted box grown by one cell
    // on every side, so a position outside is farther than a cell from
    // every fitted one.
    bool contains(const Vector& r) const
    {
        return (r.array() >= origin_.array()).all() && (r.array() < end_.array()).all();
    }

    // Calls f(index) with the linear index of each of the 3^dim cells round
    // `centre` that lie inside the grid (with Reach: the (2 Reach + 1)^dim
    // cells within Reach cells of it).
    template <long Reach = 1, class F>
    void forEachCellIndexAround(const std::array<long, dim>& centre, F&& f) const
    {
        std::array<long, dim> k{};
        k.fill(-Reach);
        while (true)
        {
            std::array<long, dim> cell{};
            for (int d = 0; d < dim; ++d)
                cell[d] = centre[d] + k[d];
            if (inside(cell))
                f(linearIndex(cell));
            int d = 0;
            while (d < dim && k[d] == Reach)
                k[d++] = -Reach;
            if (d == dim)
                return;
            ++k[d];
        }
    }

    // Calls f(first, last) with the sorted index range [cellStart[cell],
    // cellStart[cell + 1]) of each of the 3^dim cells round `centre` that lie
    // inside the grid (the neighbour search of a point against sorted points).
    template <class F>
    void forEachCellAround(const std::array<long, dim>& centre,
                           const std::vector<std::size_t>& cellStart, F&& f) const
    {
        forEachCellIndexAround(centre, [&](std::size_t index)
                               { f(cellStart[index], cellStart[index + 1]); });
    }

    // Sort order of the positions by cell (stable counting sort) and the first
    // sorted index of every cell (cellStart has cellCount()+1 entries).
    void sortByCell(const std::vector<Vector>& positions, std::vector<std::size_t>& order,
                    std::vector<std::size_t>& cellStart) const;

private:
    Vector origin_ = Vector::Zero();
    Vector end_ = Vector::Zero(); // origin_ + n_ cells
    scalar invCell_ = 1;
    std::array<long, dim> n_{};
    std::size_t cellCount_ = 0;
};

} // namespace isph
