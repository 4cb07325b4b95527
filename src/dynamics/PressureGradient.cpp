#include "dynamics/PressureGradient.hpp"

#include "dynamics/SphModel.hpp"
#include "neighbourhood/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"

#include <cmath>

namespace isph
{

void computePressureGradient(const ParticleSet& p, const NeighbourList& nl, const SphModel& model,
                             std::vector<Vector>& grad)
{
    const std::size_t n = p.size();
    const scalar r2max = model.kernel.radius() * model.kernel.radius();
    grad.resize(n);
    // P / rho^2 once a particle, not once a pair (a division each).
    std::vector<scalar> pOverRho2(n);
#pragma omp parallel for schedule(static)
    for (std::size_t a = 0; a < n; ++a)
        pOverRho2[a] = p.pressure[a] / (p.density[a] * p.density[a]);
#pragma omp parallel for schedule(dynamic, 128)
    for (std::size_t a = 0; a < n; ++a)
    {
        Vector sum = Vector::Zero();
        if (isFluid(p.type[a]))
        {
            const scalar pa = pOverRho2[a];
            for (const std::int32_t* it = nl.begin(a); it != nl.end(a); ++it)
            {
                const auto b = static_cast<std::size_t>(*it);
                const Vector rab = p.position[a] - p.position[b];
                const scalar r2 = rab.squaredNorm();
                if (r2 >= r2max || r2 == 0)
                    continue; // outside the support (the list holds a skin)
                const scalar r = std::sqrt(r2);
                sum += ((pa + pOverRho2[b]) * model.kernel.gradientFactor(r)) * rab;
            }
        }
        grad[a] = model.mass * sum;
    }
}

} // namespace isph
