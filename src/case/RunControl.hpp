#pragma once
// The run's time control, read from <case>/system/controlDict with
// OpenFOAM's keywords and meanings:
//   application     isphFoam;
//   startFrom       startTime;      // firstTime | startTime | latestTime
//   startTime       0;
//   stopAt          endTime;        // endTime | writeNow | noWriteNow | nextWrite
//   endTime         2;              // mandatory
//   deltaT          1e-4;           // mandatory
//   writeControl    adjustableRunTime; // timeStep | runTime | adjustableRunTime
//   writeInterval   0.05;           // mandatory; steps for timeStep
//   purgeWrite      0;
//   writeFormat     binary;         // ascii | binary
//   writePrecision  6;
//   timePrecision   6;
//   adjustTimeStep  yes;
//   maxCo           0.25;
//   maxDeltaT       1e-3;
//   maxEnergyGrowth 0.1;            // isphFoam's guard, see below
//   maxDensityChange 0.03;          // a time-step limit, off unless given
#include "case/TimeDirectories.hpp"
#include "io/ParticleFile.hpp"

#include <filesystem>
#include <iosfwd>
#include <limits>
#include <set>
#include <string>

namespace isph
{

class Dictionary;

enum class StartFrom
{
    firstTime, // the earliest time directory
    startTime, // the directory of startTime
    latestTime // the latest time directory (restart)
};

enum class StopAt
{
    endTime,    // run to endTime
    writeNow,   // stop after the current step and write it
    noWriteNow, // stop after the current step without writing
    nextWrite   // stop at the next scheduled write
};

enum class WriteControl
{
    timeStep,         // every writeInterval steps
    runTime,          // every writeInterval of simulated time (the step nearest to it)
    adjustableRunTime // the same, deltaT adjusted to land on each write time exactly
};

struct RunControl
{
    std::string application;
    StartFrom startFrom = StartFrom::startTime;
    double startTime = 0;
    StopAt stopAt = StopAt::endTime;
    double endTime = 0;
    double deltaT = 0;
    WriteControl writeControl = WriteControl::timeStep;
    double writeInterval = 0;
    int purgeWrite = 0;
    WriteFormat writeFormat = WriteFormat::binary;
    int writePrecision = 6;
    int timePrecision = 6;
    bool adjustTimeStep = false;
    double maxCo = 1;
    double maxDeltaT = std::numeric_limits<double>::max();
    // The run stops (after writing the last good state) when the fluid's
    // mechanical energy rises above its start by more than this fraction of
    // the start's potential energy: the flow is dissipative, so such a rise
    // is the scheme going unstable (see MechanicalEnergy).  0: no guard.
    double maxEnergyGrowth = 0.1;
    // adjustTimeStep: the step also keeps dt |D rho/Dt| / rho0 below this
    // (the predictor's compression at impacts; see DensityRate).  0: off.
    double maxDensityChange = 0;

    // The controlDict file as named in messages.
    std::string file;

    // Reads <caseDir>/system/controlDict; FatalError "file:line: keyword ..."
    // for a bad or missing value; unknown keywords are warned about on `warnings`.
    static RunControl read(const std::filesystem::path& caseDir);
    static RunControl read(const std::filesystem::path& caseDir, std::ostream& warnings);
    static RunControl fromDictionary(const Dictionary& dict, std::ostream& warnings);

    // The keywords read from controlDict.
    static const std::set<std::string>& knownKeywords();

    // writeInterval as a number of steps (timeStep write control).
    long writeIntervalSteps() const;

    // The time directory the run starts from according to startFrom;
    // FatalError listing the available times if it is not there.
    TimeDirectory startDirectory(const std::filesystem::path& caseDir) const;

    // The log line of a run whose start (the latest time with startFrom
    // latestTime, the first with firstTime) is at or past endTime, e.g.
    // "Nothing to do: the latest time 1.2 is at or past endTime 1
    // (system/controlDict); raise endTime to continue"; empty when there are
    // steps to take.  isphFoam prints it and ends with exit 0, as OpenFOAM's
    // solvers end normally on a case already run to its endTime: a script
    // that continues a case to its end can run again without failing.
    std::string nothingToDo(const TimeDirectory& start) const;

    // A fresh run (startFrom startTime or firstTime) in a case that holds
    // time directories later than its start would write its times among an
    // earlier run's, and the utilities could not tell the runs apart:
    // FatalError saying how many there are, the first and the last, and how
    // to proceed (./Allclean, or startFrom latestTime to continue).  Nothing
    // is deleted.  startFrom latestTime has no later times.
    void checkNoLaterTimes(const std::filesystem::path& caseDir, const TimeDirectory& start) const;
};

} // namespace isph
