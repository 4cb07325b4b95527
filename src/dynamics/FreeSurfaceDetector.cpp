#include "dynamics/FreeSurfaceDetector.hpp"

#include "dynamics/SphModel.hpp"
#include "neighbourhood/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"

#include <cmath>

namespace isph
{

std::size_t DensityThresholdDetector::detect(ParticleSet& p, const NeighbourList&) const
{
    const std::size_t n = p.size();
    const auto dummy = static_cast<std::uint8_t>(ParticleType::dummy);
    std::size_t fluidOnSurface = 0;
#pragma omp parallel for schedule(static) reduction(+ : fluidOnSurface)
    for (std::size_t a = 0; a < n; ++a)
    {
        const bool surface = p.type[a] != dummy && p.density[a] < threshold_;
        p.freeSurface[a] = surface ? 1 : 0;
        if (surface && isFluid(p.type[a]))
            ++fluidOnSurface;
    }
    return fluidOnSurface;
}

std::unique_ptr<FreeSurfaceDetector> makeFreeSurfaceDetector(const SphModel& model)
{
    if (model.freeSurfaceDivergence > 0)
        return std::make_unique<DensityAndDivergenceDetector>(
            model.freeSurfaceRatio, model.rho0, model.freeSurfaceDivergence, model.kernel,
            model.mass, model.freeSurfaceGapRatio);
    return std::make_unique<DensityThresholdDetector>(model.freeSurfaceRatio, model.rho0);
}

scalar DensityAndDivergenceDetector::positionDivergence(const ParticleSet& p,
                                                        const NeighbourList& nl,
                                                        std::size_t a) const
{
    const scalar r2max = kernel_.radius() * kernel_.radius();
    scalar divergence = 0;
    for (const std::int32_t* it = nl.begin(a); it != nl.end(a); ++it)
    {
        const auto b = static_cast<std::size_t>(*it);
        const scalar r2 = (p.position[a] - p.position[b]).squaredNorm();
        if (r2 >= r2max || r2 == 0)
            continue;
        const scalar r = std::sqrt(r2);
        divergence -= r * kernel_.dWdr(r);
    }
    return divergence * mass_ / rho0_;
}

std::size_t DensityAndDivergenceDetector::detect(ParticleSet& p, const NeighbourList& nl) const
{
    const std::size_t n = p.size();
    const auto dummy = static_cast<std::uint8_t>(ParticleType::dummy);
    std::size_t fluidOnSurface = 0;
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : fluidOnSurface)
    for (std::size_t a = 0; a < n; ++a)
    {
        // The sum is only needed where the density test fires (a few percent).
        const bool surface =
            p.type[a] != dummy && p.density[a] < threshold_ &&
            (p.density[a] < gapFloor_ || positionDivergence(p, nl, a) < divergenceThreshold_);
        p.freeSurface[a] = surface ? 1 : 0;
        if (surface && isFluid(p.type[a]))
            ++fluidOnSurface;
    }
    return fluidOnSurface;
}

} // namespace isph
