#include "postProcessing/SeriesComparison.hpp"

#include "core/FatalError.hpp"

#include <algorithm>
#include <cmath>

namespace isph
{

scalar interpolateLinear(const std::vector<scalar>& x, const std::vector<scalar>& y, scalar xq)
{
    if (x.size() != y.size())
        throw FatalError("interpolation: abscissae and values differ in number");
    const scalar nan = std::numeric_limits<scalar>::quiet_NaN();
    if (x.empty() || !(xq >= x.front() && xq <= x.back()))
        return nan;
    auto hi = std::lower_bound(x.begin(), x.end(), xq);
    const std::size_t j = static_cast<std::size_t>(hi - x.begin());
    if (x[j] == xq)
        return y[j];
    const std::size_t i = j - 1; // xq > x.front(), so j >= 1
    const scalar w = (xq - x[i]) / (x[j] - x[i]);
    return (1 - w) * y[i] + w * y[j]; // NaN if either is NaN
}

std::vector<ComparedPoint> compareWithReference(const std::vector<scalar>& x,
                                                const std::vector<scalar>& y,
                                                const std::vector<ReferencePoint>& reference)
{
    std::vector<ComparedPoint> out;
    for (const ReferencePoint& r : reference)
    {
        const scalar v = interpolateLinear(x, y, r.x);
        if (std::isnan(v))
            continue;
        out.push_back({r.series, r.x, r.y, v, std::abs(v - r.y)});
    }
    return out;
}

ErrorStatistics errorStatistics(const std::vector<ComparedPoint>& points, int series, scalar xMax)
{
    ErrorStatistics s;
    double sum = 0, sum2 = 0;
    for (const ComparedPoint& p : points)
    {
        if ((series != 0 && p.series != series) || p.x > xMax)
            continue;
        ++s.count;
        sum += p.absError;
        sum2 += p.absError * p.absError;
        s.max = std::max(s.max, p.absError);
    }
    if (s.count > 0)
    {
        s.mean = sum / double(s.count);
        s.rms = std::sqrt(sum2 / double(s.count));
    }
    return s;
}

scalar bestDelay(const std::vector<scalar>& x, const std::vector<scalar>& y,
                 const std::vector<ReferencePoint>& reference, scalar xMax, scalar maxShift,
                 scalar step, ErrorStatistics& statistics)
{
    if (!(step > 0) || !(maxShift >= 0))
        throw FatalError("bestDelay: expected a positive step and a non-negative maximum shift");
    scalar best = 0;
    bool found = false;
    const auto steps = static_cast<long>(std::floor(maxShift / step + 1e-9));
    for (long k = 0; k <= steps; ++k)
    {
        const scalar shift = scalar(k) * step;
        std::vector<ReferencePoint> delayed;
        for (const ReferencePoint& r : reference)
        {
            if (r.x <= xMax)
                delayed.push_back({r.series, r.x - shift, r.y});
        }
        const ErrorStatistics e = errorStatistics(compareWithReference(x, y, delayed));
        if (e.count > 0 && (!found || e.mean < statistics.mean))
        {
            statistics = e;
            best = shift;
            found = true;
        }
    }
    if (!found)
        statistics = ErrorStatistics{};
    return best;
}

} // namespace isph
