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
#pragma omp parallel for schedule(dynamic, 128)
    for (std::size_t a = 0; a < n; ++a)
    {
        Vector sum = Vector::Zero();
        if (isFluid(p.type[a]))
        {
            const scalar pa = p.pressure[a] / (p.density[a] * p.density[a]);
            for (const std::int32_t* it = nl.begin(a); it != nl.end(a); ++it)
            {
                const auto b = static_cast<std::size_t>(*it);
                const Vector rab = p.position[a] - p.position[b];
                const scalar r2 = rab.squaredNorm();
                if (r2 >= r2max || r2 == 0)
                    continue; // outside the support (the list holds a skin)
                const scalar r = std::sqrt(r2);
                const scalar pb = p.pressure[b] / (p.density[b] * p.density[b]);
                sum += (model.mass * (pa + pb) * model.kernel.dWdr(r) / r) * rab;
            }
        }
        grad[a] = sum;
    }
}

} // namespace isph
