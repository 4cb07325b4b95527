#pragma once
// Pair lists: the neighbours j of each particle i within the search radius
// (i itself excluded), in ascending j.  Rows are stored chunk by chunk (256
// consecutive rows contiguous, in the buffer of the thread that wrote them).  Built once a step
// from a cell-sorted particle set and reused by every sweep of that step; sweeps recompute
// distances, so a list built with a skin stays valid while no particle has moved more than half the
// skin.
#include "core/Types.hpp"
#include "neighbourhood/CellGrid.hpp"

#include <cstdint>
#include <vector>

namespace isph
{

struct ParticleSet;

class NeighbourList
{
public:
    NeighbourList() = default;
    // A copy points its rows at its own buffers (chunkBase_ holds pointers).
    NeighbourList(const NeighbourList& other) { *this = other; }
    NeighbourList& operator=(const NeighbourList& other);
    NeighbourList(NeighbourList&&) noexcept = default;
    NeighbourList& operator=(NeighbourList&&) noexcept = default;

    // Sorts `particles` by cell (reordering every field) and lists, for each
    // fluid particle and each wall particle (dummy too with dummyRows) with
    // fluid in its adjacent cells, its neighbours within `radius`.  Rows of
    // the others are empty: dummy particles need none, and a solid particle
    // no fluid particle reaches is dry whatever it sums.
    void build(ParticleSet& particles, scalar radius, bool dummyRows = false);

    // This list as the pairs of `from` closer than `radius` at `position`
    // (squared distance below radius^2), in the same rows and the same
    // order; no grid of its own (applyLastOrder is not for it).  The sweeps
    // of a step that all run at one set of positions walk it instead of the
    // list with its skin: their test "inside the support?" is then always
    // true, where on the skinned list it failed for a random 30 % of the
    // pairs and the branch was mispredicted (ProjectionStep.cpp).
    void keepWithin(const NeighbourList& from, const std::vector<Vector>& position, scalar radius);

    std::size_t size() const { return rowCount_.size(); }
    scalar radius() const { return radius_; }

    // Neighbours of i: [begin(i), end(i)).
    const std::int32_t* begin(std::size_t i) const
    {
        return chunkBase_[i / chunkRows] + rowStart_[i];
    }
    const std::int32_t* end(std::size_t i) const { return begin(i) + rowCount_[i]; }
    std::size_t count(std::size_t i) const { return rowCount_[i]; }
    std::size_t pairCount() const { return pairCount_; }

    // Reorders a per-particle array the way the last build reordered the
    // particles (for state kept outside the ParticleSet).
    template <class T> void applyLastOrder(std::vector<T>& field) const
    {
        std::vector<T> out(order_.size());
        for (std::size_t i = 0; i < order_.size(); ++i)
            out[i] = field[order_[i]];
        field.swap(out);
    }

    // Bytes held, for the memory report.
    std::size_t bytes() const;

private:
    // Writes the rows: bound(i) at least row i's length, fill(i, out) writes
    // row i from out and returns its length (NeighbourList.cpp).
    // expected: about how many pairs (NeighbourList.cpp sizes the buffers by it).
    template <class Bound, class Fill>
    void buildRows(std::size_t n, std::size_t expected, Bound&& bound, Fill&& fill);
    static constexpr std::size_t chunkRows = 256;
    struct ChunkSource
    {
        std::size_t thread;
        std::size_t start;
    };

    scalar radius_ = 0;
    CellGrid grid_;
    std::vector<std::size_t> order_;
    std::vector<std::size_t> cellStart_;
    std::vector<std::uint32_t> fluidBefore_;
    std::vector<std::uint8_t> rowKept_;
    // The rows, in the buffers of the threads that wrote them, kept from step
    // to step so that a step allocates nothing once they have grown; row i
    // starts rowStart_[i] after its chunk's first row.
    std::vector<std::vector<std::int32_t>> rowBuffers_;
    std::vector<std::size_t> threadUsed_; // the last build's entries in each buffer
    std::vector<ChunkSource> chunkSource_;
    std::vector<const std::int32_t*> chunkBase_;
    std::vector<std::uint32_t> rowStart_;
    std::vector<std::uint32_t> rowCount_;
    std::size_t pairCount_ = 0;
};

} // namespace isph
