#pragma once
// The time directories of a case: folders whose name is a number and which
// hold a particles.vtp; the times of its series index; and the selection of
// some of them for utilities with OpenFOAM's options
//   -time '0.1'  -time '0.1:0.5'  -time ':0.5'  -time '0.5:'  -time '0,0.2:0.4'
//   -latestTime
#include <filesystem>
#include <string>
#include <vector>

namespace isph
{

struct TimeDirectory
{
    double value = 0;
    std::string name;           // as on disk, e.g. "0.05"
    std::filesystem::path path; // <case>/<name>

    std::filesystem::path particleFile() const { return path / "particles.vtp"; }
};

// True (and value set) when the whole of `name` is a number ("0", "0.05",
// "1e-05"; not "0.05.orig", "nan" or "inf").
bool parseTimeName(const std::string& name, double& value);

// The case's time directories, sorted by value.  A missing case folder is a
// FatalError; a case without time directories gives an empty list.
std::vector<TimeDirectory> listTimeDirectories(const std::filesystem::path& caseDir);

// The time directory with the largest value; FatalError if there is none.
TimeDirectory latestTime(const std::filesystem::path& caseDir);

// One item of a -time list: a single value, or a range with optional ends
// (both ends included).
struct TimeRange
{
    bool single = false;
    double value = 0; // single
    bool hasLower = false;
    double lower = 0;
    bool hasUpper = false;
    double upper = 0;

    bool matches(double t) const;
};

// Parses "0.1", "0.1:0.5", ":0.5", "0.5:" and comma-separated lists of them;
// FatalError on bad syntax.
std::vector<TimeRange> parseTimeRanges(const std::string& spec);

// The times of `available` that -time `spec` selects (empty spec: all of
// them), or only the latest with latestTime.  Nothing selected is a
// FatalError listing the available times; `where` (usually the case folder)
// names what was searched in the message.
std::vector<TimeDirectory> selectTimes(const std::vector<TimeDirectory>& available,
                                       const std::string& spec, bool latestTimeOnly,
                                       const std::string& where);

// The times a utility works on: those the case's series index
// particles.vtp.series lists when there is one, else its time directories.
// The index holds the run that wrote it (and the times that run started
// from), so a time directory left by another run (an earlier, longer one, or
// a copy) is not mixed in with it.  An entry whose particles.vtp is gone
// (removed by hand) is left out, as a time directory without one is.
// FatalError for an index that is not the JSON isphFoam writes, or with an
// entry other than <time>/particles.vtp.  `source` (if given) is set to the
// index file or the case folder, whichever was read.
std::vector<TimeDirectory> listCaseTimes(const std::filesystem::path& caseDir,
                                         std::string* source = nullptr);

// Shorthand: lists the case's times (listCaseTimes), then selects.
std::vector<TimeDirectory> selectTimes(const std::filesystem::path& caseDir,
                                       const std::string& spec, bool latestTimeOnly);

} // namespace isph
