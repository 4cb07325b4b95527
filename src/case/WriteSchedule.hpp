#pragma once
// When a run writes, following controlDict's writeControl/writeInterval the
// way OpenFOAM does, and which old time directories purgeWrite removes.
#include "case/RunControl.hpp"
#include "case/TimeDirectories.hpp"
#include "core/Types.hpp"

#include <vector>

namespace isph
{

class WriteSchedule
{
public:
    // runStartTime: the time the run starts from (the start directory's time);
    // runTime write times are counted from it, as in OpenFOAM.
    WriteSchedule(const RunControl& control, double runStartTime);

    // Call once per completed step, in order, with the new time, the step's
    // deltaT and the step's number (1 for the first step).  True when this
    // state is written:
    //   timeStep:                 every writeInterval steps;
    //   runTime/adjustableRunTime: the step nearest each multiple of
    //                             writeInterval after the start (within half a step);
    //   stopAt writeNow:          this step;
    // and always the final step, once endTime is reached, so that a run ends
    // with its last state on disk.
    bool isWriteStep(double t, double deltaT, label stepIndex);

    // True when the run stops after this step (call after isWriteStep):
    // endTime reached; stopAt writeNow/noWriteNow; stopAt nextWrite after a write.
    bool stopAfter(double t, bool wroteThisStep) const;

    // The first write time after t (runTime and adjustableRunTime; +infinity
    // for timeStep).  A t within round-off of a write time counts as at it.
    double nextWriteTime(double t) const;

    // The step to take from t when dt is wanted (call once per step, in
    // order: the plan to the next landing is kept between calls).
    // adjustableRunTime: dt is spread over the steps to the next write time
    // (or endTime, if sooner) so that one of them lands on it exactly (as
    // OpenFOAM: the n steps to it are made equal, so no tiny step is left);
    // a write time less than half a step before endTime is written at endTime.  Otherwise, with
    // adjustTimeStep, the steps to endTime are evened out in the same way;
    // a fixed step is kept, the last one cut to end on endTime.  Never larger than
    // dt (1 + landingAllowance) (up to round-off).
    double adjustDeltaT(double t, double dt);

    // How much longer than wanted a planned step may be within the last
    // landingSteps steps of a plan (the plan is kept rather than a short step
    // added), and how far below the wanted step a new plan's steps are.  A
    // fixed step (adjustTimeStep no) is neither stretched nor shrunk, only
    // split evenly where it does not fit.
    static constexpr double landingAllowance = 0.05;
    static constexpr double landingSteps = 10;
    static constexpr double planningMargin = 0.02;

    // True once t has reached endTime (within round-off).  adjustDeltaT
    // makes the last step end on endTime.
    bool endReached(double t) const;

private:
    long writeIndex(double t, double deltaT) const;
    double landOn(double t, double dt, double target);

    RunControl control_;
    double start_;
    long lastWriteIndex_ = 0;
    double plannedTarget_ = -1e300; // the landing the current plan is for
    double plannedStep_ = 0;
};

// The directories to delete after a write, given those written by this run
// (any order): with purgeWrite N > 0 all but the N latest; never the start
// time's directory, which holds the initial condition.  purgeWrite 0: none.
std::vector<TimeDirectory> timesToPurge(const std::vector<TimeDirectory>& written, int purgeWrite,
                                        double runStartTime);

} // namespace isph
