#include "dynamics/MechanicalEnergy.hpp"

#include "particles/ParticleSet.hpp"

#include <algorithm>
#include <limits>

namespace isph
{

namespace
{
// The unit vector against gravity (zero without gravity): height = up . r.
Vector upward(const Vector& g)
{
    const scalar gNorm = g.norm();
    return gNorm > 0 ? Vector(-g / gNorm) : Vector(Vector::Zero());
}
} // namespace

scalar lowestFluidHeight(const ParticleSet& p, const Vector& g)
{
    const Vector up = upward(g);
    scalar lowest = std::numeric_limits<scalar>::max();
    for (std::size_t a = 0; a < p.size(); ++a)
    {
        if (isFluid(p.type[a]))
            lowest = std::min(lowest, up.dot(p.position[a]));
    }
    return lowest == std::numeric_limits<scalar>::max() ? 0 : lowest;
}

MechanicalEnergy mechanicalEnergy(const ParticleSet& p, scalar mass, const Vector& g, scalar datum)
{
    scalar kinetic = 0;
    scalar potential = 0;
    const scalar gNorm = g.norm();
    const Vector up = upward(g);
    const std::size_t n = p.size();
#pragma omp parallel for schedule(static) reduction(+ : kinetic, potential)
    for (std::size_t a = 0; a < n; ++a)
    {
        if (!isFluid(p.type[a]))
            continue;
        kinetic += 0.5 * mass * p.velocity[a].squaredNorm();
        potential += mass * gNorm * (up.dot(p.position[a]) - datum);
    }
    return {kinetic, potential};
}

} // namespace isph
