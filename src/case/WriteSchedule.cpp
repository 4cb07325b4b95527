#include "case/WriteSchedule.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace isph
{

namespace
{

// Relative round-off allowed when comparing times.
constexpr double timeTolerance = 1e-9;

} // namespace

WriteSchedule::WriteSchedule(const RunControl& control, double runStartTime)
    : control_(control), start_(runStartTime)
{
}

long WriteSchedule::writeIndex(double t, double deltaT) const
{
    // OpenFOAM: label(((t - startTime) + 0.5*deltaT)/writeInterval)
    return static_cast<long>(std::floor((t - start_ + 0.5 * deltaT) / control_.writeInterval));
}

bool WriteSchedule::endReached(double t) const
{
    return t >= control_.endTime - timeTolerance * std::max(1.0, std::abs(control_.endTime));
}

bool WriteSchedule::isWriteStep(double t, double deltaT, label stepIndex)
{
    bool write = false;
    switch (control_.writeControl)
    {
    case WriteControl::timeStep:
        write = stepIndex > 0 && stepIndex % control_.writeIntervalSteps() == 0;
        break;
    case WriteControl::runTime:
    case WriteControl::adjustableRunTime:
    {
        const long index = writeIndex(t, deltaT);
        if (index > lastWriteIndex_)
        {
            lastWriteIndex_ = index;
            write = true;
        }
        break;
    }
    }
    return write || control_.stopAt == StopAt::writeNow || endReached(t);
}

bool WriteSchedule::stopAfter(double t, bool wroteThisStep) const
{
    switch (control_.stopAt)
    {
    case StopAt::writeNow:
    case StopAt::noWriteNow:
        return true;
    case StopAt::nextWrite:
        return wroteThisStep || endReached(t);
    case StopAt::endTime:
        break;
    }
    return endReached(t);
}

double WriteSchedule::nextWriteTime(double t) const
{
    if (control_.writeControl == WriteControl::timeStep)
    {
        return std::numeric_limits<double>::infinity();
    }
    const double wi = control_.writeInterval;
    const double k = std::floor((t - start_) / wi + timeTolerance);
    return start_ + (k + 1) * wi;
}

double WriteSchedule::landOn(double t, double dt, double target)
{
    const double remaining = target - t;
    if (!(remaining > 0) || !(dt > 0) ||
        remaining / dt >= static_cast<double>(std::numeric_limits<long>::max()))
    {
        return dt;
    }
    // The steps to the target are made equal, and that plan is kept while
    // its step stays within landingAllowance of the wanted one.  Re-planning
    // every step from the wanted step alone would leave a short step before
    // a write whenever the wanted step shrinks a little from one step to the
    // next (a Courant limit as the flow speeds up): the last whole step no
    // longer fits and becomes two half steps.  The pressure of the
    // density-invariant source, (rho* - rho0)/(rho0 dt^2), then jumps by up to
    // four times on the written step.  A new plan takes its steps
    // planningMargin below the wanted one, so that a slowly shrinking wanted
    // step is absorbed without another re-plan.
    const double tolerance = timeTolerance * std::max(1.0, std::abs(target));
    if (!control_.adjustTimeStep)
    {
        // A fixed step is the user's: only split evenly when it does not fit.
        return remaining / std::max(1.0, std::ceil(remaining / dt - timeTolerance));
    }
    const auto stepsFor = [&](double step)
    { return std::max(1.0, std::ceil(remaining / (step * (1 - planningMargin)) - timeTolerance)); };
    if (std::abs(plannedTarget_ - target) <= tolerance && plannedStep_ > 0)
    {
        const double stepsLeft = std::max(1.0, std::round(remaining / plannedStep_));
        // Above the wanted step only for the last landingSteps steps before
        // the landing: elsewhere a shrinking wanted step re-plans, which
        // shortens the step by at most one in landingSteps + 1 (n steps
        // become n + 1), and maxCo stays a hard limit there.
        const double allowance = stepsLeft <= landingSteps ? landingAllowance : 0;
        if (plannedStep_ <= dt * (1 + allowance) &&
            stepsFor(dt) >= stepsLeft) // not enough growth to save a step
        {
            return remaining / stepsLeft;
        }
    }
    plannedTarget_ = target;
    plannedStep_ = remaining / stepsFor(dt);
    return plannedStep_;
}

double WriteSchedule::adjustDeltaT(double t, double dt)
{
    if (control_.writeControl == WriteControl::adjustableRunTime)
    {
        // A write time less than half a step before endTime is merged with
        // it (written at endTime): landing on both would leave a sliver step
        // between them, and the density-invariant source, which scales as
        // 1/dt^2, turns a step 400 times shorter into a pressure kick that
        // blew up the fine solitary wave on its last step (dt = 2.4e-6 s
        // after landing on 6.7302776 for endTime 6.73028).
        const double next = nextWriteTime(t);
        const double target = next < control_.endTime && control_.endTime - next < 0.5 * dt
                                  ? control_.endTime
                                  : std::min(next, control_.endTime);
        return landOn(t, dt, target);
    }
    if (control_.adjustTimeStep)
    {
        // Other write controls only need to end on endTime: the steps to it
        // are evened out in the same way, so that no short last step is left.
        return landOn(t, dt, control_.endTime);
    }
    // A fixed step is the user's: only the last one is cut to end on endTime.
    const double toEnd = control_.endTime - t;
    if (toEnd > 0 && dt > toEnd * (1 - timeTolerance))
    {
        return toEnd;
    }
    return dt;
}

std::vector<TimeDirectory> timesToPurge(const std::vector<TimeDirectory>& written, int purgeWrite,
                                        double runStartTime)
{
    if (purgeWrite <= 0)
    {
        return {};
    }
    std::vector<TimeDirectory> candidates;
    for (const auto& t : written)
    {
        const bool isStart = std::abs(t.value - runStartTime) <=
                             timeTolerance * std::max(1.0, std::abs(runStartTime));
        if (!isStart)
        {
            candidates.push_back(t);
        }
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const TimeDirectory& a, const TimeDirectory& b) { return a.value < b.value; });
    const auto keep = static_cast<std::size_t>(purgeWrite);
    if (candidates.size() <= keep)
    {
        return {};
    }
    candidates.resize(candidates.size() - keep);
    return candidates;
}

} // namespace isph
