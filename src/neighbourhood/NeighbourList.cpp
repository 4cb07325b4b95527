#include "neighbourhood/NeighbourList.hpp"

#include "particles/ParticleSet.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <omp.h>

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

} // namespace

// Rows written in one parallel pass: each chunk of rows goes to the buffer of
// the thread that takes it and stays there (no second pass, no copy).  A
// row's candidates are visited once (the distance of each is computed once);
// writing every candidate and advancing over the kept ones needs room for
// them all, which bound(i) gives.  The rows and their contents are those of a
// serial build, whatever thread took which chunk.
//
// The buffers are sized here, before the parallel region, for a share of `expected`
// pairs each with a quarter to spare: a buffer grown inside the parallel
// region comes from its thread's allocator arena, and the blocks it leaves
// there stay resident (growing them there raised the resident memory of the
// 80 000-particle dam break from 1.61 to 1.83 kB a particle).
template <class Bound, class Fill>
void NeighbourList::buildRows(std::size_t n, std::size_t expected, Bound&& bound, Fill&& fill)
{
    const std::size_t chunks = (n + chunkRows - 1) / chunkRows;
    rowStart_.resize(n);
    rowCount_.resize(n);
    chunkSource_.resize(chunks);
    const auto threads = static_cast<std::size_t>(std::max(1, omp_get_max_threads()));
    if (rowBuffers_.size() < threads)
        rowBuffers_.resize(threads);
    threadUsed_.assign(threads, 0);
    const std::size_t share = expected / threads + expected / (4 * threads) + 4096;
    for (std::size_t t = 0; t < threads; ++t)
        if (rowBuffers_[t].size() < share)
            rowBuffers_[t].resize(share);
    std::size_t pairs = 0;
#pragma omp parallel reduction(+ : pairs)
    {
        const auto thread = static_cast<std::size_t>(omp_get_thread_num());
        std::vector<std::int32_t>& buffer = rowBuffers_[thread];
        std::size_t used = 0;
#pragma omp for schedule(dynamic, 1)
        for (std::size_t c = 0; c < chunks; ++c)
        {
            chunkSource_[c] = {thread, used};
            const std::size_t chunkStart = used;
            const std::size_t last = std::min(n, (c + 1) * chunkRows);
            for (std::size_t i = c * chunkRows; i < last; ++i)
            {
                const std::size_t room = bound(i);
                if (used + room > buffer.size()) // more than its share: rare
                    buffer.resize(used + room + buffer.size() / 4);
                const std::size_t k = fill(i, buffer.data() + used);
                rowStart_[i] = static_cast<std::uint32_t>(used - chunkStart);
                rowCount_[i] = static_cast<std::uint32_t>(k);
                used += k;
            }
        }
        pairs += used;
        threadUsed_[thread] = used;
    }
    // A buffer more than twice its share of this build (a first build's
    // estimate too high, or a thread that once took more than its share) is
    // cut back to the share with a quarter to spare.
    const std::size_t keep = pairs / threads + pairs / (4 * threads) + 4096;
    for (std::size_t t = 0; t < threads; ++t)
        if (rowBuffers_[t].size() > 2 * keep && threadUsed_[t] <= keep)
        {
            rowBuffers_[t].resize(keep);
            rowBuffers_[t].shrink_to_fit();
        }
    // The buffers no longer grow: the chunks' first rows can be pointed at.
    chunkBase_.resize(chunks);
    for (std::size_t c = 0; c < chunks; ++c)
        chunkBase_[c] = rowBuffers_[chunkSource_[c].thread].data() + chunkSource_[c].start;
    pairCount_ = pairs;
}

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

    // A row's candidates: the particles of its adjacent rows of cells.
    const auto candidates = [&](std::size_t i)
    {
        std::size_t k = 0;
        forEachAdjacentRow(grid_, cellStart_, grid_.cellCoordinates(pos[i]), nx,
                           [&](std::size_t first, std::size_t last) { k += last - first; });
        return k;
    };
    rowKept_.assign(n, 0);
    // The pairs to expect: the last build's, or on the first the candidates
    // times the part of the adjacent cells the search sphere fills (pi/9 in
    // 2D, 4 pi/81 in 3D) for particles spread evenly.
    std::size_t expected = pairCount_;
    if (expected == 0)
    {
        std::size_t all = 0;
#pragma omp parallel for schedule(static) reduction(+ : all)
        for (std::size_t i = 0; i < n; ++i)
            if (needsRow(i))
                all += candidates(i);
        const double pi = 3.14159265358979;
        const double part = dim == 2 ? pi / 9 : 4 * pi / 81;
        expected = static_cast<std::size_t>(part * static_cast<double>(all));
    }
    buildRows(
        n, expected,
        [&](std::size_t i)
        {
            rowKept_[i] = needsRow(i) ? 1 : 0;
            return rowKept_[i] ? candidates(i) : 0;
        },
        [&](std::size_t i, std::int32_t* out)
        {
            if (!rowKept_[i])
                return std::size_t(0);
            // Each candidate is written to the next free slot, which only a
            // neighbour then claims.
            std::int32_t* const first = out;
            visit(i,
                  [&](std::size_t j, std::size_t keep)
                  {
                      *out = static_cast<std::int32_t>(j);
                      out += keep;
                  });
            return static_cast<std::size_t>(out - first);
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
        from.size(),
        pairCount_ > 0 ? pairCount_
                       : static_cast<std::size_t>(static_cast<double>(from.pairCount()) *
                                                  std::pow(radius / from.radius(), dim)),
        [&](std::size_t i) { return from.count(i); },
        [&](std::size_t i, std::int32_t* out)
        {
            std::int32_t* const first = out;
            for (const std::int32_t* it = from.begin(i); it != from.end(i); ++it)
            {
                *out = *it;
                out += inside(i, *it);
            }
            return static_cast<std::size_t>(out - first);
        });
}

NeighbourList& NeighbourList::operator=(const NeighbourList& other)
{
    if (this == &other)
        return *this;
    radius_ = other.radius_;
    grid_ = other.grid_;
    order_ = other.order_;
    cellStart_ = other.cellStart_;
    fluidBefore_ = other.fluidBefore_;
    rowKept_ = other.rowKept_;
    rowBuffers_ = other.rowBuffers_;
    threadUsed_ = other.threadUsed_;
    chunkSource_ = other.chunkSource_;
    rowStart_ = other.rowStart_;
    rowCount_ = other.rowCount_;
    pairCount_ = other.pairCount_;
    chunkBase_.resize(chunkSource_.size());
    for (std::size_t c = 0; c < chunkSource_.size(); ++c)
        chunkBase_[c] = rowBuffers_[chunkSource_[c].thread].data() + chunkSource_[c].start;
    return *this;
}

std::size_t NeighbourList::bytes() const
{
    std::size_t rows = 0;
    for (const auto& buffer : rowBuffers_)
        rows += buffer.capacity() * sizeof(std::int32_t);
    return order_.capacity() * sizeof(std::size_t) + cellStart_.capacity() * sizeof(std::size_t) +
           rowStart_.capacity() * sizeof(std::uint32_t) +
           rowCount_.capacity() * sizeof(std::uint32_t) +
           chunkSource_.capacity() * sizeof(ChunkSource) +
           chunkBase_.capacity() * sizeof(const std::int32_t*) + rows +
           fluidBefore_.capacity() * sizeof(std::uint32_t) + rowKept_.capacity();
}

} // namespace isph
