#include "pressure/PressurePoissonEquation.hpp"

#include "neighbourhood/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"
#include "pressure/Preconditioner.hpp"

#include <algorithm>
#include <cmath>

#include <omp.h>

namespace isph
{

void PressurePoissonEquation::assemble(const ParticleSet& p, const NeighbourList& nl,
                                       const LaplacianCoefficients& laplacian,
                                       const std::vector<scalar>& sourceOf,
                                       const SurfaceCondition& surface)
{
    const std::size_t n = p.size();
    const auto dummy = static_cast<std::uint8_t>(ParticleType::dummy);
    const bool ghost = surface.ghostDistance != nullptr;

    unknownOf_.assign(n, -1);
    particleOf_.clear();
    for (std::size_t i = 0; i < n; ++i)
    {
        // With the ghost condition a free-surface particle with a ghost
        // distance is an unknown if it has a row: a wall particle no fluid
        // reaches has none (NeighbourList::build), and as an unknown it
        // would break the matrix's symmetry; it stays at P = 0, as does a
        // free-surface particle without a ghost distance (spray).
        if (p.type[i] != dummy &&
            (!p.freeSurface[i] || (ghost && (*surface.ghostDistance)[i] > 0 && nl.count(i) > 0)))
        {
            unknownOf_[i] = static_cast<std::int32_t>(particleOf_.size());
            particleOf_.push_back(i);
        }
    }
    const std::size_t m = particleOf_.size();
    const SmoothingKernel& kernel = laplacian.kernel;
    const scalar mass = laplacian.mass;
    const scalar r2max = kernel.radius() * kernel.radius();
    const scalar eta2 = laplacian.eta2;

    // Pass 1: entries per row (diagonal + unknown neighbours within the radius).
    A_.resize(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(m));
    int* outer = A_.outerIndexPtr();
    outer[0] = 0;
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < m; ++k)
    {
        const std::size_t a = particleOf_[k];
        int count = 1;
        for (const std::int32_t* it = nl.begin(a); it != nl.end(a); ++it)
        {
            const auto b = static_cast<std::size_t>(*it);
            if (unknownOf_[b] >= 0 && (p.position[a] - p.position[b]).squaredNorm() < r2max)
                ++count;
        }
        outer[k + 1] = count;
    }
    for (std::size_t k = 0; k < m; ++k)
        outer[k + 1] += outer[k];
    A_.resizeNonZeros(outer[m]);
    int* inner = A_.innerIndexPtr();
    scalar* value = A_.valuePtr();

    // Pass 2: coefficients, source and initial guess.
    b_.resize(static_cast<Eigen::Index>(m));
    x_.resize(static_cast<Eigen::Index>(m));
    std::vector<std::uint8_t> touchesSurface(m, 0);
    isolated_.assign(m, 0);
    if (surface.value && !ghost)
        surfaceValue_ = *surface.value;
    else
        surfaceValue_.clear();
    const bool dirichletValues = !surfaceValue_.empty();
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < m; ++k)
    {
        const std::size_t a = particleOf_[k];
        int pos = outer[k];
        int diagonalPos = -1;
        scalar diagonal = 0;
        scalar dirichlet = 0; // sum over free-surface neighbours of c_ab P_b
        const bool ghostRow = ghost && (*surface.ghostDistance)[a] > 0;
        Vector present = Vector::Zero(); // ghostRow: sum_b c_ab r_ab
        for (const std::int32_t* it = nl.begin(a); it != nl.end(a); ++it)
        {
            const auto b = static_cast<std::size_t>(*it);
            if (p.type[b] == dummy && !ghostRow)
                continue;
            const Vector rab = p.position[a] - p.position[b];
            const scalar r2 = rab.squaredNorm();
            if (r2 >= r2max)
                continue;
            const scalar r = std::sqrt(r2);
            const scalar rhoSum = p.density[a] + p.density[b];
            // One division a pair: the sweeps are bound by them.
            const scalar c = -8 * mass * kernel.dWdr(r) * r / (rhoSum * rhoSum * (r2 + eta2));
            if (ghostRow)
            {
                present += c * rab;
                if (p.type[b] == dummy)
                    continue;
            }
            diagonal += c;
            const std::int32_t col = unknownOf_[b];
            if (col < 0)
            {
                touchesSurface[k] = 1;
                if (dirichletValues)
                    dirichlet += c * surfaceValue_[b];
                continue; // free-surface neighbour: its known P_b moves to the right
            }
            if (diagonalPos < 0 && static_cast<std::size_t>(col) > k)
            {
                diagonalPos = pos;
                inner[pos++] = static_cast<int>(k);
            }
            inner[pos] = col;
            value[pos++] = -c;
        }
        if (diagonalPos < 0)
        {
            diagonalPos = pos;
            inner[pos++] = static_cast<int>(k);
        }
        if (ghostRow)
        {
            const scalar missing = present.norm() / (*surface.ghostDistance)[a];
            diagonal += missing;
            if (missing > 0)
                touchesSurface[k] = 1;
        }
        // A particle coupled to nothing (all neighbours dummies) cannot hold a
        // pressure: pin it to P = 0 rather than leave a zero row.
        const bool isolated = !(diagonal > 0);
        value[diagonalPos] = isolated ? 1 : diagonal;
        b_[static_cast<Eigen::Index>(k)] = isolated ? 0 : sourceOf[a] + dirichlet;
        x_[static_cast<Eigen::Index>(k)] = p.pressure[a];
        if (isolated)
        {
            touchesSurface[k] = 1;
            isolated_[k] = 1;
        }
    }
    pinFloatingGroups(touchesSurface);
}

void PressurePoissonEquation::pinFloatingGroups(const std::vector<std::uint8_t>& touchesSurface)
{
    // The rows connected to a row that touches the free surface; the rest
    // form groups without a Dirichlet condition.  The search runs on the
    // team: each thread walks the rows of its own block (a breadth-first
    // search that stays inside it), then the rows with a column in another
    // block pick up what the other blocks reached, and the blocks search
    // again from them, until nothing changes.  The set reached is the same
    // as one search's over the whole matrix (the rows connected to a seed),
    // without a serial pass over every coupling each step (0.86 ms of the
    // 3.3 ms assembly at 20 000 fluid particles on two threads).
    const auto m = static_cast<std::size_t>(A_.rows());
    const int* outer = A_.outerIndexPtr();
    const int* inner = A_.innerIndexPtr();
    std::vector<std::uint8_t>& reached = reached_;
    reached = touchesSurface;
    std::size_t reachedCount = 0;
    bool changed = true;
#pragma omp parallel reduction(+ : reachedCount)
    {
        const int team = omp_get_num_threads();
        const auto block = rowRange(m, omp_get_thread_num(), team);
        const int lo = static_cast<int>(block.first), hi = static_cast<int>(block.second);
        std::vector<std::int32_t> queue;
        std::vector<std::int32_t> seeds; // rows of this block newly reached from another
        for (std::size_t k = block.first; k < block.second; ++k)
            if (reached[k])
                queue.push_back(static_cast<std::int32_t>(k));
        // A row of the block with a column outside it: its first or its
        // last column lies outside.  The rows' columns are ascending (the
        // pair lists are, and assemble() places the diagonal by that order;
        // the solvers' diagonal search and the multigrid cycle rely on it
        // too).  Scanning every column instead cost 0.15 ms more a step at
        // 20 000 fluid particles.
        std::vector<std::int32_t> boundary;
        for (int k = lo; k < hi; ++k)
            if (outer[k + 1] > outer[k] && (inner[outer[k]] < lo || inner[outer[k + 1] - 1] >= hi))
                boundary.push_back(k);
        while (true)
        {
            // Search within the block from the queue (this thread's rows only).
            for (std::size_t head = 0; head < queue.size(); ++head)
            {
                const auto k = static_cast<std::size_t>(queue[head]);
                for (int e = outer[k]; e < outer[k + 1]; ++e)
                {
                    const int j = inner[e];
                    if (j >= lo && j < hi && !reached[static_cast<std::size_t>(j)])
                    {
                        reached[static_cast<std::size_t>(j)] = 1;
                        queue.push_back(j);
                    }
                }
            }
            queue.clear();
#pragma omp barrier
#pragma omp single
            changed = false;
            // (implicit barrier) Each unreached boundary row that couples to
            // a reached row of another block is reached; it is marked after
            // the barrier, so that no thread reads a flag another writes.
            seeds.clear();
            for (const std::int32_t k : boundary)
            {
                if (reached[static_cast<std::size_t>(k)])
                    continue;
                for (int e = outer[k]; e < outer[k + 1]; ++e)
                {
                    const int j = inner[e];
                    if ((j < lo || j >= hi) && reached[static_cast<std::size_t>(j)])
                    {
                        seeds.push_back(k);
                        break;
                    }
                }
            }
#pragma omp barrier
            for (const std::int32_t k : seeds)
            {
                reached[static_cast<std::size_t>(k)] = 1;
                queue.push_back(k);
            }
            if (!seeds.empty())
            {
#pragma omp atomic write
                changed = true;
            }
#pragma omp barrier
            bool again;
#pragma omp atomic read
            again = changed;
            if (!again)
                break;
            // (The barrier after the next search keeps single's reset of
            // `changed` after every thread's read.)
        }
        for (std::size_t k = block.first; k < block.second; ++k)
            reachedCount += reached[k];
    }
    pinned_ = m - reachedCount;
    isPinned_.assign(m, 0);
    if (pinned_ == 0)
        return;
    scalar* value = A_.valuePtr();
    for (std::size_t k = 0; k < m; ++k)
    {
        if (reached[k])
            continue;
        isPinned_[k] = 1;
        // The whole group is unreached, so zeroing its rows keeps A symmetric.
        for (int e = outer[k]; e < outer[k + 1]; ++e)
            value[e] = static_cast<std::size_t>(inner[e]) == k ? 1 : 0;
        b_[static_cast<Eigen::Index>(k)] = 0;
        x_[static_cast<Eigen::Index>(k)] = 0;
    }
}

void PressurePoissonEquation::setSource(const std::vector<scalar>& sourceOf)
{
    const std::size_t m = particleOf_.size();
    for (std::size_t k = 0; k < m; ++k)
    {
        const bool zero = isolated_[k] || (!isPinned_.empty() && isPinned_[k]);
        b_[static_cast<Eigen::Index>(k)] = zero ? 0 : sourceOf[particleOf_[k]];
    }
    x_.setZero(static_cast<Eigen::Index>(m));
    surfaceValue_.clear(); // the second equation's surface is at 0
}

void PressurePoissonEquation::distribute(ParticleSet& p) const
{
    const std::size_t n = p.size();
    const auto dummy = static_cast<std::uint8_t>(ParticleType::dummy);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (p.type[i] == dummy)
            continue;
        const std::int32_t k = unknownOf_[i];
        p.pressure[i] = k >= 0 ? x_[k] : (surfaceValue_.empty() ? 0 : surfaceValue_[i]);
        if (k >= 0 && isPinned_[static_cast<std::size_t>(k)])
        {
            p.pressure[i] = 0;
            p.freeSurface[i] = 1;
        }
    }
}

} // namespace isph
