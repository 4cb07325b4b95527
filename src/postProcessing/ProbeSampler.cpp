#include "postProcessing/ProbeSampler.hpp"

#include "particles/ParticleSet.hpp"

#include <omp.h>

#include <array>
#include <cmath>

namespace isph
{

ProbeSampler::ProbeSampler(std::vector<Vector> points, const SmoothingKernel& kernel)
    : points_(std::move(points)), kernel_(kernel)
{
    if (points_.empty())
        return;
    grid_.fit(points_, kernel_.radius());
    grid_.sortByCell(points_, order_, cellStart_);
}

ProbeValues ProbeSampler::sample(const ParticleSet& p, scalar mass) const
{
    const std::size_t m = points_.size();
    ProbeValues out;
    out.p.assign(m, 0);
    out.U.assign(m, Vector::Zero());
    out.weight.assign(m, 0);
    if (m == 0)
        return out;
    const scalar r2max = kernel_.radius() * kernel_.radius();
    const std::size_t n = p.size();
    // Per-thread sums, added in thread order: the same numbers for the same
    // thread count, and no atomics in the particle loop.
    const int threads = omp_get_max_threads();
    std::vector<scalar> wSum(m * threads, 0), pSum(m * threads, 0);
    std::vector<Vector> uSum(m * threads, Vector::Zero());
#pragma omp parallel num_threads(threads)
    {
        const std::size_t base = m * static_cast<std::size_t>(omp_get_thread_num());
#pragma omp for schedule(static)
        for (std::size_t b = 0; b < n; ++b)
        {
            // A particle outside the grid (the points' box grown by a cell,
            // the support) reaches no point and skips the lookup of the cells
            // around it: a case's few probes sit in a corner of the water,
            // most particles far from them.
            if (!isFluid(p.type[b]) || !grid_.contains(p.position[b]))
                continue;
            const std::array<long, dim> c = grid_.cellCoordinates(p.position[b]);
            grid_.forEachCellAround(c, cellStart_,
                                    [&](std::size_t first, std::size_t last)
                                    {
                                        for (std::size_t s = first; s < last; ++s)
                                        {
                                            const std::size_t i = order_[s];
                                            const scalar r2 =
                                                (points_[i] - p.position[b]).squaredNorm();
                                            if (r2 >= r2max)
                                                continue;
                                            const scalar w =
                                                kernel_.W(std::sqrt(r2)) * mass / p.density[b];
                                            wSum[base + i] += w;
                                            pSum[base + i] += w * p.pressure[b];
                                            uSum[base + i] += w * p.velocity[b];
                                        }
                                    });
        }
    }
    for (int t = 0; t < threads; ++t)
    {
        for (std::size_t i = 0; i < m; ++i)
        {
            const std::size_t j = m * static_cast<std::size_t>(t) + i;
            out.weight[i] += wSum[j];
            out.p[i] += pSum[j];
            out.U[i] += uSum[j];
        }
    }
    for (std::size_t i = 0; i < m; ++i)
    {
        if (out.weight[i] > 0)
        {
            out.p[i] /= out.weight[i];
            out.U[i] /= out.weight[i];
        }
    }
    return out;
}

} // namespace isph
