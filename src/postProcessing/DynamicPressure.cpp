#include "postProcessing/DynamicPressure.hpp"

#include "core/FatalError.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace isph
{

PressureDecomposition decomposePressure(const ParticleSet& particles, scalar rho, scalar g,
                                        const ColumnOptions& options)
{
    if (!(rho > 0) || !(g > 0))
        throw FatalError("dynamic pressure: rho and g must be positive");
    constexpr int vertical = 1; // y, in 2D and 3D
    const std::size_t n = particles.size();
    PressureDecomposition d;
    d.eta = surfaceElevation(particles, options);
    d.hydrostatic.assign(n, 0);
    d.dynamic.assign(n, 0);
    const std::vector<long> wall = wallIndexOfDummies(particles);
    for (std::size_t i = 0; i < n; ++i)
    {
        // A dummy's head is that of its wall particle (the same pressure).
        const std::size_t k = wall[i] >= 0 ? static_cast<std::size_t>(wall[i]) : i;
        if (!std::isnan(d.eta[i]))
            d.hydrostatic[i] = rho * g * std::max(d.eta[i] - particles.position[k][vertical], 0.0);
        d.dynamic[i] = particles.pressure[i] - d.hydrostatic[i];
    }
    return d;
}

PressureSummary summarisePressure(const ParticleSet& particles, const PressureDecomposition& d,
                                  scalar xMin, scalar xMax)
{
    PressureSummary s;
    double sum2 = 0;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        const scalar x = particles.position[i][0];
        if (!isFluid(particles.type[i]) || x < xMin || x > xMax)
            continue;
        const scalar pd = d.dynamic[i];
        if (s.count == 0)
        {
            s.maxP = particles.pressure[i];
            s.maxDynamic = s.minDynamic = pd;
        }
        s.maxP = std::max(s.maxP, particles.pressure[i]);
        s.maxDynamic = std::max(s.maxDynamic, pd);
        s.minDynamic = std::min(s.minDynamic, pd);
        sum2 += pd * pd;
        ++s.count;
    }
    s.rmsDynamic = s.count > 0 ? std::sqrt(sum2 / double(s.count)) : 0;
    return s;
}

scalar probeMean(const ParticleSet& particles, const std::vector<scalar>& field,
                 const Vector& centre, scalar radius, std::size_t* count)
{
    double sum = 0;
    std::size_t m = 0;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (isFluid(particles.type[i]) &&
            (particles.position[i] - centre).squaredNorm() <= radius * radius)
        {
            sum += field[i];
            ++m;
        }
    }
    if (count)
        *count = m;
    return m > 0 ? sum / double(m) : std::numeric_limits<scalar>::quiet_NaN();
}

} // namespace isph
