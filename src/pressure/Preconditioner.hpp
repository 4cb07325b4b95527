#pragma once
// A preconditioner M ~ A for our conjugate gradient (ConjugateGradient.hpp).
// It works on the compressed rows of A directly.  build() runs once per
// matrix (the sparsity changes every step); apply() runs once per iteration
// and is called by every thread of the solver's parallel region.
//
// The solver splits the rows among the team in contiguous ranges,
// rowRange(n, thread, team).  A preconditioner that is local to those
// ranges (diagonal, one block per thread) lets each thread work on its own
// rows with no barrier around apply(); one that is not (a serial sweep)
// says so with isLocal() and the solver synchronises around it.
#include "pressure/PressureSolver.hpp"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace isph
{

class TeamBarrier;

// Rows [first, second) of `thread` among `team` (equal counts, contiguous).
inline std::pair<std::size_t, std::size_t> rowRange(std::size_t n, int thread, int team)
{
    const auto t = static_cast<std::size_t>(thread);
    const auto T = static_cast<std::size_t>(team);
    return {n * t / T, n * (t + 1) / T};
}

class Preconditioner
{
public:
    virtual ~Preconditioner() = default;

    // Prepares M for A.  diagonalPosition[i] is the index in A's value array
    // of the entry (i, i) (the solver has checked that it exists and is
    // positive).  Returns false with `message` set when M cannot be built (a
    // non-positive pivot: A singular or not positive definite).  Called
    // outside any parallel region.
    virtual bool build(const SparseMatrix& A, const std::vector<int>& diagonalPosition,
                       std::string& message) = 0;

    // z = M^-1 r, called by all `team` threads of the enclosing parallel
    // region (r and z do not alias).  Local: thread t reads r and writes z
    // on its rowRange only.  Not local: r is complete on entry (the solver
    // has passed a barrier) and z is complete on return (apply ends on one).
    virtual void apply(const scalar* r, scalar* z, int thread, int team) const = 0;

    // The barrier of the solver's region, for a preconditioner whose apply()
    // synchronises the team (nullptr: OpenMP's own).  Set by the solver
    // around its parallel region.
    virtual void useBarrier(TeamBarrier*) {}

    // Whether apply() by `team` threads keeps to the threads' own rows.
    virtual bool isLocal(int team) const = 0;

    // Name as logged: "diagonal" gives "diagonalPCG".
    virtual std::string name() const = 0;

    // The preconditioners PCG takes, for error messages and settings checks.
    static const std::vector<std::string>& names();

    // none | diagonal | DIC | blockDIC | IC0 | blockIC0 | MIC0 | blockMIC0 |
    // AMG | auto (blockMIC0 below multigridAbove unknowns, AMG from there on);
    // FatalError otherwise.
    static std::unique_ptr<Preconditioner>
    New(const std::string& name,
        std::size_t multigridAbove = PressureSolverControls().multigridAbove);
};

} // namespace isph
