#include "dynamics/FreeSurfacePressure.hpp"

#include "dictionary/ModelTable.hpp"
#include "dynamics/SphModel.hpp"
#include "neighbourhood/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"

#include <algorithm>
#include <cmath>

namespace isph
{

namespace
{
class HydrostaticOffset final : public FreeSurfacePressure
{
public:
    explicit HydrostaticOffset(scalar depth) : depth_(depth) {}

    void compute(const ParticleSet& p, const NeighbourList& nl, const SphModel& model,
                 std::vector<scalar>& value) const override
    {
        const std::size_t n = p.size();
        const scalar r2max = model.kernel.radius() * model.kernel.radius();
        const auto dummy = static_cast<std::uint8_t>(ParticleType::dummy);
        value.assign(n, 0);
#pragma omp parallel for schedule(dynamic, 128)
        for (std::size_t a = 0; a < n; ++a)
        {
            if (!isFluid(p.type[a]) || !p.freeSurface[a])
                continue;
            Vector inward = Vector::Zero();
            for (const std::int32_t* it = nl.begin(a); it != nl.end(a); ++it)
            {
                const auto b = static_cast<std::size_t>(*it);
                if (p.type[b] == dummy)
                    continue;
                const Vector rab = p.position[a] - p.position[b];
                const scalar r2 = rab.squaredNorm();
                if (r2 >= r2max || r2 == 0)
                    continue;
                inward += model.kernel.gradW(rab, std::sqrt(r2));
            }
            const scalar norm = inward.norm();
            if (!(norm > 0))
                continue;
            const Vector outward = -inward / norm;
            // The water above the particle: the outermost fluid particle of
            // its own column (within dx/2 of the line along the normal), plus
            // the outermost row's own depth.  A particle of the second row
            // that the detector flags lies a spacing deeper than the top row
            // and must get that depth's pressure, not the top row's; the
            // column, not the whole support, so that a particle at the foot
            // of a concave surface is not given its neighbours' height.
            scalar above = 0;
            const scalar column2 = 0.25 * model.spacing * model.spacing;
            for (const std::int32_t* it = nl.begin(a); it != nl.end(a); ++it)
            {
                const auto b = static_cast<std::size_t>(*it);
                if (!isFluid(p.type[b]))
                    continue;
                const Vector rba = p.position[b] - p.position[a];
                const scalar along = rba.dot(outward);
                if (along > above && rba.squaredNorm() < r2max &&
                    rba.squaredNorm() - along * along < column2)
                    above = along;
            }
            value[a] = model.rho0 * std::max<scalar>(0, -model.g.dot(outward)) *
                       (depth_ * model.spacing + above);
        }
    }

private:
    scalar depth_;
};
} // namespace

std::unique_ptr<FreeSurfacePressure> FreeSurfacePressure::New(const Dictionary& sphSchemes,
                                                              std::string* summary)
{
    static const ModelTable<FreeSurfacePressure> table(
        "freeSurfacePressure", "zero",
        {{"zero",
          [](const ModelCoefficients&) -> std::unique_ptr<FreeSurfacePressure> { return nullptr; }},
         {"hydrostaticOffset",
          [](const ModelCoefficients& c) -> std::unique_ptr<FreeSurfacePressure>
          {
              const scalar depth = c.get<double>("depth", 0.5);
              c.require(depth > 0 && depth <= 1, "depth", "a value in (0, 1] (units of dx)", depth);
              return std::make_unique<HydrostaticOffset>(depth);
          }}});
    return table.New(sphSchemes, summary);
}

} // namespace isph
