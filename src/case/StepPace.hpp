#pragma once
// The pace of a run for the time left printed at each write: simulated
// seconds per second of clock over the recent steps.  The mean since the
// start misleads whenever the pace changes, and it always does: the dam
// break's first steps are long (the fluid at rest allows maxDeltaT) and its
// later steps short (the Courant limit once the front runs), so the mean from
// the start promised a fraction of the time that was left.  The last
// `window` steps follow the pace the run has now.
#include <cstddef>
#include <deque>
#include <utility>

namespace isph
{

class StepPace
{
public:
    static constexpr std::size_t defaultWindow = 50;

    explicit StepPace(std::size_t window = defaultWindow);

    // The simulated time reached and the clock (seconds since any fixed
    // origin) when it was reached: once at the start and after each step.
    void record(double simulatedTime, double clockSeconds);

    // Clock seconds from the last record to endTime at the pace of the last
    // `window` steps (fewer at the start); negative when there is no pace
    // yet (fewer than two records, or no simulated time or clock between them).
    double secondsLeft(double endTime) const;

private:
    std::size_t window_;
    std::deque<std::pair<double, double>> samples_; // (simulated time, clock)
};

} // namespace isph
