#include "dynamics/MechanicalEnergy.hpp"

#include "particles/ParticleSet.hpp"

#include <algorithm>
#include <limits>

namespace isph
{

namespace
{
// The height of r against gravity (0 without gravity).
scalar height(const Vector& r, const Vector& g)
{
    const scalar gNorm = g.norm();
    return gNorm > 0 ? -g.dot(r) / gNorm : 0;
}
} // namespace

scalar lowestFluidHeight(const ParticleSet& p, const Vector& g)
{
    scalar lowest = std::numeric_limits<scalar>::max();
    for (std::size_t a = 0; a < p.size(); ++a)
    {
        if (isFluid(p.type[a]))
            lowest = std::min(lowest, height(p.position[a], g));
    }
    return lowest == std::numeric_limits<scalar>::max() ? 0 : lowest;
}

MechanicalEnergy mechanicalEnergy(const ParticleSet& p, scalar mass, const Vector& g, scalar datum)
{
    scalar kinetic = 0;
    scalar potential = 0;
    const scalar gNorm = g.norm();
    const std::size_t n = p.size();
#pragma omp parallel for schedule(static) reduction(+ : kinetic, potential)
    for (std::size_t a = 0; a < n; ++a)
    {
        if (!isFluid(p.type[a]))
            continue;
        kinetic += 0.5 * mass * p.velocity[a].squaredNorm();
        potential += mass * gNorm * (height(p.position[a], g) - datum);
    }
    return {kinetic, potential};
}

} // namespace isph
