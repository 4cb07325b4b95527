#include "pressure/ConjugateGradient.hpp"

#include "core/TeamBarrier.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <tuple>
#include <utility>

namespace isph
{

namespace
{
// One partial sum per thread, on its own cache line.
struct alignas(64) PartialSum
{
    scalar value[2] = {0, 0};
};

// Restarts from the true residual allowed when the recurrence residual has
// converged but the true one has not (round-off drift).
constexpr int maxRestarts = 5;
} // namespace

ConjugateGradient::ConjugateGradient(const PressureSolverControls& controls,
                                     std::unique_ptr<Preconditioner> preconditioner)
    : controls_(controls), preconditioner_(std::move(preconditioner))
{
}

bool ConjugateGradient::findDiagonal(const SparseMatrix& A, std::string& message)
{
    const auto n = static_cast<int>(A.rows());
    const int* outer = A.outerIndexPtr();
    const int* inner = A.innerIndexPtr();
    const scalar* value = A.valuePtr();
    diagonal_.resize(static_cast<std::size_t>(n));
    int badRow = n;
#pragma omp parallel for schedule(static) reduction(min : badRow)
    for (int i = 0; i < n; ++i)
    {
        const int* found = std::lower_bound(inner + outer[i], inner + outer[i + 1], i);
        const bool ok = found != inner + outer[i + 1] && *found == i && value[found - inner] > 0 &&
                        std::isfinite(value[found - inner]);
        diagonal_[static_cast<std::size_t>(i)] = ok ? static_cast<int>(found - inner) : -1;
        if (!ok)
            badRow = std::min(badRow, i);
    }
    if (badRow < n)
    {
        message = "row " + std::to_string(badRow) +
                  " has no positive diagonal: the matrix is singular or not positive definite";
        return false;
    }
    return true;
}

SolverPerformance ConjugateGradient::solve(const SparseMatrix& Ain, const ScalarField& bField,
                                           ScalarField& xField)
{
    SolverPerformance perf;
    perf.solverName = preconditioner_->name() + "PCG";
    const auto n = static_cast<std::size_t>(bField.size());
    if (static_cast<std::size_t>(xField.size()) != n)
        xField.setZero(static_cast<Eigen::Index>(n));
    const scalar bNorm = bField.norm();
    if (bNorm == 0)
    {
        xField.setZero();
        perf.converged = true;
        return perf;
    }
    SparseMatrix compressedCopy;
    const SparseMatrix* Aptr = &Ain;
    if (!Ain.isCompressed())
    {
        compressedCopy = Ain;
        compressedCopy.makeCompressed();
        Aptr = &compressedCopy;
    }
    const SparseMatrix& A = *Aptr;
    const double setupStart = omp_get_wtime();
    const bool built =
        findDiagonal(A, perf.message) && preconditioner_->build(A, diagonal_, perf.message);
    perf.setupTime = omp_get_wtime() - setupStart;
    perf.solverName = preconditioner_->name() + "PCG"; // auto's choice for this matrix
    if (!built)
    {
        perf.initialResidual = normalisedResidual(A, bField, xField);
        perf.finalResidual = perf.initialResidual;
        return perf;
    }

    r_.resize(n);
    z_.resize(n);
    p_.resize(n);
    q_.resize(n);
    const int* outer = A.outerIndexPtr();
    const int* inner = A.innerIndexPtr();
    const scalar* a = A.valuePtr();
    const scalar* b = bField.data();
    scalar* x = xField.data();
    scalar* r = r_.data();
    scalar* z = z_.data();
    scalar* p = p_.data();
    scalar* q = q_.data();
    const Preconditioner& M = *preconditioner_;
    const scalar bNorm2 = bNorm * bNorm;
    const int maxIter = controls_.maxIter;

    const int threads = omp_get_max_threads();
    std::vector<PartialSum> partial(2 * static_cast<std::size_t>(threads));

    // Results, written by thread 0.
    scalar initialResidual = 0;
    scalar finalResidual = 0;
    int iterations = 0;
    bool converged = false;
    std::string failure;

    // The region's barriers spin briefly before sleeping (TeamBarrier.hpp);
    // the preconditioner's cycle passes the same one.
    std::optional<TeamBarrier> barrier;
#pragma omp parallel num_threads(threads)
    {
        const int tid = omp_get_thread_num();
        const int team = omp_get_num_threads();
#pragma omp single
        {
            barrier.emplace(team);
            preconditioner_->useBarrier(&*barrier);
        } // (implicit barrier)
        const auto sync = [&]() { barrier->wait(); };
        const auto [first, last] = rowRange(n, tid, team);
        const bool local = M.isLocal(team);
        int round = 0;
        // The sums over the team of each thread's (u, v), in thread order;
        // the two alternating buffers make one barrier per sum enough.
        auto teamSum = [&](scalar u, scalar v)
        {
            PartialSum* buffer = partial.data() + (round++ & 1) * threads;
            buffer[tid].value[0] = u;
            buffer[tid].value[1] = v;
            sync();
            std::pair<scalar, scalar> sum{0, 0};
            for (int t = 0; t < team; ++t)
            {
                sum.first += buffer[t].value[0];
                sum.second += buffer[t].value[1];
            }
            return sum;
        };
        auto applyM = [&]()
        {
            if (!local)
                sync();
            M.apply(r, z, tid, team);
        };
        // r = b - A x on the thread's rows; returns |r|^2 (after a barrier).
        auto trueResidual = [&]()
        {
            scalar sum = 0;
            for (std::size_t i = first; i < last; ++i)
            {
                scalar s = b[i];
                for (int e = outer[i]; e < outer[i + 1]; ++e)
                    s -= a[e] * x[inner[e]];
                r[i] = s;
                sum += s * s;
            }
            return teamSum(sum, 0).first;
        };

        scalar rr = trueResidual();
        const scalar initial = std::sqrt(rr / bNorm2);
        const scalar target = std::max(controls_.tolerance, controls_.relTol * initial);
        const scalar targetRR = target * target * bNorm2;
        int it = 0;
        int restarts = 0;
        bool ok = rr <= targetRR;
        bool done = ok;
        std::string why;
        while (!done)
        {
            // (Re)start from the residual in r: p = z = M^-1 r.
            applyM();
            scalar sum = 0;
            for (std::size_t i = first; i < last; ++i)
            {
                p[i] = z[i];
                sum += r[i] * z[i];
            }
            scalar rz = teamSum(sum, 0).first; // p complete after this barrier
            bool broke = false;
            while (it < maxIter)
            {
                // q = A p and p.q
                sum = 0;
                for (std::size_t i = first; i < last; ++i)
                {
                    scalar s = 0;
                    for (int e = outer[i]; e < outer[i + 1]; ++e)
                        s += a[e] * p[inner[e]];
                    q[i] = s;
                    sum += p[i] * s;
                }
                const scalar pq = teamSum(sum, 0).first;
                if (!(pq > 0) || !std::isfinite(pq) || !(rz > 0) || !std::isfinite(rz))
                {
                    broke = true;
                    why = "breakdown in iteration " + std::to_string(it + 1) +
                          " (p.Ap or r.M^-1 r not positive): the matrix is singular or not "
                          "positive definite";
                    break;
                }
                const scalar alpha = rz / pq;
                for (std::size_t i = first; i < last; ++i)
                {
                    x[i] += alpha * p[i];
                    r[i] -= alpha * q[i];
                }
                // z = M^-1 r, then r.r and r.z in one sum.
                applyM();
                scalar sumRR = 0;
                sum = 0;
                for (std::size_t i = first; i < last; ++i)
                {
                    sumRR += r[i] * r[i];
                    sum += r[i] * z[i];
                }
                scalar rzNew;
                std::tie(rr, rzNew) = teamSum(sumRR, sum);
                ++it;
                if (rr <= targetRR || it >= maxIter)
                    break;
                const scalar beta = rzNew / rz;
                rz = rzNew;
                for (std::size_t i = first; i < last; ++i)
                    p[i] = z[i] + beta * p[i];
                sync();
            }
            // Confirm with the true residual (x is complete: a barrier
            // follows its last update).
            rr = trueResidual();
            if (broke)
                break;
            if (rr <= targetRR * 1.0002)
            {
                ok = true;
                break;
            }
            if (it >= maxIter)
            {
                why = "no convergence in maxIter = " + std::to_string(maxIter) + " iterations";
                break;
            }
            if (++restarts > maxRestarts)
            {
                why = "stagnation at the residual " + std::to_string(std::sqrt(rr / bNorm2)) +
                      " (round-off; tolerance too tight?)";
                break;
            }
        }
        if (tid == 0)
        {
            initialResidual = initial;
            finalResidual = std::sqrt(rr / bNorm2);
            iterations = it;
            converged = ok && std::isfinite(finalResidual);
            failure = why;
        }
    }

    preconditioner_->useBarrier(nullptr);
    perf.initialResidual = initialResidual;
    perf.finalResidual = finalResidual;
    perf.iterations = iterations;
    perf.converged = converged;
    if (!converged)
        perf.message = failure.empty() ? "the solution is not finite (singular matrix?)" : failure;
    return perf;
}

} // namespace isph
