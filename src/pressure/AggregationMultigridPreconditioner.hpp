#pragma once
// An algebraic multigrid preconditioner for our conjugate gradient: one
// V(1,1)-cycle of unsmoothed aggregation multigrid per application.
//
// Why: the incomplete-Cholesky preconditioners' iterations grow like N^0.5
// on the pressure Poisson equation (35, 63, 120 at 7 000, 25 000 and 89 000
// particles), which makes the solve, and so the step, cost N^1.4; a
// multigrid cycle removes the smooth error that those iterations spend
// their time on.
//
// Hierarchy, built for every matrix (the particles move, so A changes):
//   - aggregation: two passes of pairwise matching (Notay's double pairwise
//     aggregation), each node paired with its strongest unpaired negative
//     coupling; aggregates of up to 4 nodes, a coarsening factor near 4;
//   - prolongation: piecewise constant on the aggregates, so the Galerkin
//     coarse matrix P^T A P is the sum of A's entries between aggregates and
//     costs one pass over A;
//   - levels until at most coarsestSize unknowns, solved exactly (dense
//     Cholesky; if coarsening stalls above that, symmetric Gauss-Seidel
//     sweeps there instead).
// Cycle: forward Gauss-Seidel, coarse-grid correction, backward
// Gauss-Seidel, from a zero guess: a symmetric positive definite M^-1, as
// the conjugate gradient needs.  Levels of at least parallelLevelSize
// unknowns are smoothed by the whole team, one block of rows a thread
// (Gauss-Seidel within a block, Jacobi between blocks); the smaller ones by
// one thread.
#include "pressure/Preconditioner.hpp"

#include <Eigen/Dense>

#include <vector>

namespace isph
{

class AggregationMultigridPreconditioner final : public Preconditioner
{
public:
    bool build(const SparseMatrix& A, const std::vector<int>& diagonalPosition,
               std::string& message) override;
    void apply(const scalar* r, scalar* z, int thread, int team) const override;
    bool isLocal(int) const override { return false; }
    void useBarrier(TeamBarrier* b) override { barrier_ = b; }
    std::string name() const override { return "AMG"; }

    std::size_t levels() const { return levels_.size(); }
    std::size_t unknowns(std::size_t level) const { return levels_[level].n; }

    static constexpr std::size_t coarsestSize = 64;

private:
    struct Level
    {
        std::size_t n = 0;
        // The matrix in compressed rows: A's own arrays on the finest level,
        // owned ones below.
        const int* outer = nullptr;
        const int* inner = nullptr;
        // The values in single precision: the cycle reads each level's
        // matrix three times and is bound by that traffic; M^-1 stays a
        // fixed symmetric operator, as the conjugate gradient needs.
        const float* value = nullptr;
        std::vector<int> ownOuter, ownInner;
        std::vector<float> ownValue;
        std::vector<int> diagonal;           // position of (i, i)
        std::vector<scalar> inverseDiagonal; // 1 / a_ii
        std::vector<int> aggregate; // node -> node of the next level (all but the coarsest)
        std::vector<int> memberStart, members; // the nodes of each node of the next level
        // The aggregation's blocks of rows, [blocks[k], blocks[k + 1]) (one a
        // thread of the team that built it); aggregates never cross them.
        std::vector<std::size_t> blocks;
        mutable std::vector<scalar> x, b, r;
    };

    // The cycle from level l down, called by every thread of the team.
    void cycle(std::size_t l, int thread, int team) const;
    // Whether level l is smoothed by the team with one aggregation block a thread.
    bool sharedAligned(std::size_t l, int team) const;
    void solveCoarsest() const;
    void gaussSeidel(const Level& L, bool forward) const;
    void groupMembers(Level& L) const;

    std::vector<Level> levels_;
    // The solver's barrier while it solves; OpenMP's own otherwise.
    void sync(int team) const;
    TeamBarrier* barrier_ = nullptr;
    std::vector<scalar> coarseValues_; // the last coarse level's sums, in double precision
    bool denseCoarsest_ = true;
    Eigen::LLT<Eigen::MatrixXd> coarsest_;
};

} // namespace isph
