#include "postProcessing/SurgeFront.hpp"

#include "core/FatalError.hpp"
#include "neighbourhood/CellGrid.hpp"

#include <array>
#include <cmath>

namespace isph
{

std::vector<int> countFluidNeighbours(const ParticleSet& particles, scalar radius)
{
    if (!(radius > 0))
        throw FatalError("surge front: the neighbour radius must be positive");
    std::vector<std::size_t> fluid;
    std::vector<Vector> positions;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (isFluid(particles.type[i]))
        {
            fluid.push_back(i);
            positions.push_back(particles.position[i]);
        }
    }
    std::vector<int> count(particles.size(), 0);
    if (positions.empty())
        return count;

    CellGrid grid;
    grid.fit(positions, radius);
    std::vector<std::size_t> order, cellStart;
    grid.sortByCell(positions, order, cellStart);

    const scalar r2 = radius * radius;
    for (std::size_t k = 0; k < positions.size(); ++k)
    {
        const Vector& r = positions[k];
        const std::array<long, dim> c = grid.cellCoordinates(r);
        int n = 0;
        // The 3^dim cells around k's cell.
        std::array<long, dim> offset{};
        offset.fill(-1);
        while (true)
        {
            std::array<long, dim> cc{};
            for (int d = 0; d < dim; ++d)
                cc[d] = c[d] + offset[d];
            if (grid.inside(cc))
            {
                const std::size_t cell = grid.linearIndex(cc);
                for (std::size_t s = cellStart[cell]; s < cellStart[cell + 1]; ++s)
                {
                    const std::size_t j = order[s];
                    if (j != k && (positions[j] - r).squaredNorm() <= r2)
                        ++n;
                }
            }
            int d = 0;
            while (d < dim && ++offset[d] > 1)
                offset[d++] = -1;
            if (d == dim)
                break;
        }
        count[fluid[k]] = n;
    }
    return count;
}

SurgeFront findSurgeFront(const ParticleSet& particles, const SurgeFrontOptions& options)
{
    if (options.minNeighbours < 0)
        throw FatalError("surge front: minNeighbours must not be negative");
    if (!std::isnan(options.lineZ) && !(options.lineWidth > 0))
        throw FatalError("surge front: the line's width must be positive");
    const std::vector<int> count = countFluidNeighbours(particles, options.radius);
    SurgeFront front;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (!isFluid(particles.type[i]))
            continue;
        ++front.fluid;
        if (count[i] < options.minNeighbours)
            continue;
        ++front.mainBody;
        if (dim == 3 && !std::isnan(options.lineZ) &&
            std::abs(particles.position[i][dim - 1] - options.lineZ) > 0.5 * options.lineWidth)
            continue;
        const scalar x = particles.position[i][0] + options.offset;
        if (!front.found || x > front.x)
        {
            front.found = true;
            front.x = x;
            front.index = i;
        }
    }
    return front;
}

} // namespace isph
