#include "postProcessing/SurfaceProfile.hpp"

#include "core/FatalError.hpp"

#include <cmath>

namespace isph
{

std::vector<scalar> surfaceProfile(const ParticleSet& particles,
                                   const std::vector<scalar>& stations,
                                   const ColumnOptions& options)
{
    if (!(options.maxGap > 0))
        throw FatalError("surface profile: maxGap must be positive");
    const FluidColumns columns(particles, options.columnWidth);
    std::vector<scalar> eta;
    eta.reserve(stations.size());
    for (const scalar x : stations)
    {
        Vector base = Vector::Zero();
        base[0] = x;
        if constexpr (dim == 3)
            base[2] = options.stationZ;
        const scalar bottom = columns.lowest(base);
        base[FluidColumns::verticalAxis] = bottom;
        const scalar top = std::isnan(bottom) ? bottom : columns.connectedTop(base, options.maxGap);
        eta.push_back(std::isnan(top) ? top : top + options.surfaceOffset);
    }
    return eta;
}

std::vector<scalar> uniformStations(scalar start, scalar end, int n)
{
    if (n < 1)
        throw FatalError("surface stations: the number of stations must be at least 1");
    std::vector<scalar> x;
    for (int i = 0; i < n; ++i)
        x.push_back(n == 1 ? start : start + (end - start) * scalar(i) / scalar(n - 1));
    return x;
}

} // namespace isph
