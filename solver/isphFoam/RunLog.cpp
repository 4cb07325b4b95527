#include "RunLog.hpp"

#include "particles/ParticleSet.hpp"

#include <ctime>
#include <iomanip>
#include <ostream>
#include <string>

namespace isph
{

RunLog::RunLog(std::ostream& out, const RunControl& control, const SolverSettings& s,
               const ParticleSet& p, double startTime)
    : out_(out), startTime_(startTime), endTime_(control.endTime), stepTime_(startTime),
      clockStart_(std::chrono::steady_clock::now())
{
    pace_.record(startTime, 0);
    out_ << "Particles: " << p.count(ParticleType::fluid) << " fluid, "
         << p.count(ParticleType::wall) << " wall, " << p.count(ParticleType::dummy)
         << " dummy; spacing " << s.model.spacing << "\n"
         << "Kernel " << s.kernel.name() << ", h = " << s.kernel.smoothingLengthRatio
         << " dx = " << s.model.kernel.h() << ", support " << s.model.kernel.radius()
         << (s.kernel.latticeNormalisedGradient
                 ? ", gradient lattice-normalised (x " +
                       std::to_string(s.model.kernel.gradientScale()) + ")"
                 : std::string())
         << "\n"
         << "Particle mass " << s.model.mass << ", rho0 " << s.model.rho0 << "\n";
    for (const auto& [family, selection] : s.schemes.summary)
        out_ << family << " " << selection << "\n";
    out_ << "Turbulence " << s.turbulenceSummary << "\n";
    out_ << "Viscosity nu = " << s.viscosity.at(startTime)
         << (s.viscosity.isTable() ? " (table)" : "")
         << (s.viscosity.maximum() > 0 ? "" : " (inviscid: no viscous sweep)") << "\n"
         << "Pressure solver " << s.pressureSolver.solver << " (" << s.pressureSolver.preconditioner
         << "), tolerance " << s.pressureSolver.tolerance << ", relTol " << s.pressureSolver.relTol
         << ", maxIter " << s.pressureSolver.maxIter << "\n";
}

void RunLog::beginStep(double t, double dt, double courant, const std::string& limitedBy)
{
    stepTime_ = t;
    out_ << "Courant Number max: " << courant << "\n"
         << "deltaT = " << dt << "  (" << limitedBy << ")\n"
         << "Time = " << t << "\n\n";
}

void RunLog::solver(const StepReport& r)
{
    out_ << r.solve.solverName << ":  Solving for p, Initial residual = " << r.solve.initialResidual
         << ", Final residual = " << r.solve.finalResidual << ", No Iterations "
         << r.solve.iterations << "\n";
    if (!r.correctionSolve.solverName.empty())
        out_ << r.correctionSolve.solverName
             << ":  Solving for the density correction, Initial residual = "
             << r.correctionSolve.initialResidual
             << ", Final residual = " << r.correctionSolve.finalResidual << ", No Iterations "
             << r.correctionSolve.iterations << "\n";
    maxIterations_ = std::max(maxIterations_, r.solve.iterations);
}

void RunLog::courantWarning(double courant, double maxCo)
{
    if (courantExceeded_++ % 100 == 0)
        out_ << "--> Warning: Courant number " << courant << " exceeds maxCo " << maxCo
             << " with a fixed deltaT (" << courantExceeded_
             << " steps so far): the step is too large for the flow; set adjustTimeStep yes or "
                "a smaller deltaT\n";
}

void RunLog::escaped(std::size_t count)
{
    if (count > 0)
    {
        escapedTotal_ += count;
        out_ << "--> Warning: " << count << " fluid particles left the domain and were removed ("
             << escapedTotal_ << " so far)\n";
    }
}

void RunLog::endStep(const StepReport& r)
{
    if (r.pinnedUnknowns > 0)
        out_ << "Floating groups without a free surface: " << r.pinnedUnknowns
             << " particles set to P = 0\n";
    out_ << "Free-surface particles = " << r.freeSurfaceParticles << ", unknowns = " << r.unknowns
         << ", max |rho* - rho0|/rho0 = " << r.maxDensityDeviation << "\n"
         << "ExecutionTime = " << std::setprecision(4) << cpuSeconds()
         << " s  ClockTime = " << clockSeconds() << " s" << std::setprecision(6) << "\n\n";
    pace_.record(stepTime_, clockSeconds());
}

void RunLog::written(const std::string& timeName, double t)
{
    const double done = t - startTime_;
    const double left = pace_.secondsLeft(endTime_);
    out_ << "Writing time " << timeName;
    if (done > 0 && endTime_ > t && left >= 0)
    {
        out_ << "  (" << std::fixed << std::setprecision(0) << 100 * done / (endTime_ - startTime_)
             << "% done, estimated time left " << left << " s)" << std::defaultfloat
             << std::setprecision(6);
    }
    out_ << "\n\n";
}

void RunLog::finish(const PhaseTimes& t, label steps, std::size_t particles)
{
    const double n = static_cast<double>(std::max<label>(steps, 1));
    const double perStep = t.total() / n;
    out_ << "Steps = " << steps << ", time per step " << 1e3 * perStep << " ms (neighbours "
         << 1e3 * t.neighbours / n << ", sweeps " << 1e3 * t.sweeps / n << ", assembly "
         << 1e3 * t.assembly / n << ", solve " << 1e3 * t.solve / n << " of which setup "
         << 1e3 * t.solveSetup / n << "), "
         << (perStep > 0 ? static_cast<double>(particles) / perStep : 0) << " particle-steps/s\n"
         << "Max pressure iterations = " << maxIterations_
         << ", particles removed = " << escapedTotal_ << "\n"
         << "ExecutionTime = " << cpuSeconds() << " s  ClockTime = " << clockSeconds()
         << " s\n\nEnd\n";
}

double RunLog::cpuSeconds() const
{
    return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

double RunLog::clockSeconds() const
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - clockStart_).count();
}

} // namespace isph
