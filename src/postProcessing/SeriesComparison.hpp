#pragma once
// Comparing a computed curve y(x) with reference points: linear
// interpolation of the computed curve at the reference abscissae (no shift,
// no extrapolation) and the error statistics.  Used for the surge front
// against Martin & Moyce (x = T, y = Z) and for surface profiles (x, eta).
#include "core/Types.hpp"

#include <cstddef>
#include <limits>
#include <vector>

namespace isph
{

// y at xq by linear interpolation in (x, y), x increasing.  NaN when xq lies
// outside [x.front(), x.back()] or a bracketing y is NaN.
scalar interpolateLinear(const std::vector<scalar>& x, const std::vector<scalar>& y, scalar xq);

struct ReferencePoint
{
    int series = 1;
    scalar x = 0;
    scalar y = 0;
};

struct ComparedPoint
{
    int series = 1;
    scalar x = 0;
    scalar reference = 0;
    scalar computed = 0;
    scalar absError = 0;
};

// The reference points inside the computed range, each with the
// interpolated computed value (points where it is NaN are left out).
std::vector<ComparedPoint> compareWithReference(const std::vector<scalar>& x,
                                                const std::vector<scalar>& y,
                                                const std::vector<ReferencePoint>& reference);

struct ErrorStatistics
{
    std::size_t count = 0;
    scalar mean = 0; // mean |error|
    scalar max = 0;  // max |error|
    scalar rms = 0;
};

// Over the compared points of `series` (0: all series) with x <= xMax.
ErrorStatistics errorStatistics(const std::vector<ComparedPoint>& points, int series = 0,
                                scalar xMax = std::numeric_limits<scalar>::infinity());

// The delay s in [0, maxShift] (steps of `step`) that minimises the mean
// |y(x - s) - y_ref(x)| over the reference points with x <= xMax: how much
// later than the computation the measurement happened, for an experiment
// whose start is not an instantaneous release (Martin & Moyce's column).
// Only as a report beside the unshifted comparison.  Points whose shifted
// abscissa falls outside the computed range are left out; `statistics` gets
// the errors at the best shift.
scalar bestDelay(const std::vector<scalar>& x, const std::vector<scalar>& y,
                 const std::vector<ReferencePoint>& reference, scalar xMax, scalar maxShift,
                 scalar step, ErrorStatistics& statistics);

} // namespace isph
