#include "dynamics/FreeSurfaceDetector.hpp"

#include "dictionary/ModelTable.hpp"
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

namespace
{
// beta in (0, 1): 1 would put every particle of a flat surface's second row
// on the surface too, 0 none at all.
scalar readDensityRatio(const ModelCoefficients& c)
{
    const scalar beta = c.get<double>("densityRatio", 0.99);
    c.require(beta > 0 && beta < 1, "densityRatio", "a value in (0, 1)", beta);
    return beta;
}

const ModelTable<FreeSurfaceDetector, const SphModel&>& detectorTable()
{
    static const ModelTable<FreeSurfaceDetector, const SphModel&> table(
        "freeSurface", "densityThreshold",
        {{"densityThreshold",
          [](const ModelCoefficients& c, const SphModel& m) -> std::unique_ptr<FreeSurfaceDetector>
          { return std::make_unique<DensityThresholdDetector>(readDensityRatio(c), m.rho0); }},
         {"densityAndDivergence",
          [](const ModelCoefficients& c, const SphModel& m) -> std::unique_ptr<FreeSurfaceDetector>
          {
              const scalar beta = readDensityRatio(c);
              // div r is dim for a full support, about dim/2 at a flat
              // surface; Lee et al. (2008) take 1.5 in 2D.
              const scalar divergence = c.get<double>("positionDivergence", 0.75 * dim);
              c.require(divergence > 0 && divergence < dim, "positionDivergence",
                        "a value in (0, " + std::to_string(dim) + ")", divergence);
              const scalar gap = c.get<double>("gapDensityRatio", 0.0);
              c.require(gap >= 0 && gap <= beta, "gapDensityRatio", "a value in [0, densityRatio]",
                        gap);
              return std::make_unique<DensityAndDivergenceDetector>(beta, m.rho0, divergence,
                                                                    m.kernel, m.mass, gap);
          }}});
    return table;
}
} // namespace

std::unique_ptr<FreeSurfaceDetector>
FreeSurfaceDetector::New(const Dictionary& sphSchemes, const SphModel& model, std::string* summary)
{
    return detectorTable().New(sphSchemes, summary, model);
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
