#include "driver/StepDriver.hpp"

#include "dynamics/DensityRate.hpp"

#include <algorithm>

namespace isph
{

namespace
{
scalar carriedOr(const ParticleFile& f, const char* key, scalar fresh)
{
    const auto it = f.fieldScalars.find(key);
    return it != f.fieldScalars.end() ? it->second : fresh;
}

TimeStepSettings stepSettings(const RunControl& c, const ParticleFile& start)
{
    TimeStepSettings s;
    s.adjustable = c.adjustTimeStep;
    s.maxDensityChange = c.maxDensityChange;
    // A restart continues the step sequence it left (the last deltaT is in the file).
    s.deltaT = c.adjustTimeStep ? carriedOr(start, "deltaT", c.deltaT) : c.deltaT;
    s.maxCo = c.maxCo;
    s.maxDeltaT = c.maxDeltaT;
    return s;
}
} // namespace

StepDriver::StepDriver(const SolverSettings& settings, const RunControl& control,
                       ParticleFile start, bool keepLastGood)
    : settings_(settings), control_(control), solver_(PressureSolver::New(settings.pressureSolver)),
      timeStep_(stepSettings(control, start), settings.model.spacing, settings.model.kernel.h()),
      energy_(start.particles, settings.model.mass, settings.model.g, control.maxEnergyGrowth,
              control.file, start.fieldScalars),
      keepLastGood_(keepLastGood)
{
    const SphModel& model = settings.model;
    // The pair lists are built with a skin that keeps them valid at r* too
    // while no particle moves more than half of it in a step.
    fields_.neighbourSkin =
        model.spacing * (control.adjustTimeStep ? std::max(0.4, 2.5 * control.maxCo) : 0.5);
    last_.maxSpeed = maxFluidSpeed(start.particles);
    last_.maxAcceleration = carriedOr(start, "maxAcceleration", model.g.norm());
    last_.maxDensityRate = carriedOr(start, "maxDensityRate", 0);
    if (settings.schemes.pressureSource)
        settings.schemes.pressureSource->restoreState(start.fieldScalars);
    fields_.particles = std::move(start.particles);
}

void StepDriver::recordMomentumTerms()
{
    if (!fields_.momentumTerms)
        fields_.momentumTerms = std::make_unique<MomentumTerms>();
}

TimeStepChoice StepDriver::choose(double t)
{
    // The viscous limit with the eddy viscosity of the last step as well.
    return timeStep_.choose(last_.maxSpeed, last_.maxAcceleration,
                            settings_.viscosity.at(t) + last_.maxNut, last_.maxDensityRate);
}

StepOutcome StepDriver::advance(double t, double dt, const TimeStepChoice& choice)
{
    const SphModel& model = settings_.model;
    const SphSchemes& schemes = settings_.schemes;
    timeStep_.accept(choice);
    if (keepLastGood_)
        lastGood_ = fields_.particles;

    StepOutcome out;
    StepReport& report = out.report;
    updateNeighbours(fields_, model);
    predict(fields_, model, schemes, settings_.turbulence.get(), settings_.viscosity.at(t), dt,
            report);
    solvePressure(fields_, model, schemes, *solver_, dt, report);
    if (!report.solve.converged)
    {
        out.failure = "the pressure solve failed (" + report.solve.solverName + ": " +
                      report.solve.message + ")";
        return out;
    }
    if (schemes.densityCorrection && !report.correctionSolve.converged)
    {
        out.failure = "the density correction's pressure solve failed (" +
                      report.correctionSolve.solverName + ": " + report.correctionSolve.message +
                      ")";
        return out;
    }
    correct(fields_, model, schemes, dt, report);
    if (control_.maxDensityChange > 0 && control_.adjustTimeStep)
        report.maxDensityRate = maxDensityRate(fields_.particles, fields_.neighbours, model);
    if (!allFinite(fields_.particles))
    {
        out.failure = "the solution is no longer finite (NaN or infinity)";
        return out;
    }
    if (settings_.domain)
        out.escaped = removeEscapedParticles(fields_, *settings_.domain);
    if (const auto cause = energy_.check(fields_.particles))
    {
        out.failure = *cause +
                      ": the scheme is unstable for this case (try a smaller maxCo or "
                      "maxDeltaT, or a preset made for this flow, etc/caseDicts/sphSchemes)";
        return out;
    }
    last_ = report;
    return out;
}

ParticleFile StepDriver::state(double t) const
{
    ParticleFile file{fields_.particles, t, {}, {}};
    energy_.store(file.fieldScalars);
    file.fieldScalars["deltaT"] = timeStep_.previous();
    file.fieldScalars["maxAcceleration"] = last_.maxAcceleration;
    file.fieldScalars["maxDensityRate"] = last_.maxDensityRate;
    if (settings_.schemes.pressureSource)
        settings_.schemes.pressureSource->storeState(file.fieldScalars);
    if (settings_.turbulence && fields_.nut.size() == fields_.particles.size())
        file.extraScalars["nut"] = std::vector<double>(fields_.nut.begin(), fields_.nut.end());
    return file;
}

ParticleFile StepDriver::lastGoodState(double t) const
{
    ParticleFile file{lastGood_, t, {}, {}};
    energy_.store(file.fieldScalars);
    return file;
}

} // namespace isph
