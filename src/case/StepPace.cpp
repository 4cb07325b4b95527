#include "case/StepPace.hpp"

#include <algorithm>

namespace isph
{

StepPace::StepPace(std::size_t window) : window_(std::max<std::size_t>(window, 1)) {}

void StepPace::record(double simulatedTime, double clockSeconds)
{
    samples_.emplace_back(simulatedTime, clockSeconds);
    // window_ steps lie between window_ + 1 records.
    while (samples_.size() > window_ + 1)
        samples_.pop_front();
}

double StepPace::secondsLeft(double endTime) const
{
    if (samples_.size() < 2)
        return -1;
    const auto& [t0, c0] = samples_.front();
    const auto& [t1, c1] = samples_.back();
    if (!(t1 > t0) || !(c1 > c0))
        return -1;
    return std::max(0.0, endTime - t1) * (c1 - c0) / (t1 - t0);
}

} // namespace isph
