// The iterative back ends: our own PCG (ConjugateGradient, with the
// preconditioners of Preconditioner::New) and, for comparison, Eigen's
// Krylov solvers (EigenPCG, PBiCGStab).  The tolerance handed to Eigen is the
// tighter of OpenFOAM's two criteria turned into Eigen's |r|/|b| measure.
#include "pressure/PressureSolver.hpp"

#include "core/FatalError.hpp"
#include "pressure/ConjugateGradient.hpp"
#include "pressure/Preconditioner.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

#include <algorithm>

namespace isph
{

scalar normalisedResidual(const SparseMatrix& A, const ScalarField& b, const ScalarField& x)
{
    const scalar bNorm = b.norm();
    const ScalarField r = b - A * x;
    return bNorm > 0 ? r.norm() / bNorm : r.norm();
}

namespace
{

template <class EigenSolver> class KrylovSolver final : public PressureSolver
{
public:
    KrylovSolver(const PressureSolverControls& c, std::string name, bool symmetric)
        : controls_(c), name_(std::move(name)), symmetric_(symmetric)
    {
    }

    SolverPerformance solve(const SparseMatrix& A, const ScalarField& b, ScalarField& x) override
    {
        SolverPerformance perf;
        perf.solverName = name_;
        if (x.size() != b.size())
        {
            x.setZero(b.size());
        }
        if (b.squaredNorm() == 0)
        {
            x.setZero();
            perf.converged = true;
            return perf;
        }
        perf.initialResidual = normalisedResidual(A, b, x);
        const scalar target =
            std::max(controls_.tolerance, controls_.relTol * perf.initialResidual);
        if (perf.initialResidual <= target)
        {
            perf.finalResidual = perf.initialResidual;
            perf.converged = true;
            return perf;
        }
        solver_.setTolerance(target);
        solver_.setMaxIterations(controls_.maxIter);
        solver_.compute(A);
        if (solver_.info() != Eigen::Success)
        {
            perf.message = "the preconditioner could not be built (matrix not positive definite?)";
            return perf;
        }
        x = solver_.solveWithGuess(b, x);
        perf.iterations = static_cast<int>(solver_.iterations());
        perf.finalResidual = normalisedResidual(A, b, x);
        perf.converged = x.allFinite() && perf.finalResidual <= target * 1.0001;
        if (!perf.converged)
        {
            perf.message =
                x.allFinite() ? "no convergence in maxIter = " + std::to_string(controls_.maxIter) +
                                    " iterations"
                              : "the solution is not finite (singular matrix?)";
        }
        return perf;
    }

    bool requiresSymmetric() const override { return symmetric_; }

private:
    PressureSolverControls controls_;
    std::string name_;
    bool symmetric_;
    EigenSolver solver_;
};

using Full = SparseMatrix;
constexpr int both = Eigen::Lower | Eigen::Upper;

} // namespace

std::unique_ptr<PressureSolver> makeSuiteSparseSolver(const PressureSolverControls& controls);

const std::vector<PressureSolver::Type>& PressureSolver::types()
{
    static const std::vector<Type> list = []
    {
        std::vector<std::string> pcg{
            "DIC"}; // ours, with every preconditioner of Preconditioner::New
        for (const std::string& n : Preconditioner::names())
            if (n != "DIC")
                pcg.push_back(n);
        return std::vector<Type>{{"PCG", pcg},
                                 {"EigenPCG", {"incompleteCholesky", "diagonal", "none"}},
                                 {"PBiCGStab", {"DILU", "diagonal", "none"}},
                                 {"CHOLMOD", {"none"}},
                                 {"UMFPACK", {"none"}}};
    }();
    return list;
}

std::unique_ptr<PressureSolver> PressureSolver::New(const PressureSolverControls& c)
{
    const auto type = std::find_if(types().begin(), types().end(),
                                   [&](const Type& t) { return t.name == c.solver; });
    if (type == types().end())
    {
        std::string names;
        for (const Type& t : types())
            names += (names.empty() ? "" : " ") + t.name;
        throw FatalError("unknown pressure solver '" + c.solver + "': expected one of (" + names +
                         ")");
    }
    const std::string& pre = c.preconditioner;
    if (std::find(type->preconditioners.begin(), type->preconditioners.end(), pre) ==
        type->preconditioners.end())
    {
        std::string names;
        for (const std::string& n : type->preconditioners)
            names += (names.empty() ? "" : " ") + n;
        throw FatalError("solver " + c.solver + ": preconditioner '" + pre +
                         "' does not go with it; " + c.solver + " takes (" + names + ")");
    }
    if (c.solver == "PCG")
        return std::make_unique<ConjugateGradient>(c, Preconditioner::New(pre, c.multigridAbove));
    if (c.solver == "EigenPCG")
    {
        if (pre == "incompleteCholesky")
            return std::make_unique<KrylovSolver<Eigen::ConjugateGradient<
                Full, both,
                Eigen::IncompleteCholesky<scalar, Eigen::Lower, Eigen::NaturalOrdering<int>>>>>(
                c, "incompleteCholeskyEigenPCG", true);
        if (pre == "diagonal")
            return std::make_unique<KrylovSolver<
                Eigen::ConjugateGradient<Full, both, Eigen::DiagonalPreconditioner<scalar>>>>(
                c, "diagonalEigenPCG", true);
        return std::make_unique<
            KrylovSolver<Eigen::ConjugateGradient<Full, both, Eigen::IdentityPreconditioner>>>(
            c, "EigenPCG", true);
    }
    if (c.solver == "PBiCGStab")
    {
        if (pre == "DILU")
            return std::make_unique<
                KrylovSolver<Eigen::BiCGSTAB<Full, Eigen::IncompleteLUT<scalar>>>>(
                c, "DILUPBiCGStab", false);
        if (pre == "diagonal")
            return std::make_unique<
                KrylovSolver<Eigen::BiCGSTAB<Full, Eigen::DiagonalPreconditioner<scalar>>>>(
                c, "diagonalPBiCGStab", false);
        return std::make_unique<KrylovSolver<Eigen::BiCGSTAB<Full, Eigen::IdentityPreconditioner>>>(
            c, "PBiCGStab", false);
    }
    return makeSuiteSparseSolver(c);
}

} // namespace isph
