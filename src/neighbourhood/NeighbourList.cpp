#include "neighbourhood/NeighbourList.hpp"

#include "particles/ParticleSet.hpp"

#include <algorithm>
#include <array>

namespace isph
{

namespace
{
// Calls f(first, last) for the particles [first, last) of each row of
// adjacent cells round `centre`.  Cells are numbered x fastest, so the three
// cells x-1, x, x+1 of a row hold one contiguous range of the sorted
// particles: 3^(dim-1) ranges instead of 3^dim cells, visited in the same
// order as cell by cell.
template <class F>
void forEachAdjacentRow(const CellGrid& grid, const std::vector<std::size_t>& cellStart,
                        const std::array<long, dim>& centre, long nx, F&& f)
{
    constexpr int rows = dim == 2 ? 3 : 9;
    const long x0 = std::max(centre[0] - 1, 0L);
    const long x1 = std::min(centre[0] + 1, nx - 1);
    std::array<long, dim> c{};
    for (int k = 0; k < rows; ++k)
    {
        int code = k;
        for (int d = 1; d < dim; ++d)
        {
            c[d] = centre[d] + (code % 3) - 1;
            code /= 3;
        }
        c[0] = x0;
        if (!grid.inside(c))
            continue;
        const std::size_t cell = grid.linearIndex(c);
        f(cellStart[cell], cellStart[cell + static_cast<std::size_t>(x1 - x0) + 1]);
    }
}

// Rows written in place in two parallel passes, without per-thread buffers:
// count(i) gives row i's length, the lengths are summed into `offsets`, then
// fill(i, first, last) writes row i into [first, last).
template <class Count, class Fill>
void buildRows(std::size_t n, std::vector<std::size_t>& offsets,
               std::vector<std::int32_t>& neighbours, Count&& count, Fill&& fill)
{
    offsets.assign(n + 1, 0);
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i)
        offsets[i + 1] = count(i);
    for (std::size_t i = 0; i < n; ++i)
        offsets[i + 1] += offsets[i];
    neighbours.resize(offsets[n]);
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i)
        fill(i, neighbours.data() + offsets[i], neighbours.data() + offsets[i + 1]);
}
} // namespace

void NeighbourList::build(ParticleSet& particles, scalar radius, bool dummyRows)
{
    radius_ = radius;
    grid_.fit(particles.position, radius);
    grid_.sortByCell(particles.position, order_, cellStart_);
    particles.reorder(order_);

    const std::size_t n = particles.size();
    const scalar r2max = radius * radius;
    const auto& pos = particles.position;
    const auto& type = particles.type;
    const auto dummy = static_cast<std::uint8_t>(ParticleType::dummy);

    // Cells along x: the step in linear index from one row of cells to the next.
    std::array<long, dim> nextRow{};
    nextRow[1] = 1;
    const auto nx = static_cast<long>(grid_.linearIndex(nextRow) - grid_.linearIndex({}));
    // Every candidate of the adjacent cells is handed on with keep = 1 if it
    // is a neighbour, 0 if not: about two in three candidates are not, at
    // random in a flowing cloud, where a branch on it is mispredicted (the
    // build took twice as long at t = 0.32 s of the dam break as on the
    // start lattice, with the same instructions).
    auto visit = [&](std::size_t i, auto&& onCandidate)
    {
        const Vector ri = pos[i];
        forEachAdjacentRow(grid_, cellStart_, grid_.cellCoordinates(ri), nx,
                           [&](std::size_t first, std::size_t last)
                           {
                               for (std::size_t j = first; j < last; ++j)
                               {
                                   const std::size_t keep =
                                       static_cast<std::size_t>(j != i) &
                                       static_cast<std::size_t>((ri - pos[j]).squaredNorm() <
                                                                r2max);
                                   onCandidate(j, keep);
                               }
                           });
    };

    // A wall or dummy particle with no fluid in its adjacent cells gets no
    // row: no fluid particle reaches it, so nothing it would sum matters
    // (it is dry, P = 0, either way: its density from its own kernel value
    // alone is further below the free-surface threshold than with its solid
    // neighbours).  In a 3D tank most of the solid is dry; its rows were most
    // of the pairs.  fluidBefore[j]: the fluid particles among the sorted
    // [0, j), so that a range of cells holds fluid iff the count grows over it.
    fluidBefore_.resize(n + 1);
    fluidBefore_[0] = 0;
    for (std::size_t i = 0; i < n; ++i)
        fluidBefore_[i + 1] = fluidBefore_[i] + (isFluid(type[i]) ? 1 : 0);
    const auto needsRow = [&](std::size_t i)
    {
        if (isFluid(type[i]))
            return true;
        if (!dummyRows && type[i] == dummy)
            return false;
        bool wet = false;
        forEachAdjacentRow(grid_, cellStart_, grid_.cellCoordinates(pos[i]), nx,
                           [&](std::size_t first, std::size_t last)
                           { wet = wet || fluidBefore_[last] > fluidBefore_[first]; });
        return wet;
    };

    rowKept_.assign(n, 0);
    buildRows(
        n, offsets_, neighbours_,
        [&](std::size_t i)
        {
            if (!needsRow(i))
                return std::size_t(0);
            rowKept_[i] = 1;
            std::size_t k = 0;
            visit(i, [&](std::size_t, std::size_t keep) { k += keep; });
            return k;
        },
        [&](std::size_t i, std::int32_t* out, std::int32_t* const rowEnd)
        {
            if (!rowKept_[i])
                return;
            // Each candidate is written to the next free slot, which only a
            // neighbour then claims; the row's last slot is followed by the
            // next row's, another thread's, so nothing is written once the
            // row is full.
            visit(i,
                  [&](std::size_t j, std::size_t keep)
                  {
                      if (out != rowEnd)
                          *out = static_cast<std::int32_t>(j);
                      out += keep;
                  });
        });
}

void NeighbourList::keepWithin(const NeighbourList& from, const std::vector<Vector>& position,
                               scalar radius)
{
    radius_ = radius;
    const scalar r2max = radius * radius;
    // Counted and written without a branch on the distance (the index is
    // written at every pair and kept by advancing over it): the same
    // unpredictable test this list is there to take out of the sweeps.
    const auto inside = [&](std::size_t i, std::int32_t j)
    {
        return static_cast<std::size_t>(
            (position[i] - position[static_cast<std::size_t>(j)]).squaredNorm() < r2max);
    };
    buildRows(
        from.size(), offsets_, neighbours_,
        [&](std::size_t i)
        {
            std::size_t k = 0;
            for (const std::int32_t* it = from.begin(i); it != from.end(i); ++it)
                k += inside(i, *it);
            return k;
        },
        [&](std::size_t i, std::int32_t* out, std::int32_t* const rowEnd)
        {
            // The row stops when it is full: no write reaches the next row.
            for (const std::int32_t* it = from.begin(i); it != from.end(i) && out != rowEnd; ++it)
            {
                *out = *it;
                out += inside(i, *it);
            }
        });
}

std::size_t NeighbourList::bytes() const
{
    return order_.capacity() * sizeof(std::size_t) + cellStart_.capacity() * sizeof(std::size_t) +
           offsets_.capacity() * sizeof(std::size_t) +
           neighbours_.capacity() * sizeof(std::int32_t) +
           fluidBefore_.capacity() * sizeof(std::uint32_t) + rowKept_.capacity();
}

} // namespace isph
