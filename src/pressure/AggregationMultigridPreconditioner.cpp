#include "pressure/AggregationMultigridPreconditioner.hpp"

#include "core/BranchFree.hpp"
#include "core/TeamBarrier.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace isph
{

namespace
{
// A coupling counts for pairing when it is at least this fraction of the
// node's strongest one (the classical strength threshold).
constexpr scalar strongCoupling = 0.25;
// Levels coarsen until the coarsest is small enough for a dense Cholesky
// factorisation, or stop when a pass no longer halves the unknowns.
constexpr std::size_t maxLevels = 25;
// (Dense Cholesky of n unknowns costs n^3/3 a step: 400 is about 2e7 flops.)
constexpr std::size_t maxDenseSize = 400;
constexpr int coarsestSweeps = 20;
// Levels with at least this many unknowns are smoothed by the whole team.
// At 5 000 fluid particles the level below the finest has about 1 300
// unknowns, which one thread smoothed while the other waited when this was 2 000
// (tutorials/damBreak restarted at t = 0.313 s for 25 steps, two threads,
// alternately, medians of 5: the step 7.45 -> 6.98 ms, the same 14.8
// iterations a step; 500 and 250 measured as 1 000).
constexpr std::size_t parallelLevelSize = 1000;
// Levels with at least this many unknowns are built by the whole team, the
// smaller ones by the calling thread alone: the same hierarchy (a level's
// aggregation blocks are kept), without waking the team for each of a small
// level's eight parallel loops.  Measured alternately against the team on
// every level (isphBenchmark, tutorials/damBreak, two threads, medians of 7
// rounds): the setup 1.54 -> 1.10 ms and the step 6.97 -> 6.31 ms at 5 000
// fluid particles; the step -8.5 % at 20 000, -4.9 % at 80 000; no change on
// one thread.  (10 000 instead of 2 000 measured the same.)  With the
// team smoothing levels from 1 000 unknowns, building them from 1 000 too
// (the developed flow above, medians of 5): setup 1.46 -> 1.31 ms, the step
// 6.97 -> 6.69 ms; 500: 6.78 ms.
constexpr std::size_t parallelSetupSize = 1000;
// The coarse-grid correction is scaled up: a piecewise-constant prolongation
// sees only part of the smooth error's energy, and over-correcting makes up
// for it.  Below 2, the cycle stays a symmetric positive definite operator.
// Measured (PCG to 1e-8 on the 32^2, 64^2, 128^2 five-point Poisson
// matrices): 15, 22, 31 iterations unscaled, 12, 15, 19 at 1.5, 11, 13, 16
// at 1.8 (MIC0: 29, 48, 92); 20 and 28 unscaled against 11 and 13.5 at 1.8
// on the dam break's first steps at 7 316 and 24 616 particles.
constexpr scalar coarseScale = 1.8;

struct Csr
{
    std::vector<int> outer, inner;
    std::vector<scalar> value;
};

// Pairs every node with its strongest unpaired negative coupling (if strong
// enough); returns the number of pairs and singletons, map[i] their index.
// The nodes are split into blocks (the rows [blocks[k], blocks[k + 1])),
// one a thread, and a node pairs only within its block: the greedy pass is
// sequential, so this is what lets the team share it.  The groups of block
// k are numbered after those of the blocks before it, and `blocks` becomes
// the coarse level's blocks.
std::size_t pairwise(std::size_t n, const int* outer, const int* inner, const scalar* value,
                     std::vector<int>& map, std::vector<std::size_t>& blocks)
{
    map.assign(n, -1);
    const std::size_t blockCount = blocks.size() - 1;
    std::vector<std::size_t> groupsOf(blockCount + 1, 0);
#pragma omp parallel for schedule(static, 1)                                                       \
    num_threads(static_cast <int>(blockCount)) if (n >= parallelSetupSize)
    for (std::size_t k = 0; k < blockCount; ++k)
    {
        const auto lo = static_cast<int>(blocks[k]);
        const auto hi = static_cast<int>(blocks[k + 1]);
        int groups = 0;
        for (int i = lo; i < hi; ++i)
        {
            if (map[static_cast<std::size_t>(i)] >= 0)
                continue;
            // Without branches on the couplings (which neighbour is free
            // and strongest is random: a branch on it was mispredicted); the
            // same partner as the plain loop, the first of equal strength.
            scalar strongest = 0;
            for (int e = outer[i]; e < outer[i + 1]; ++e)
                strongest =
                    branchFree::atLeast(branchFree::select(inner[e] != i, -value[e], 0), strongest);
            const scalar threshold = strongCoupling * strongest;
            int partner = -1;
            scalar best = 0;
            for (int e = outer[i]; e < outer[i + 1]; ++e)
            {
                const int j = inner[e];
                // map[] of another block is another thread's: read only
                // this block's (row i's own entry, unpaired, otherwise).
                const bool inBlock = (j >= lo) & (j < hi) & (j != i);
                const bool free = map[static_cast<std::size_t>(inBlock ? j : i)] < 0;
                const scalar c = -value[e];
                const bool take = inBlock & free & (c > best) & (c >= threshold);
                best = branchFree::select(take, c, best);
                partner = take ? j : partner;
            }
            map[static_cast<std::size_t>(i)] = groups;
            if (partner >= 0)
                map[static_cast<std::size_t>(partner)] = groups;
            ++groups;
        }
        groupsOf[k + 1] = static_cast<std::size_t>(groups);
    }
    for (std::size_t k = 0; k < blockCount; ++k)
        groupsOf[k + 1] += groupsOf[k];
#pragma omp parallel for schedule(static, 1)                                                       \
    num_threads(static_cast <int>(blockCount)) if (n >= parallelSetupSize)
    for (std::size_t k = 0; k < blockCount; ++k)
    {
        for (std::size_t i = blocks[k]; i < blocks[k + 1]; ++i)
            map[i] += static_cast<int>(groupsOf[k]);
    }
    blocks = groupsOf;
    return groupsOf.back();
}

// P^T A P for the piecewise-constant P of `map`: the sum of A's entries
// between groups.  One pass over A, rows grouped with a counting sort.
void galerkin(std::size_t n, const int* outer, const int* inner, const scalar* value,
              const std::vector<int>& map, std::size_t groups, Csr& out)
{
    std::vector<int> start(groups + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
        ++start[static_cast<std::size_t>(map[i]) + 1];
    for (std::size_t I = 0; I < groups; ++I)
        start[I + 1] += start[I];
    std::vector<int> members(n);
    {
        std::vector<int> fill(start.begin(), start.end() - 1);
        for (std::size_t i = 0; i < n; ++i)
            members[static_cast<std::size_t>(fill[static_cast<std::size_t>(map[i])]++)] =
                static_cast<int>(i);
    }
    // Two passes over the groups, in parallel: count each coarse row's
    // distinct columns, then fill the rows in place.  slot[J]: where column J
    // last went (the count pass: the last row that saw it).
    out.outer.assign(groups + 1, 0);
#pragma omp parallel if (n >= parallelSetupSize)
    {
        std::vector<int> slot(groups, -1);
#pragma omp for schedule(static)
        for (std::size_t I = 0; I < groups; ++I)
        {
            int count = 0;
            for (int k = start[I]; k < start[I + 1]; ++k)
            {
                const auto i = static_cast<std::size_t>(members[static_cast<std::size_t>(k)]);
                // Branch-free (whether a column is new to the row is random).
                for (int e = outer[i]; e < outer[i + 1]; ++e)
                {
                    const auto J =
                        static_cast<std::size_t>(map[static_cast<std::size_t>(inner[e])]);
                    count += slot[J] != static_cast<int>(I);
                    slot[J] = static_cast<int>(I);
                }
            }
            out.outer[I + 1] = count;
        }
#pragma omp single
        {
            for (std::size_t I = 0; I < groups; ++I)
                out.outer[I + 1] += out.outer[I];
            out.inner.resize(static_cast<std::size_t>(out.outer[groups]));
            out.value.resize(static_cast<std::size_t>(out.outer[groups]));
        } // (implicit barrier)
        std::fill(slot.begin(), slot.end(), -1);
#pragma omp for schedule(static)
        for (std::size_t I = 0; I < groups; ++I)
        {
            const int rowStart = out.outer[I];
            int next = rowStart;
            for (int k = start[I]; k < start[I + 1]; ++k)
            {
                const auto i = static_cast<std::size_t>(members[static_cast<std::size_t>(k)]);
                // A column seen before in this row adds to its entry, a new
                // one starts the next: chosen without a branch (random).
                for (int e = outer[i]; e < outer[i + 1]; ++e)
                {
                    const auto J =
                        static_cast<std::size_t>(map[static_cast<std::size_t>(inner[e])]);
                    const bool isNew = slot[J] < rowStart;
                    const int at = isNew ? next : slot[J];
                    const auto atIndex = static_cast<std::size_t>(at);
                    out.inner[atIndex] = static_cast<int>(J);
                    out.value[atIndex] =
                        branchFree::select(isNew, 0, out.value[atIndex]) + value[e];
                    slot[J] = at;
                    next += isNew;
                }
            }
        }
    }
}
// Sorts each row's columns (the cycle finds a row's lower and upper parts
// by the diagonal's position); Galerkin rows come in order of first sight.
void sortRows(Csr& m)
{
    const std::size_t n = m.outer.size() - 1;
#pragma omp parallel for schedule(static) if (n >= parallelSetupSize)
    for (std::size_t i = 0; i < n; ++i)
    {
        // Insertion sort: rows hold a few tens of entries.
        for (int e = m.outer[i] + 1; e < m.outer[i + 1]; ++e)
        {
            const int col = m.inner[static_cast<std::size_t>(e)];
            const scalar val = m.value[static_cast<std::size_t>(e)];
            int k = e - 1;
            while (k >= m.outer[i] && m.inner[static_cast<std::size_t>(k)] > col)
            {
                m.inner[static_cast<std::size_t>(k) + 1] = m.inner[static_cast<std::size_t>(k)];
                m.value[static_cast<std::size_t>(k) + 1] = m.value[static_cast<std::size_t>(k)];
                --k;
            }
            m.inner[static_cast<std::size_t>(k) + 1] = col;
            m.value[static_cast<std::size_t>(k) + 1] = val;
        }
    }
}
} // namespace

bool AggregationMultigridPreconditioner::build(const SparseMatrix& A,
                                               const std::vector<int>& diagonalPosition,
                                               std::string& message)
{
    levels_.clear();
    levels_.reserve(maxLevels);
    {
        Level fine;
        fine.n = static_cast<std::size_t>(A.rows());
        fine.outer = A.outerIndexPtr();
        fine.inner = A.innerIndexPtr();
        fine.ownValue.resize(static_cast<std::size_t>(A.nonZeros()));
        const scalar* a = A.valuePtr();
#pragma omp parallel for schedule(static) if (fine.n >= parallelSetupSize)
        for (Eigen::Index e = 0; e < A.nonZeros(); ++e)
            fine.ownValue[static_cast<std::size_t>(e)] = static_cast<float>(a[e]);
        fine.value = fine.ownValue.data();
        fine.diagonal = diagonalPosition;
        levels_.push_back(std::move(fine));
    }
    std::vector<int> first, second;
    Csr half, c;
    // The aggregation's blocks: one a thread on the finest level, each
    // level's made of the aggregates of the one above.
    const auto threads = static_cast<std::size_t>(std::max(1, omp_get_max_threads()));
    std::vector<std::size_t> blocks(std::max<std::size_t>(1, std::min(threads, levels_.back().n)) +
                                    1);
    for (std::size_t k = 0; k < blocks.size(); ++k)
        blocks[k] =
            rowRange(levels_.back().n, static_cast<int>(k), static_cast<int>(blocks.size() - 1))
                .first;
    blocks.back() = levels_.back().n;
    levels_.back().blocks = blocks;
    // The aggregation and the Galerkin sums read the double-precision values
    // (a coarse row sums entries that nearly cancel); each level keeps them in
    // single precision for the cycle.
    const scalar* values = A.valuePtr();
    while (levels_.back().n > coarsestSize && levels_.size() < maxLevels)
    {
        Level& L = levels_.back();
        const std::size_t n1 = pairwise(L.n, L.outer, L.inner, values, first, blocks);
        galerkin(L.n, L.outer, L.inner, values, first, n1, half);
        const std::size_t n2 =
            pairwise(n1, half.outer.data(), half.inner.data(), half.value.data(), second, blocks);
        if (2 * n2 > L.n)
            break; // no longer coarsening: the cycle ends here
        Level coarse;
        coarse.n = n2;
        galerkin(n1, half.outer.data(), half.inner.data(), half.value.data(), second, n2, c);
        sortRows(c);
        coarse.ownOuter = c.outer;
        coarse.ownInner = c.inner;
        coarse.ownValue.assign(c.value.begin(), c.value.end());
        coarse.outer = coarse.ownOuter.data();
        coarse.inner = coarse.ownInner.data();
        coarse.value = coarse.ownValue.data();
        coarse.diagonal.assign(n2, -1);
        for (std::size_t I = 0; I < n2; ++I)
        {
            for (int e = coarse.outer[I]; e < coarse.outer[I + 1]; ++e)
            {
                if (static_cast<std::size_t>(coarse.inner[e]) == I)
                    coarse.diagonal[I] = e;
            }
            if (coarse.diagonal[I] < 0 || !(coarse.value[coarse.diagonal[I]] > 0))
            {
                message = "AMG: coarse level " + std::to_string(levels_.size()) +
                          " has a row without a positive diagonal: the matrix is not "
                          "positive definite";
                return false;
            }
        }
        L.aggregate.resize(L.n);
#pragma omp parallel for schedule(static) if (L.n >= parallelSetupSize)
        for (std::size_t i = 0; i < L.n; ++i)
            L.aggregate[i] = second[static_cast<std::size_t>(first[i])];
        coarse.blocks = blocks;
        levels_.push_back(std::move(coarse));
        // The next pass reads this level's sums in double precision.
        std::swap(coarseValues_, c.value);
        values = coarseValues_.data();
    }
    for (Level& L : levels_)
    {
        L.x.assign(L.n, 0);
        L.b.assign(L.n, 0);
        L.r.assign(L.n, 0);
        L.inverseDiagonal.resize(L.n);
#pragma omp parallel for schedule(static) if (L.n >= parallelSetupSize)
        for (std::size_t i = 0; i < L.n; ++i)
            L.inverseDiagonal[i] = 1 / static_cast<scalar>(L.value[L.diagonal[i]]);
        if (&L != &levels_.back())
            groupMembers(L);
    }
    const Level& C = levels_.back();
    denseCoarsest_ = C.n <= maxDenseSize;
    if (denseCoarsest_)
    {
        Eigen::MatrixXd M =
            Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(C.n), static_cast<Eigen::Index>(C.n));
        for (std::size_t i = 0; i < C.n; ++i)
            for (int e = C.outer[i]; e < C.outer[i + 1]; ++e)
                M(static_cast<Eigen::Index>(i), C.inner[e]) += C.value[e];
        coarsest_.compute(M);
        if (coarsest_.info() != Eigen::Success)
        {
            message = "AMG: the coarsest matrix (" + std::to_string(C.n) +
                      " unknowns) is not positive definite";
            return false;
        }
    }
    return true;
}

void AggregationMultigridPreconditioner::groupMembers(Level& L) const
{
    // The fine nodes of each coarse node, so that the restriction runs by
    // coarse row in parallel.
    const std::size_t groups = levels_[static_cast<std::size_t>(&L - levels_.data()) + 1].n;
    L.memberStart.assign(groups + 1, 0);
    for (std::size_t i = 0; i < L.n; ++i)
        ++L.memberStart[static_cast<std::size_t>(L.aggregate[i]) + 1];
    for (std::size_t I = 0; I < groups; ++I)
        L.memberStart[I + 1] += L.memberStart[I];
    L.members.resize(L.n);
    std::vector<int> fill(L.memberStart.begin(), L.memberStart.end() - 1);
    for (std::size_t i = 0; i < L.n; ++i)
        L.members[static_cast<std::size_t>(fill[static_cast<std::size_t>(L.aggregate[i])]++)] =
            static_cast<int>(i);
}

void AggregationMultigridPreconditioner::gaussSeidel(const Level& L, bool forward) const
{
    const auto n = static_cast<long>(L.n);
    for (long k = 0; k < n; ++k)
    {
        const auto i = static_cast<std::size_t>(forward ? k : n - 1 - k);
        scalar s = L.b[i];
        for (int e = L.outer[i]; e < L.outer[i + 1]; ++e)
            s -= L.value[e] * L.x[static_cast<std::size_t>(L.inner[e])];
        L.x[i] += s * L.inverseDiagonal[i];
    }
}

void AggregationMultigridPreconditioner::solveCoarsest() const
{
    const Level& L = levels_.back();
    if (denseCoarsest_)
    {
        Eigen::Map<const Eigen::VectorXd> b(L.b.data(), static_cast<Eigen::Index>(L.n));
        Eigen::Map<Eigen::VectorXd>(L.x.data(), static_cast<Eigen::Index>(L.n)) =
            coarsest_.solve(b);
        return;
    }
    std::fill(L.x.begin(), L.x.end(), 0);
    for (int s = 0; s < coarsestSweeps; ++s)
    {
        gaussSeidel(L, true);
        gaussSeidel(L, false);
    }
}

void AggregationMultigridPreconditioner::sync(int team) const
{
    if (team <= 1)
        return;
    if (barrier_ && barrier_->team() == team)
    {
        barrier_->wait();
        return;
    }
#pragma omp barrier
}

bool AggregationMultigridPreconditioner::sharedAligned(std::size_t l, int team) const
{
    const Level& L = levels_[l];
    return l + 1 < levels_.size() && L.n >= parallelLevelSize &&
           L.blocks.size() == static_cast<std::size_t>(team) + 1;
}

void AggregationMultigridPreconditioner::cycle(std::size_t l, int thread, int team) const
{
    const Level& L = levels_[l];
    if (l + 1 == levels_.size())
    {
        if (thread == 0)
            solveCoarsest();
        sync(team);
        return;
    }
    if (team > 1 && L.n < parallelLevelSize)
    {
        // Too small to share: thread 0 takes this level and those below.
        if (thread == 0)
            cycle(l, 0, 1);
        sync(team);
        return;
    }
    const auto sync = [this, team]() { this->sync(team); };
    // Each thread smooths its own rows, the other threads' rows taken at
    // their values before the sweep (block Gauss-Seidel, Jacobi between the
    // blocks): deterministic, and the forward/backward pair stays symmetric.
    // With one thread (team == 1) it is plain symmetric Gauss-Seidel.
    //
    // Aligned: the team has one thread per aggregation block, so a thread's
    // rows here are its block, and their aggregates are its block of the
    // next level.  The restriction, the next level's forward sweep (from
    // zero, its own rows only) and the prolongation then read only what the
    // thread wrote itself: three of the five barriers of a level go.
    const bool aligned = team == 1 || sharedAligned(l, team);
    const auto [first, last] =
        aligned && team > 1
            ? std::pair<std::size_t, std::size_t>{L.blocks[static_cast<std::size_t>(thread)],
                                                  L.blocks[static_cast<std::size_t>(thread) + 1]}
            : rowRange(L.n, thread, team);
    const int lo = static_cast<int>(first), hi = static_cast<int>(last);
    // Forward sweep from x = 0: the rows after i, and the other blocks, are still 0.
    for (std::size_t i = first; i < last; ++i)
    {
        scalar s = L.b[i];
        for (int e = L.outer[i]; e < L.diagonal[i]; ++e)
        {
            const int j = L.inner[e];
            if (j >= lo)
                s -= L.value[e] * L.x[static_cast<std::size_t>(j)];
        }
        L.x[i] = s * L.inverseDiagonal[i];
    }
    sync();
    // The residual: the sweep made row i's in-block terms up to the diagonal
    // sum to b_i, so only the columns after i and those of the blocks before
    // are left (about half of each row read).
    for (std::size_t i = first; i < last; ++i)
    {
        scalar s = 0;
        for (int e = L.outer[i]; e < L.diagonal[i] && L.inner[e] < lo; ++e)
            s -= L.value[e] * L.x[static_cast<std::size_t>(L.inner[e])];
        for (int e = L.diagonal[i] + 1; e < L.outer[i + 1]; ++e)
            s -= L.value[e] * L.x[static_cast<std::size_t>(L.inner[e])];
        L.r[i] = s;
    }
    if (!aligned)
        sync();
    const Level& C = levels_[l + 1];
    {
        const auto [cFirst, cLast] =
            aligned && team > 1
                ? std::pair<std::size_t, std::size_t>{C.blocks[static_cast<std::size_t>(thread)],
                                                      C.blocks[static_cast<std::size_t>(thread) +
                                                               1]}
                : rowRange(C.n, thread, team);
        for (std::size_t I = cFirst; I < cLast; ++I)
        {
            scalar s = 0;
            for (int k = L.memberStart[I]; k < L.memberStart[I + 1]; ++k)
                s += L.r[static_cast<std::size_t>(L.members[static_cast<std::size_t>(k)])];
            C.b[I] = s;
        }
    }
    // The next level reads only its own rows of C.b first if it is aligned
    // too; otherwise (shared by rows, or thread 0's alone) it needs all.
    if (!(aligned && sharedAligned(l + 1, team)))
        sync();
    cycle(l + 1, thread, team);
    for (std::size_t i = first; i < last; ++i)
    {
        L.x[i] += coarseScale * C.x[static_cast<std::size_t>(L.aggregate[i])];
        L.r[i] = L.x[i]; // the values before the backward sweep
    }
    sync();
    for (std::size_t k = last; k-- > first;)
    {
        scalar s = L.b[k];
        for (int e = L.outer[k]; e < L.outer[k + 1]; ++e)
        {
            const int j = L.inner[e];
            const scalar xj = (j >= lo && j < hi) ? L.x[static_cast<std::size_t>(j)]
                                                  : L.r[static_cast<std::size_t>(j)];
            s -= L.value[e] * xj;
        }
        L.x[k] += s * L.inverseDiagonal[k];
    }
    // Aligned, the level above (or apply) reads this level's own rows only.
    if (!aligned)
        sync();
}

void AggregationMultigridPreconditioner::apply(const scalar* r, scalar* z, int thread,
                                               int team) const
{
    const Level& F = levels_.front();
    const auto [first, last] = rowRange(F.n, thread, team);
    std::copy(r + first, r + last, F.b.begin() + static_cast<std::ptrdiff_t>(first));
    // Aligned, the finest level's blocks are these row ranges and its
    // forward sweep reads the thread's own rows of b only.
    if (!sharedAligned(0, team))
        sync(team);
    cycle(0, thread, team);
    std::copy(F.x.begin() + static_cast<std::ptrdiff_t>(first),
              F.x.begin() + static_cast<std::ptrdiff_t>(last), z + first);
    sync(team);
}

} // namespace isph
