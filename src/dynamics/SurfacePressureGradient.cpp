#include "dynamics/SurfacePressureGradient.hpp"

#include "dictionary/ModelTable.hpp"

#include "dynamics/SphModel.hpp"
#include "neighbourhood/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"

#include <Eigen/LU>

#include <cmath>

namespace isph
{

DifferenceSums differenceSums(const ParticleSet& p, const NeighbourList& nl, const SphModel& model,
                              std::size_t a)
{
    const scalar r2max = model.kernel.radius() * model.kernel.radius();
    DifferenceSums s;
    for (const std::int32_t* it = nl.begin(a); it != nl.end(a); ++it)
    {
        const auto b = static_cast<std::size_t>(*it);
        if (!isFluid(p.type[b]) && p.freeSurface[b] && p.pressure[b] <= 0)
            continue; // a dry wall: no sample of the water's pressure
        const Vector rab = p.position[a] - p.position[b];
        const scalar r2 = rab.squaredNorm();
        if (r2 >= r2max || r2 == 0)
            continue; // outside the support (the list holds a skin)
        const scalar r = std::sqrt(r2);
        const Vector Vb_gradW = (model.mass / p.density[b] * model.kernel.gradientFactor(r)) * rab;
        s.sum += (p.pressure[b] - p.pressure[a]) * Vb_gradW;
        s.K -= Vb_gradW * rab.transpose();
    }
    return s;
}

namespace
{
// Whether a solid (wall or dummy) particle lies within a's support.
bool seesASolid(const ParticleSet& p, const NeighbourList& nl, scalar r2max, std::size_t a)
{
    for (const std::int32_t* it = nl.begin(a); it != nl.end(a); ++it)
    {
        const auto b = static_cast<std::size_t>(*it);
        if (!isFluid(p.type[b]) && (p.position[a] - p.position[b]).squaredNorm() < r2max)
            return true;
    }
    return false;
}
} // namespace

void correctSurfacePressureGradient(const ParticleSet& p, const NeighbourList& nl,
                                    const SphModel& model, std::vector<Vector>& grad,
                                    CorrectedParticles which)
{
    const std::size_t n = p.size();
    const scalar r2max = model.kernel.radius() * model.kernel.radius();
    // L_a is the identity for a full support; a determinant this small means
    // too few neighbours to fit a gradient (a detached droplet).
    const scalar minDeterminant = 0.05;
#pragma omp parallel for schedule(static)
    for (std::size_t a = 0; a < n; ++a)
    {
        if (!isFluid(p.type[a]))
            continue;
        const bool corrected =
            which == CorrectedParticles::all || p.freeSurface[a] ||
            (which == CorrectedParticles::surfaceAndWalls && seesASolid(p, nl, r2max, a));
        if (!corrected)
            continue;
        const DifferenceSums s = differenceSums(p, nl, model, a);
        Vector sum = s.sum;
        const scalar det = s.K.determinant();
        if (std::abs(det) > minDeterminant)
            sum = s.K.inverse() * sum;
        // Divide by rho0, not by the summation density: on the surface rho*
        // is low only because the support is cut (0.76 rho0 for the top row),
        // and dividing by it would push the surface layer up at 1.3 g.
        grad[a] = sum / model.rho0;
    }
}

namespace
{
class SymmetricSurfaceGradient final : public SurfacePressureGradient
{
public:
    void apply(const ParticleSet&, const NeighbourList&, const SphModel&,
               std::vector<Vector>&) const override
    {
    }
};

class CorrectedSurfaceGradient final : public SurfacePressureGradient
{
public:
    explicit CorrectedSurfaceGradient(CorrectedParticles which) : which_(which) {}
    void apply(const ParticleSet& p, const NeighbourList& nl, const SphModel& model,
               std::vector<Vector>& gradPOverRho) const override
    {
        correctSurfacePressureGradient(p, nl, model, gradPOverRho, which_);
    }
    std::optional<CorrectedParticles> corrected() const override { return which_; }

private:
    CorrectedParticles which_;
};
} // namespace

std::unique_ptr<SurfacePressureGradient> SurfacePressureGradient::New(const Dictionary& sphSchemes,
                                                                      std::string* summary)
{
    static const ModelTable<SurfacePressureGradient> table(
        "surfacePressureGradient", "symmetric",
        {{"symmetric",
          [](const ModelCoefficients&) -> std::unique_ptr<SurfacePressureGradient>
          { return std::make_unique<SymmetricSurfaceGradient>(); }},
         {"corrected",
          [](const ModelCoefficients& c) -> std::unique_ptr<SurfacePressureGradient>
          {
              const std::string which =
                  c.getWord("particles", {"surface", "surfaceAndWalls", "all"}, "surface");
              return std::make_unique<CorrectedSurfaceGradient>(
                  which == "all"               ? CorrectedParticles::all
                  : which == "surfaceAndWalls" ? CorrectedParticles::surfaceAndWalls
                                               : CorrectedParticles::surface);
          }}});
    return table.New(sphSchemes, summary);
}

} // namespace isph
