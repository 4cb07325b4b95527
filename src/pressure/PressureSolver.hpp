#pragma once
// The one interface behind which every pressure back end sits: iterative
// (Eigen's CG, BiCGSTAB) and direct (SuiteSparse's CHOLMOD, UMFPACK) now, a
// distributed one later.  The physics only ever sees this.
#include "core/Types.hpp"

#include <Eigen/SparseCore>

#include <memory>
#include <string>
#include <vector>

namespace isph
{

// Row-major compressed rows: the assembler writes it in place, Eigen's
// matrix-vector product runs it in parallel.
using SparseMatrix = Eigen::SparseMatrix<scalar, Eigen::RowMajor, int>;
using ScalarField = Eigen::Matrix<scalar, Eigen::Dynamic, 1>;

// system/sphSolution, sub-dictionary p (OpenFOAM's keywords and meanings).
struct PressureSolverControls
{
    std::string solver = "PCG";         // PCG | EigenPCG | PBiCGStab | CHOLMOD | UMFPACK
    std::string preconditioner = "DIC"; // one of the solver's (PressureSolver::types())
    scalar tolerance = 1e-8;            // absolute bound on the normalised residual
    scalar relTol = 0;                  // bound relative to the initial residual
    int maxIter = 1000;
    // preconditioner auto: AMG from this many unknowns on, blockMIC0 below.
    // Measured (isphBenchmark, the dam break, ms/step, 1 / 2 threads): 2 016
    // fluid particles blockMIC0 3.4 / 4.3, AMG 4.9 / 5.5; 5 000: 9.0-9.5 /
    // 5.6-5.7 against 7.4-7.5 / 5.6-5.8; 20 000: 49-55 / 32 against 31 / 20.
    std::size_t multigridAbove = 4000;
};

struct SolverPerformance
{
    std::string solverName; // "DICPCG", "CHOLMOD", ... as logged
    scalar initialResidual = 0;
    scalar finalResidual = 0;
    int iterations = 0;
    double setupTime = 0; // wall-clock seconds spent building the preconditioner
    bool converged = false;
    std::string message; // why it failed, when it did
};

class Dictionary;

class PressureSolver
{
public:
    virtual ~PressureSolver() = default;

    // Solves A x = b; x holds the initial guess on entry (iterative solvers
    // start from it).  Residuals are |b - A x| / |b| (2-norms); a zero b gives
    // x = 0.  Never throws for a failed solve: the caller decides, from the
    // returned performance, what to report.
    virtual SolverPerformance solve(const SparseMatrix& A, const ScalarField& b,
                                    ScalarField& x) = 0;

    // Whether the back end needs A symmetric (CG, CHOLMOD).
    virtual bool requiresSymmetric() const = 0;

    // Builds the back end the controls name; FatalError for an unknown name
    // or a preconditioner the solver does not take.
    static std::unique_ptr<PressureSolver> New(const PressureSolverControls& controls);

    // The registered solvers, each with the preconditioners it takes (the
    // first is its default): the one place that pairs them.
    struct Type
    {
        std::string name;
        std::vector<std::string> preconditioners;
    };
    static const std::vector<Type>& types();
};

// system/sphSolution's p { solver; preconditioner; tolerance; relTol;
// maxIter; }: an unknown keyword, solver or pairing is an error with the
// file and line.
PressureSolverControls readPressureSolverControls(const Dictionary& p);

// |b - A x| / |b|, or |A x| when b = 0.
scalar normalisedResidual(const SparseMatrix& A, const ScalarField& b, const ScalarField& x);

} // namespace isph
