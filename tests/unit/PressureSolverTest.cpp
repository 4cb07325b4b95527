// The pressure solvers behind PressureSolver::New: every solver and
// preconditioner gives CHOLMOD's solution on a 2D Poisson matrix (5-point,
// Dirichlet) and on an SPH pressure Poisson matrix assembled on a perturbed
// particle lattice with a free surface; maxIter 1 is reported as not
// converged; a singular matrix is reported, never thrown.
#include "pressure/PressureSolver.hpp"
#include "dynamics/DensitySummation.hpp"
#include "dynamics/FreeSurfaceDetector.hpp"
#include "dynamics/SphModel.hpp"
#include "neighbourhood/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"
#include "pressure/AggregationMultigridPreconditioner.hpp"
#include "pressure/PressurePoissonEquation.hpp"

#include "TestModel.hpp"
#include "TwoDimensionalScene.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <iostream>
#include <random>
#include <utility>
#include <vector>

using namespace isph;

namespace
{
// 5-point Laplacian on an n x n grid with Dirichlet boundaries (SPD).
SparseMatrix poisson2D(int n)
{
    std::vector<Eigen::Triplet<scalar>> t;
    auto id = [n](int i, int j) { return i * n + j; };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
        {
            t.emplace_back(id(i, j), id(i, j), 4.0);
            if (i > 0)
                t.emplace_back(id(i, j), id(i - 1, j), -1.0);
            if (i + 1 < n)
                t.emplace_back(id(i, j), id(i + 1, j), -1.0);
            if (j > 0)
                t.emplace_back(id(i, j), id(i, j - 1), -1.0);
            if (j + 1 < n)
                t.emplace_back(id(i, j), id(i, j + 1), -1.0);
        }
    SparseMatrix A(n * n, n * n);
    A.setFromTriplets(t.begin(), t.end());
    A.makeCompressed();
    return A;
}

// The SPH pressure Poisson matrix of a lattice of fluid particles, each
// moved randomly by up to 10% of dx, compressed by 2% so that the source is
// non-zero; the outer rows are the free surface.
struct SphSystem
{
    SparseMatrix A;
    ScalarField b;
    ScalarField x0;
};

SphSystem sphSystem(int n)
{
    const scalar dx = 0.02;
    SphModel model = isph::test::latticeModel(dx);
    ParticleSet particles;
    particles.spacing = dx;
    std::mt19937 rng(7);
    std::uniform_real_distribution<scalar> jitter(-0.1 * dx, 0.1 * dx);
    label id = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
        {
            Vector r = Vector::Zero();
            r[0] = 0.98 * (i + 0.5) * dx + jitter(rng);
            r[1] = 0.98 * (j + 0.5) * dx + jitter(rng);
            particles.add(r, ParticleType::fluid, id++, Vector::Zero(), 1000 * r[1], model.rho0);
        }
    NeighbourList neighbours;
    neighbours.build(particles, model.kernel.radius());
    computeSummationDensity(particles, neighbours, model);
    DensityThresholdDetector(0.99, model.rho0).detect(particles, neighbours);
    PressurePoissonEquation ppe;
    isph::test::assemblePaperEquation(ppe, particles, neighbours, model, 1e-3);
    return {ppe.matrix(), ppe.source(), ppe.solution()};
}

ScalarField cholmodSolution(const SparseMatrix& A, const ScalarField& b)
{
    PressureSolverControls c;
    c.solver = "CHOLMOD";
    c.preconditioner = "none";
    ScalarField x = ScalarField::Zero(b.size());
    const SolverPerformance perf = PressureSolver::New(c)->solve(A, b, x);
    EXPECT_TRUE(perf.converged) << perf.message;
    return x;
}

const std::vector<std::pair<std::string, std::string>> allSolvers{
    {"PCG", "none"},
    {"PCG", "diagonal"},
    {"PCG", "DIC"},
    {"PCG", "blockDIC"},
    {"PCG", "IC0"},
    {"PCG", "blockIC0"},
    {"PCG", "MIC0"},
    {"PCG", "blockMIC0"},
    {"PCG", "AMG"},
    {"PCG", "auto"},
    {"EigenPCG", "none"},
    {"EigenPCG", "diagonal"},
    {"EigenPCG", "incompleteCholesky"},
    {"PBiCGStab", "none"},
    {"PBiCGStab", "diagonal"},
    {"PBiCGStab", "DILU"},
    {"CHOLMOD", "none"},
    {"UMFPACK", "none"}};

const std::vector<std::string> ourPreconditioners{
    "none", "diagonal", "DIC", "blockDIC", "IC0", "blockIC0", "MIC0", "blockMIC0", "AMG", "auto"};

// Solves with every solver from x0 and compares with CHOLMOD's solution.
void expectAllAgree(const SparseMatrix& A, const ScalarField& b, const ScalarField& x0,
                    scalar errorBound)
{
    const ScalarField reference = cholmodSolution(A, b);
    for (const auto& [solver, preconditioner] : allSolvers)
    {
        PressureSolverControls c;
        c.solver = solver;
        c.preconditioner = preconditioner;
        c.tolerance = 1e-10;
        c.maxIter = 5000;
        ScalarField x = x0;
        const SolverPerformance perf = PressureSolver::New(c)->solve(A, b, x);
        const std::string what = solver + " " + preconditioner;
        EXPECT_TRUE(perf.converged) << what << ": " << perf.message;
        EXPECT_LE(perf.finalResidual, 1.01e-10) << what;
        EXPECT_LE((x - reference).norm(), errorBound * reference.norm()) << what;
        EXPECT_NEAR(perf.finalResidual, normalisedResidual(A, b, x), 1e-12) << what;
        if (solver == "PCG")
        {
            EXPECT_GT(perf.iterations, 0) << what;
            if (preconditioner != "auto") // auto names the one it chose (below)
                EXPECT_EQ(perf.solverName,
                          (preconditioner == "none" ? "" : preconditioner) + "PCG");
        }
    }
}
} // namespace

TEST(PressureSolvers, AllAgreeWithCholmodOnThePoissonMatrix)
{
    const SparseMatrix A = poisson2D(40);
    ScalarField b = ScalarField::Random(A.rows());
    expectAllAgree(A, b, ScalarField::Zero(A.rows()), 1e-7);
}

TEST(PressureSolvers, AllAgreeWithCholmodOnAnSphMatrix)
{
    ISPH_TWO_DIMENSIONAL_SCENE("a plane lattice of particles");
    const SphSystem s = sphSystem(40);
    ASSERT_GT(s.A.rows(), 1000);
    ASSERT_GT(s.A.nonZeros(), 15 * s.A.rows()); // ~ 21 entries a row in 2D
    EXPECT_NEAR((s.A - SparseMatrix(s.A.transpose())).norm(), 0.0, 1e-12 * s.A.norm());
    // From the hydrostatic guess (as in a run) and from zero.
    expectAllAgree(s.A, s.b, s.x0, 1e-6);
    expectAllAgree(s.A, s.b, ScalarField::Zero(s.b.size()), 1e-6);
}

TEST(PressureSolvers, SameSolutionWithOneAndTwoThreads)
{
    const SphSystem s = sphSystem(30);
    const int saved = omp_get_max_threads();
    for (const std::string& pre : ourPreconditioners)
    {
        PressureSolverControls c;
        c.preconditioner = pre;
        c.tolerance = 1e-10;
        std::vector<ScalarField> x;
        for (int threads : {1, 2})
        {
            omp_set_num_threads(threads);
            ScalarField xi = ScalarField::Zero(s.b.size());
            const SolverPerformance perf = PressureSolver::New(c)->solve(s.A, s.b, xi);
            EXPECT_TRUE(perf.converged) << pre << " " << threads << ": " << perf.message;
            x.push_back(xi);
        }
        EXPECT_LE((x[0] - x[1]).norm(), 1e-8 * x[0].norm()) << pre;
    }
    omp_set_num_threads(saved);
}

TEST(PressureSolvers, ExactGuessNeedsNoIteration)
{
    const SparseMatrix A = poisson2D(10);
    const ScalarField reference = ScalarField::LinSpaced(A.rows(), 1, 2);
    const ScalarField b = A * reference;
    for (const std::string& pre : ourPreconditioners)
    {
        PressureSolverControls c;
        c.preconditioner = pre;
        ScalarField x = reference;
        const SolverPerformance perf = PressureSolver::New(c)->solve(A, b, x);
        EXPECT_TRUE(perf.converged) << pre;
        EXPECT_EQ(perf.iterations, 0) << pre;
    }
    // b = 0 gives x = 0.
    PressureSolverControls c;
    ScalarField x = ScalarField::Ones(A.rows());
    EXPECT_TRUE(PressureSolver::New(c)->solve(A, ScalarField::Zero(A.rows()), x).converged);
    EXPECT_EQ(x.norm(), 0.0);
}

// MIC(0) moves IC(0)'s dropped fill onto the diagonal (row sums kept in
// part), which damps the smooth error modes IC(0) leaves: fewer iterations
// (measured: 32 against 35 on the 40 x 40 five-point Poisson matrix, 44.6
// against 50.7 a step in the dam-break tutorial on two threads).
TEST(PressureSolvers, ModifiedIncompleteCholeskyNeedsFewerIterations)
{
    const SparseMatrix A = poisson2D(40);
    const ScalarField b = ScalarField::Ones(A.rows());
    int iterations[2] = {0, 0};
    const char* names[2] = {"IC0", "MIC0"};
    for (int k = 0; k < 2; ++k)
    {
        PressureSolverControls c;
        c.solver = "PCG";
        c.preconditioner = names[k];
        c.tolerance = 1e-8;
        c.maxIter = 1000;
        ScalarField x = ScalarField::Zero(A.rows());
        const SolverPerformance perf = PressureSolver::New(c)->solve(A, b, x);
        ASSERT_TRUE(perf.converged) << names[k];
        iterations[k] = perf.iterations;
    }
    EXPECT_LT(iterations[1], iterations[0])
        << "IC0 " << iterations[0] << ", MIC0 " << iterations[1];
}

// The multigrid cycle removes the smooth error: its iterations hardly grow
// with the grid, while incomplete Cholesky's grow like the grid's side.
TEST(PressureSolvers, MultigridIterationsHardlyGrowWithTheGrid)
{
    std::vector<int> amg, mic;
    for (const int n : {32, 64, 128})
    {
        const SparseMatrix A = poisson2D(n);
        const ScalarField b = ScalarField::Ones(A.rows());
        for (const char* pre : {"AMG", "MIC0"})
        {
            PressureSolverControls c;
            c.solver = "PCG";
            c.preconditioner = pre;
            c.tolerance = 1e-8;
            c.maxIter = 2000;
            ScalarField x = ScalarField::Zero(A.rows());
            const SolverPerformance perf = PressureSolver::New(c)->solve(A, b, x);
            ASSERT_TRUE(perf.converged) << pre << " " << n << ": " << perf.message;
            (std::string(pre) == "AMG" ? amg : mic).push_back(perf.iterations);
        }
    }
    // 16 times the unknowns: MIC0's iterations about 4x, AMG's well under 2x.
    EXPECT_LT(amg[2], 2 * amg[0]) << amg[0] << " " << amg[1] << " " << amg[2];
    EXPECT_LT(amg[2], mic[2] / 2) << "AMG " << amg[2] << ", MIC0 " << mic[2];
    std::cout << "PCG iterations on 32^2, 64^2, 128^2: AMG " << amg[0] << " " << amg[1] << " "
              << amg[2] << ", MIC0 " << mic[0] << " " << mic[1] << " " << mic[2] << "\n";
}

// The conjugate gradient needs M^-1 symmetric and positive definite: check
// <M^-1 u, v> = <u, M^-1 v> and <M^-1 u, u> > 0 for the multigrid cycle on
// the SPH matrix, with one thread and with two (the block smoother).
TEST(PressureSolvers, MultigridCycleIsSymmetricPositiveDefinite)
{
    ISPH_TWO_DIMENSIONAL_SCENE("a plane lattice of particles");
    const SphSystem s = sphSystem(40);
    const auto n = static_cast<std::size_t>(s.A.rows());
    std::vector<int> diagonal(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        for (int e = s.A.outerIndexPtr()[i]; e < s.A.outerIndexPtr()[i + 1]; ++e)
            if (static_cast<std::size_t>(s.A.innerIndexPtr()[e]) == i)
                diagonal[i] = e;
    }
    AggregationMultigridPreconditioner M;
    std::string message;
    ASSERT_TRUE(M.build(s.A, diagonal, message)) << message;
    EXPECT_GE(M.levels(), 3u);
    EXPECT_LE(M.unknowns(M.levels() - 1), AggregationMultigridPreconditioner::coarsestSize);
    std::mt19937 rng(3);
    std::normal_distribution<scalar> normal;
    for (const int team : {1, 2})
    {
        for (int trial = 0; trial < 3; ++trial)
        {
            ScalarField u(n), v(n), Mu(n), Mv(n);
            for (std::size_t i = 0; i < n; ++i)
                u[i] = normal(rng), v[i] = normal(rng);
#pragma omp parallel num_threads(team)
            {
                M.apply(u.data(), Mu.data(), omp_get_thread_num(), omp_get_num_threads());
                M.apply(v.data(), Mv.data(), omp_get_thread_num(), omp_get_num_threads());
            }
            const scalar scale = Mu.norm() * v.norm();
            EXPECT_NEAR(Mu.dot(v), u.dot(Mv), 1e-10 * scale) << team << " thread(s)";
            EXPECT_GT(Mu.dot(u), 0) << team << " thread(s)";
        }
    }
}

// A matrix large enough for the team to share the finest levels, one
// aggregation block a thread (the cycle's aligned path, fewer barriers):
// still one fixed symmetric positive definite operator.
TEST(PressureSolvers, MultigridCycleSharedByTheTeamIsSymmetric)
{
    const SparseMatrix A = poisson2D(110); // 12 100 unknowns: two shared levels
    const auto n = static_cast<std::size_t>(A.rows());
    std::vector<int> diagonal(n);
    for (std::size_t i = 0; i < n; ++i)
        for (int e = A.outerIndexPtr()[i]; e < A.outerIndexPtr()[i + 1]; ++e)
            if (static_cast<std::size_t>(A.innerIndexPtr()[e]) == i)
                diagonal[i] = e;
    const int threads = omp_get_max_threads();
    omp_set_num_threads(2); // the build makes one aggregation block a thread
    AggregationMultigridPreconditioner M;
    std::string message;
    const bool built = M.build(A, diagonal, message);
    omp_set_num_threads(threads);
    ASSERT_TRUE(built) << message;
    ASSERT_GE(M.unknowns(1), 2000u); // the second level is shared too
    std::mt19937 rng(5);
    std::normal_distribution<scalar> normal;
    for (int trial = 0; trial < 3; ++trial)
    {
        ScalarField u(n), v(n), Mu(n), Mv(n), Mu2(n);
        for (std::size_t i = 0; i < n; ++i)
            u[i] = normal(rng), v[i] = normal(rng);
#pragma omp parallel num_threads(2)
        {
            M.apply(u.data(), Mu.data(), omp_get_thread_num(), omp_get_num_threads());
            M.apply(v.data(), Mv.data(), omp_get_thread_num(), omp_get_num_threads());
            M.apply(u.data(), Mu2.data(), omp_get_thread_num(), omp_get_num_threads());
        }
        const scalar scale = Mu.norm() * v.norm();
        EXPECT_NEAR(Mu.dot(v), u.dot(Mv), 1e-10 * scale);
        EXPECT_GT(Mu.dot(u), 0);
        EXPECT_EQ((Mu - Mu2).norm(), 0.0) << "the same input gave another output";
    }
    // A team of another size than the build's takes the general path.
    for (const int team : {1, 2})
    {
        ScalarField u = ScalarField::Ones(static_cast<Eigen::Index>(n)), Mu(n);
#pragma omp parallel num_threads(team)
        M.apply(u.data(), Mu.data(), omp_get_thread_num(), omp_get_num_threads());
        EXPECT_TRUE(Mu.allFinite()) << team;
        EXPECT_GT(Mu.dot(u), 0) << team;
    }
}

TEST(PressureSolvers, RelTolStopsEarlier)
{
    const SparseMatrix A = poisson2D(30);
    const ScalarField b = ScalarField::Ones(A.rows());
    PressureSolverControls c;
    c.preconditioner = "DIC";
    c.tolerance = 1e-12;
    c.relTol = 1e-3;
    ScalarField x = ScalarField::Zero(A.rows());
    const SolverPerformance perf = PressureSolver::New(c)->solve(A, b, x);
    EXPECT_TRUE(perf.converged);
    EXPECT_LE(perf.finalResidual, 1.0002e-3 * perf.initialResidual);
    EXPECT_GT(perf.finalResidual, 1e-8);
}

TEST(PressureSolvers, OneIterationIsNotConvergence)
{
    ISPH_TWO_DIMENSIONAL_SCENE("a plane lattice of particles");
    const SphSystem s = sphSystem(30);
    for (const auto& [solver, preconditioner] : allSolvers)
    {
        if (solver == "CHOLMOD" || solver == "UMFPACK")
            continue;
        PressureSolverControls c;
        c.solver = solver;
        c.preconditioner = preconditioner;
        c.maxIter = 1;
        ScalarField x = ScalarField::Zero(s.b.size());
        SolverPerformance perf;
        EXPECT_NO_THROW(perf = PressureSolver::New(c)->solve(s.A, s.b, x));
        EXPECT_FALSE(perf.converged) << solver << " " << preconditioner;
        EXPECT_FALSE(perf.message.empty()) << solver << " " << preconditioner;
        EXPECT_LE(perf.iterations, 1);
    }
}

TEST(PressureSolvers, SingularMatricesAreReported)
{
    // The 1D Laplacian with Neumann ends: singular (constants in its null
    // space), and b = (1, 0, ..., 0) is not in its range.
    const int n = 50;
    std::vector<Eigen::Triplet<scalar>> t;
    for (int i = 0; i < n; ++i)
    {
        t.emplace_back(i, i, (i == 0 || i == n - 1) ? 1.0 : 2.0);
        if (i > 0)
            t.emplace_back(i, i - 1, -1.0);
        if (i + 1 < n)
            t.emplace_back(i, i + 1, -1.0);
    }
    SparseMatrix neumann(n, n);
    neumann.setFromTriplets(t.begin(), t.end());
    ScalarField b = ScalarField::Zero(n);
    b[0] = 1;

    // A zero row (a particle coupled to nothing).
    SparseMatrix zeroRow = poisson2D(5);
    for (SparseMatrix::InnerIterator it(zeroRow, 12); it; ++it)
        it.valueRef() = 0;
    for (int k = 0; k < zeroRow.outerSize(); ++k)
        for (SparseMatrix::InnerIterator it(zeroRow, k); it; ++it)
            if (it.col() == 12)
                it.valueRef() = 0;
    const ScalarField ones = ScalarField::Ones(zeroRow.rows());

    for (const std::string& pre : ourPreconditioners)
    {
        PressureSolverControls c;
        c.preconditioner = pre;
        c.maxIter = 500;
        for (const auto& [A, rhs] :
             {std::pair<const SparseMatrix&, const ScalarField&>{neumann, b}, {zeroRow, ones}})
        {
            ScalarField x = ScalarField::Zero(rhs.size());
            SolverPerformance perf;
            EXPECT_NO_THROW(perf = PressureSolver::New(c)->solve(A, rhs, x));
            EXPECT_FALSE(perf.converged) << pre;
            EXPECT_FALSE(perf.message.empty()) << pre;
        }
    }
    // The zero row is named as such.
    PressureSolverControls c;
    ScalarField x = ScalarField::Zero(ones.size());
    const SolverPerformance perf = PressureSolver::New(c)->solve(zeroRow, ones, x);
    EXPECT_NE(perf.message.find("row 12"), std::string::npos) << perf.message;
}

// auto: blockMIC0 below multigridAbove unknowns, AMG from there on, each
// matrix on its own; the log names the one used.
TEST(PressureSolvers, AutoChoosesByTheNumberOfUnknowns)
{
    const SparseMatrix A = poisson2D(30); // 900 unknowns
    const ScalarField b = ScalarField::Ones(A.rows());
    for (const auto& [above, expected] :
         {std::pair<std::size_t, std::string>{901, "blockMIC0PCG"}, {900, "AMGPCG"}})
    {
        PressureSolverControls c;
        c.preconditioner = "auto";
        c.multigridAbove = above;
        c.tolerance = 1e-10;
        ScalarField x = ScalarField::Zero(A.rows());
        const auto solver = PressureSolver::New(c);
        const SolverPerformance perf = solver->solve(A, b, x);
        EXPECT_TRUE(perf.converged) << above;
        EXPECT_EQ(perf.solverName, expected) << above;
        EXPECT_LE(normalisedResidual(A, b, x), 1.01e-10) << above;
        // A smaller matrix with the same solver takes the other one.
        const SparseMatrix small = poisson2D(10);
        ScalarField y = ScalarField::Zero(small.rows());
        EXPECT_EQ(solver->solve(small, ScalarField::Ones(small.rows()), y).solverName,
                  "blockMIC0PCG");
    }
}

TEST(PressureSolvers, UnknownPreconditionerIsAFatalError)
{
    PressureSolverControls c;
    c.preconditioner = "GAMG";
    EXPECT_ANY_THROW(PressureSolver::New(c));
    c.solver = "EigenPCG";
    c.preconditioner = "DIC";
    EXPECT_ANY_THROW(PressureSolver::New(c));
}
