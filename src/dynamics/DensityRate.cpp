#include "dynamics/DensityRate.hpp"

#include "dynamics/SphModel.hpp"
#include "neighbourhood/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"

#include <algorithm>
#include <cmath>

namespace isph
{

scalar maxDensityRate(const ParticleSet& p, const NeighbourList& nl, const SphModel& model)
{
    const std::size_t n = p.size();
    const scalar r2max = model.kernel.radius() * model.kernel.radius();
    scalar worst = 0;
#pragma omp parallel for schedule(dynamic, 128) reduction(max : worst)
    for (std::size_t a = 0; a < n; ++a)
    {
        if (!isFluid(p.type[a]))
            continue;
        scalar rate = 0;
        for (const std::int32_t* it = nl.begin(a); it != nl.end(a); ++it)
        {
            const auto b = static_cast<std::size_t>(*it);
            const Vector rab = p.position[a] - p.position[b];
            const scalar r2 = rab.squaredNorm();
            if (r2 >= r2max || r2 == 0)
                continue;
            const scalar r = std::sqrt(r2);
            const Vector ub = isFluid(p.type[b]) ? p.velocity[b] : Vector::Zero();
            rate += model.mass * (p.velocity[a] - ub).dot(rab) * model.kernel.gradientFactor(r);
        }
        worst = std::max(worst, std::abs(rate));
    }
    return worst / model.rho0;
}

} // namespace isph
