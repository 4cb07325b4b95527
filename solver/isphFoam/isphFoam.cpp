// isphFoam: incompressible SPH for violent free-surface flows.
//
// The two-step projection of Shao & Gotoh ("Pressure analysis of dam-break
// and wave-breaking by SPH model"): each step predicts the velocity with
// gravity and viscosity, solves a pressure Poisson equation that restores the
// reference density, and corrects velocity and position with the pressure
// gradient.  This file reads like the algorithm; the pieces are in
// ProjectionStep, the operators in the library.
#include "RunLog.hpp"
#include "case/CaseDimension.hpp"

#include "case/Application.hpp"
#include "case/CaseLock.hpp"
#include "case/CaseOutput.hpp"
#include "case/CommandLine.hpp"
#include "case/FunctionObject.hpp"
#include "case/MemoryGuard.hpp"
#include "case/RunControl.hpp"
#include "case/SolverSettings.hpp"
#include "case/WriteSchedule.hpp"
#include "core/FatalError.hpp"
#include "dictionary/Dictionary.hpp"
#include "driver/StepDriver.hpp"
#include "io/ParticleFile.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>

using namespace isph;

namespace
{
// A step meant to end on a write time or on endTime ends on it exactly, so
// that time names and the schedule see the intended value, not its round-off.
double landExactly(double t, double dt, double nextWrite, double endTime)
{
    for (double target : {nextWrite, endTime})
    {
        if (std::abs(t - target) <= 1e-9 * dt)
            return target;
    }
    return t;
}

// The temporaries of writes a kill interrupted, removed before the run
// writes anything, with a line naming them.
void removeLeftTemporaries(const std::filesystem::path& caseDir)
{
    const auto removed = removeInterruptedWrites(caseDir);
    if (removed.empty())
        return;
    std::cout << "Removed " << removed.size() << " temporary file"
              << (removed.size() == 1 ? "" : "s")
              << " of an interrupted write (a run or utility killed while writing):";
    for (std::size_t i = 0; i < removed.size() && i < 5; ++i)
        std::cout << " " << removed[i].lexically_relative(caseDir).string();
    std::cout << (removed.size() > 5 ? " ..." : "") << "\n";
}
} // namespace

int isph::programMain(int argc, char* argv[])
{
    // The log is read while the run goes on (tail -f log.isphFoam) and after
    // a kill: stdio's full buffering of a file held back up to 4 kB and cut
    // lines anywhere.  Line buffering writes each line whole when it ends
    // (std::cout and std::cerr write through stdio), so a reader sees whole
    // lines and a killed run's log ends at the end of a line.  Before any
    // output, as setvbuf requires.
    std::setvbuf(stdout, nullptr, _IOLBF, BUFSIZ);
    std::setvbuf(stderr, nullptr, _IOLBF, BUFSIZ);
    CommandLine args("isphFoam", "Incompressible SPH solver for free-surface flows (two-step "
                                 "projection, pressure Poisson equation, Shao & Gotoh).");
    args.addDictionary("system/controlDict", "time control, writing");
    args.addDictionary("system/sphSchemes", "the scheme: kernel, free surface, source, ...");
    args.addDictionary("system/sphSolution", "pressure solver (sub-dictionary p)");
    args.addDictionary("system/particleSetupDict", "domain: particles leaving it are removed");
    args.addDictionary("constant/physicalProperties", "rho, nu");
    args.addDictionary("constant/g", "gravity");

    return runApplication(
        args, argc, argv,
        [&]
        {
            // --- Read the case ----------------------------------------------
            const auto& caseDir = args.caseDir();
            const CaseLock lock(caseDir, std::cout);
            removeLeftTemporaries(caseDir);
            const RunControl control = RunControl::read(caseDir, std::cerr);
            const TimeDirectory start = control.startDirectory(caseDir);
            const std::string nothingToDo = control.nothingToDo(start);
            if (!nothingToDo.empty())
            {
                std::cout << nothingToDo << "\n\nEnd\n";
                return;
            }
            control.checkNoLaterTimes(caseDir, start);
            std::cout << "Reading particles from " << start.particleFile().string() << "\n";
            ParticleFile startState = readParticleFile(start.particleFile());
            checkMemoryFor(startState.particles.size(), availableMemoryBytes(),
                           start.particleFile().string());
            const SolverSettings settings =
                readSolverSettings(caseDir, startState.particles.spacing, std::cerr);
            if (control.maxDensityChange > 0 && !control.adjustTimeStep)
                std::cerr << "--> FOAM Warning: " << control.file
                          << ": maxDensityChange is a limit of the adjustable time step; with "
                             "adjustTimeStep no it is not applied\n";

            double t = start.value;
            StepDriver driver(settings, control, std::move(startState), true);
            WriteSchedule schedule(control, t);
            CaseOutput output(caseDir, control, t);
            RunLog log(std::cout, control, settings, driver.particles(), t);
            FunctionObjectContext context{
                caseDir, settings.model,         driver.particles(), t, start.name,
                {},      wallBehindTest(caseDir)};
            if (settings.domain)
                context.domain = std::make_pair(settings.domain->min, settings.domain->max);
            context.viscosity = settings.viscosity;
            context.wallShear = settings.schemes.wallShear;
            if (const auto which = settings.schemes.surfacePressureGradient->corrected())
                context.correctedGradient = *which == CorrectedParticles::surface
                                                ? CorrectedGradient::surfaceParticles
                                                : CorrectedGradient::all;
            const auto functions =
                readFunctionObjects(Dictionary::readFile(caseDir / "system/controlDict"), context);
            for (const auto& f : functions)
            {
                if (f->needsMomentumTerms())
                    driver.recordMomentumTerms();
                f->execute(t, driver.particles());
            }
            label step = 0;

            // Writes the last good state (unless it is on disk) and stops with the cause.
            const auto stopWithError = [&](const ParticleFile& lastGood, const std::string& cause)
            {
                if (lastGood.time > output.lastWriteTime())
                    std::cout << "Wrote the last good state to " << output.write(lastGood) << "\n";
                else
                    std::cout << "The last good state, time " << lastGood.time
                              << ", is already written\n";
                throw FatalError("step " + std::to_string(step) + ", time " + std::to_string(t) +
                                 ", " + std::to_string(driver.particles().size()) +
                                 " particles: " + cause);
            };

            // --- Time loop: choose dt, step, write -----------------------------
            std::cout << "\nStarting time loop\n";
            bool running = !schedule.endReached(t);
            while (running)
            {
                const TimeStepChoice choice = driver.choose(t);
                const double dt = schedule.adjustDeltaT(t, choice.deltaT);
                if (!(dt >= TimeStepSettings{}.minDeltaT))
                    stopWithError(driver.state(t), "the time step collapsed to " +
                                                       std::to_string(dt) + " s (limited by " +
                                                       choice.limitedBy + ")");
                const double stepStart = t;
                ++step;
                t = landExactly(t + dt, dt, schedule.nextWriteTime(stepStart), control.endTime);
                const double courant = driver.courant(dt);
                log.beginStep(t, dt, courant, choice.limitedBy);
                if (!control.adjustTimeStep && courant > control.maxCo)
                    log.courantWarning(courant, control.maxCo);

                const StepOutcome outcome = driver.advance(stepStart, dt, choice);
                log.solver(outcome.report);
                if (!outcome.failure.empty())
                    stopWithError(driver.lastGoodState(stepStart), outcome.failure);
                log.escaped(outcome.escaped);
                log.endStep(outcome.report);
                for (const auto& f : functions)
                    f->executeAfterStep(t, driver.particles(), driver.momentumTerms());

                const bool write = schedule.isWriteStep(t, dt, step);
                if (write)
                    log.written(output.write(driver.state(t)), t);
                running = !schedule.stopAfter(t, write);
            }
            for (const auto& f : functions)
                f->end();
            log.finish(driver.times(), step, driver.particles().size());
        });
}
