#include "dynamics/TimeStepControl.hpp"

#include <algorithm>
#include <cmath>

namespace isph
{

TimeStepChoice TimeStepControl::choose(scalar uMax, scalar aMax, scalar nu, scalar densityRate)
{
    if (!s_.adjustable)
        return {s_.deltaT, "fixed"};

    TimeStepChoice c{s_.maxDeltaT, "maxDeltaT"};
    auto limit = [&c](scalar dt, const char* why)
    {
        if (dt < c.deltaT)
            c = {dt, why};
    };
    if (uMax > 0)
        limit(s_.maxCo * spacing_ / uMax, "Courant");
    if (nu > 0)
        limit(0.125 * h_ * h_ / nu, "viscous");
    if (aMax > 0)
        limit(0.25 * std::sqrt(h_ / aMax), "body force");
    if (s_.maxDensityChange > 0 && densityRate > 0)
        limit(s_.maxDensityChange / densityRate, "density change");
    limit(s_.maxGrowth * previous_, "growth");
    return c;
}

} // namespace isph
