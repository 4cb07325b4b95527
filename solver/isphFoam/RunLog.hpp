#pragma once
// The solver's log, in OpenFOAM's style: per step the Courant number, deltaT
// and time, the pressure solver's line, the free-surface count and the
// density deviation; per write the time left (at the pace of the last
// StepPace::defaultWindow steps); at the end the execution and clock times.
#include "case/RunControl.hpp"
#include "case/SolverSettings.hpp"
#include "case/StepPace.hpp"
#include "dynamics/ProjectionStep.hpp"

#include <chrono>
#include <iosfwd>
#include <string>

namespace isph
{

class RunLog
{
public:
    RunLog(std::ostream& out, const RunControl& control, const SolverSettings& settings,
           const ParticleSet& particles, double startTime);

    void beginStep(double t, double dt, double courant, const std::string& limitedBy);
    void solver(const StepReport& report);
    // A fixed deltaT that moves particles further than maxCo spacings a step
    // (warned at the first such step and then every 100th, with the count).
    void courantWarning(double courant, double maxCo);
    void escaped(std::size_t count);
    void endStep(const StepReport& report);
    void written(const std::string& timeName, double t);
    void finish(const PhaseTimes& times, label steps, std::size_t particles);

private:
    double cpuSeconds() const;
    double clockSeconds() const;

    std::ostream& out_;
    double startTime_;
    double endTime_;
    double stepTime_ = 0; // the time the current step ends on
    StepPace pace_;
    std::size_t escapedTotal_ = 0;
    int maxIterations_ = 0;
    long courantExceeded_ = 0;
    std::chrono::steady_clock::time_point clockStart_;
};

} // namespace isph
