#include "case/RunControl.hpp"

#include "core/FatalError.hpp"
#include "dictionary/Dictionary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace isph
{

namespace
{

std::string number(double value)
{
    char buffer[40];
    std::snprintf(buffer, sizeof(buffer), "%.10g", value);
    return buffer;
}

[[noreturn]] void badValue(const Dictionary& dict, const std::string& keyword,
                           const std::string& requirement, double found)
{
    throw FatalError(dict.location(keyword) + ": keyword '" + keyword + "': " + requirement +
                     ", found " + number(found));
}

std::string availableTimes(const std::vector<TimeDirectory>& times)
{
    std::string out;
    for (const auto& t : times)
    {
        out += (out.empty() ? "" : " ") + t.name;
    }
    return out.empty() ? "none" : out;
}

} // namespace

const std::set<std::string>& RunControl::knownKeywords()
{
    static const std::set<std::string> keys{
        "application",     "startFrom",        "startTime",      "stopAt",     "endTime",
        "deltaT",          "writeControl",     "writeInterval",  "purgeWrite", "writeFormat",
        "writePrecision",  "timePrecision",    "adjustTimeStep", "maxCo",      "maxDeltaT",
        "maxEnergyGrowth", "maxDensityChange", "functions"};
    return keys;
}

RunControl RunControl::read(const std::filesystem::path& caseDir)
{
    return read(caseDir, std::cerr);
}

RunControl RunControl::read(const std::filesystem::path& caseDir, std::ostream& warnings)
{
    const Dictionary dict = Dictionary::readFile(caseDir / "system" / "controlDict");
    return fromDictionary(dict, warnings);
}

RunControl RunControl::fromDictionary(const Dictionary& dict, std::ostream& warnings)
{
    dict.warnUnknownKeywords(knownKeywords(), warnings);

    RunControl rc;
    rc.file = dict.fileName();
    rc.application = dict.getOrDefault<std::string>("application", "");

    const std::string startFrom =
        dict.getWordOrDefault("startFrom", {"firstTime", "startTime", "latestTime"}, "startTime");
    rc.startFrom = startFrom == "firstTime"    ? StartFrom::firstTime
                   : startFrom == "latestTime" ? StartFrom::latestTime
                                               : StartFrom::startTime;
    rc.startTime = dict.getOrDefault<double>("startTime", 0.0);

    const std::string stopAt = dict.getWordOrDefault(
        "stopAt", {"endTime", "writeNow", "noWriteNow", "nextWrite"}, "endTime");
    rc.stopAt = stopAt == "writeNow"     ? StopAt::writeNow
                : stopAt == "noWriteNow" ? StopAt::noWriteNow
                : stopAt == "nextWrite"  ? StopAt::nextWrite
                                         : StopAt::endTime;

    rc.endTime = dict.get<double>("endTime");
    if (!(rc.endTime > rc.startTime))
    {
        badValue(dict, "endTime", "must be greater than startTime (" + number(rc.startTime) + ")",
                 rc.endTime);
    }
    rc.deltaT = dict.get<double>("deltaT");
    if (!(rc.deltaT > 0))
    {
        badValue(dict, "deltaT", "must be positive", rc.deltaT);
    }

    const std::string writeControl = dict.getWordOrDefault(
        "writeControl", {"timeStep", "runTime", "adjustableRunTime"}, "timeStep");
    rc.writeControl = writeControl == "runTime"             ? WriteControl::runTime
                      : writeControl == "adjustableRunTime" ? WriteControl::adjustableRunTime
                                                            : WriteControl::timeStep;
    rc.writeInterval = dict.get<double>("writeInterval");
    if (!(rc.writeInterval > 0))
    {
        badValue(dict, "writeInterval", "must be positive", rc.writeInterval);
    }
    if (rc.writeControl == WriteControl::timeStep &&
        (rc.writeInterval != std::floor(rc.writeInterval) || rc.writeInterval > 1e15))
    {
        badValue(dict, "writeInterval",
                 "must be a whole number of steps with writeControl timeStep", rc.writeInterval);
    }

    rc.purgeWrite = dict.getOrDefault<int>("purgeWrite", 0);
    if (rc.purgeWrite < 0)
    {
        badValue(dict, "purgeWrite", "must be 0 (keep every time) or positive", rc.purgeWrite);
    }

    rc.writeFormat = dict.getWordOrDefault("writeFormat", {"ascii", "binary"}, "binary") == "ascii"
                         ? WriteFormat::ascii
                         : WriteFormat::binary;
    rc.writePrecision = dict.getOrDefault<int>("writePrecision", 6);
    if (rc.writePrecision < 1)
    {
        badValue(dict, "writePrecision", "must be positive", rc.writePrecision);
    }
    rc.timePrecision = dict.getOrDefault<int>("timePrecision", 6);
    if (rc.timePrecision < 1 || rc.timePrecision > 17)
    {
        badValue(dict, "timePrecision", "must be between 1 and 17", rc.timePrecision);
    }

    rc.adjustTimeStep = dict.getOrDefault<bool>("adjustTimeStep", false);
    rc.maxCo = dict.getOrDefault<double>("maxCo", 1.0);
    if (!(rc.maxCo > 0))
    {
        badValue(dict, "maxCo", "must be positive", rc.maxCo);
    }
    rc.maxDeltaT = dict.getOrDefault<double>("maxDeltaT", std::numeric_limits<double>::max());
    if (!(rc.maxDeltaT > 0))
    {
        badValue(dict, "maxDeltaT", "must be positive", rc.maxDeltaT);
    }
    rc.maxEnergyGrowth = dict.getOrDefault<double>("maxEnergyGrowth", 0.1);
    if (!(rc.maxEnergyGrowth >= 0))
    {
        badValue(dict, "maxEnergyGrowth", "must be zero (no guard) or positive",
                 rc.maxEnergyGrowth);
    }
    rc.maxDensityChange = dict.getOrDefault<double>("maxDensityChange", 0);
    if (!(rc.maxDensityChange >= 0 && rc.maxDensityChange < 1))
    {
        badValue(dict, "maxDensityChange", "must be in [0, 1) (0: no density-change limit)",
                 rc.maxDensityChange);
    }
    return rc;
}

long RunControl::writeIntervalSteps() const
{
    return std::max(1L, static_cast<long>(std::llround(writeInterval)));
}

TimeDirectory RunControl::startDirectory(const std::filesystem::path& caseDir) const
{
    const auto times = listTimeDirectories(caseDir);
    if (times.empty())
    {
        throw FatalError("no time directory (a number holding particles.vtp) in case '" +
                         caseDir.string() + "' to start from; create the initial particles first");
    }
    switch (startFrom)
    {
    case StartFrom::firstTime:
        return times.front();
    case StartFrom::latestTime:
        return times.back();
    case StartFrom::startTime:
        break;
    }
    for (const auto& t : times)
    {
        if (std::abs(t.value - startTime) <= 1e-12 * std::max(1.0, std::abs(startTime)))
        {
            return t;
        }
    }
    throw FatalError("startTime " + number(startTime) + " (" + file +
                     "): no such time directory in case '" + caseDir.string() +
                     "'; available times: " + availableTimes(times));
}

std::string RunControl::nothingToDo(const TimeDirectory& start) const
{
    // The same round-off allowance as the time loop's end (WriteSchedule::endReached).
    if (start.value < endTime - 1e-9 * std::max(1.0, std::abs(endTime)))
    {
        return "";
    }
    const std::string which = startFrom == StartFrom::latestTime  ? "the latest time "
                              : startFrom == StartFrom::firstTime ? "the first time "
                                                                  : "the start time ";
    return "Nothing to do: " + which + start.name + " is at or past endTime " + number(endTime) +
           " (" + file + "); raise endTime to continue";
}

void RunControl::checkNoLaterTimes(const std::filesystem::path& caseDir,
                                   const TimeDirectory& start) const
{
    if (startFrom == StartFrom::latestTime)
    {
        return;
    }
    std::vector<TimeDirectory> later;
    for (const auto& t : listTimeDirectories(caseDir))
    {
        if (t.value > start.value &&
            std::abs(t.value - start.value) > 1e-12 * std::max(1.0, std::abs(start.value)))
        {
            later.push_back(t);
        }
    }
    if (later.empty())
    {
        return;
    }
    const std::string keyword =
        startFrom == StartFrom::firstTime ? "startFrom firstTime" : "startFrom startTime";
    const std::string span =
        later.size() == 1 ? later.front().name
                          : "the first " + later.front().name + ", the last " + later.back().name;
    throw FatalError(
        keyword + " (" + file + ") starts a new run from time " + start.name + ", but case '" +
        caseDir.string() + "' holds " + std::to_string(later.size()) + " later time director" +
        (later.size() == 1 ? "y" : "ies") + " (" + span +
        ") of an earlier run, which the new run's results would be mixed with.  Nothing was "
        "deleted.  To run again from " +
        start.name +
        ", remove them first (./Allclean, then particleSetup again; or remove only the later "
        "directories); to continue the earlier run from " +
        later.back().name + ", set startFrom latestTime.");
}

} // namespace isph
