#include "dynamics/DensitySummation.hpp"

#include "dynamics/SphModel.hpp"
#include "neighbourhood/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"

#include <cmath>

namespace isph
{

void computeSummationDensity(ParticleSet& p, const NeighbourList& nl, const SphModel& model)
{
    const std::size_t n = p.size();
    const scalar r2max = model.kernel.radius() * model.kernel.radius();
    const scalar self = model.mass * model.kernel.W(0);
    const auto dummy = static_cast<std::uint8_t>(ParticleType::dummy);
#pragma omp parallel for schedule(dynamic, 128)
    for (std::size_t a = 0; a < n; ++a)
    {
        if (p.type[a] == dummy)
        {
            p.density[a] = model.rho0;
            continue;
        }
        scalar rho = self;
        for (const std::int32_t* it = nl.begin(a); it != nl.end(a); ++it)
        {
            // The pairs list holds a skin: the square root only for pairs
            // inside the support.
            const scalar r2 =
                (p.position[a] - p.position[static_cast<std::size_t>(*it)]).squaredNorm();
            if (r2 < r2max)
                rho += model.mass * model.kernel.W(std::sqrt(r2));
        }
        p.density[a] = rho;
    }
}

} // namespace isph
