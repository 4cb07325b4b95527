#include "dynamics/WallPressure.hpp"

#include "core/FatalError.hpp"
#include "dictionary/ModelTable.hpp"
#include "dynamics/SphModel.hpp"
#include "neighbourhood/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"

#include <algorithm>
#include <string>

namespace isph
{

void WallPressure::update(const ParticleSet& p)
{
    label maxId = -1;
    for (label id : p.id)
        maxId = std::max(maxId, id);
    indexOfId_.assign(static_cast<std::size_t>(maxId + 1), -1);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.id[i] >= 0)
            indexOfId_[static_cast<std::size_t>(p.id[i])] = static_cast<std::int64_t>(i);
    }
}

void WallPressure::extrapolateToDryWalls(ParticleSet& p, const NeighbourList& nl,
                                         const SphModel& model) const
{
    const std::size_t n = p.size();
    const auto wall = static_cast<std::uint8_t>(ParticleType::wall);
    const scalar rmax = model.kernel.radius();
#pragma omp parallel for schedule(static)
    for (std::size_t w = 0; w < n; ++w)
    {
        if (p.type[w] != wall || !p.freeSurface[w])
            continue;
        scalar weight = 0;
        scalar sum = 0;
        for (const std::int32_t* it = nl.begin(w); it != nl.end(w); ++it)
        {
            const auto f = static_cast<std::size_t>(*it);
            if (!isFluid(p.type[f]))
                continue;
            const Vector rwf = p.position[w] - p.position[f];
            const scalar r = rwf.norm();
            if (r >= rmax)
                continue;
            const scalar W = model.kernel.W(r);
            weight += W;
            sum += (p.pressure[f] + p.density[f] * model.g.dot(rwf)) * W;
        }
        p.pressure[w] = weight > 0 ? std::max<scalar>(0, sum / weight) : 0;
    }
}

void WallPressure::extrapolateToDummies(ParticleSet& p, const SphModel& model) const
{
    const std::size_t n = p.size();
    const auto dummy = static_cast<std::uint8_t>(ParticleType::dummy);
#pragma omp parallel for schedule(static)
    for (std::size_t d = 0; d < n; ++d)
    {
        if (p.type[d] != dummy)
            continue;
        const label w = p.wallId[d];
        if (w < 0 || static_cast<std::size_t>(w) >= indexOfId_.size() ||
            indexOfId_[static_cast<std::size_t>(w)] < 0)
        {
            p.pressure[d] = 0;
            p.freeSurface[d] = 1;
            continue;
        }
        const auto wi = static_cast<std::size_t>(indexOfId_[static_cast<std::size_t>(w)]);
        p.freeSurface[d] = p.freeSurface[wi];
        const scalar hydrostatic = model.rho0 * model.g.dot(p.position[d] - p.position[wi]);
        p.pressure[d] = std::max<scalar>(0, p.pressure[wi] + hydrostatic);
    }
}

namespace
{
class WallParticlePressure final : public WallPressureTreatment
{
public:
    void apply(ParticleSet& p, const NeighbourList& nl, const SphModel& model,
               const WallPressure& walls) const override
    {
        walls.extrapolateToDryWalls(p, nl, model);
        walls.extrapolateToDummies(p, model);
    }
};
} // namespace

std::unique_ptr<WallPressureTreatment> WallPressureTreatment::New(const Dictionary& sphSchemes,
                                                                  std::string* summary)
{
    static const ModelTable<WallPressureTreatment> table(
        "wallPressure", "wallParticles",
        {{"wallParticles", [](const ModelCoefficients&) -> std::unique_ptr<WallPressureTreatment> {
              return std::make_unique<WallParticlePressure>();
          }}});
    return table.New(sphSchemes, summary);
}

} // namespace isph
