#pragma once
// Reading the case's time-series index, <case>/particles.vtp.series, which
// writeTimeSeriesIndex (ParticleFile.hpp) writes after every write of a run:
// the JSON of ParaView's file-series format,
//   { "file-series-version" : "1.0",
//     "files" : [ { "name" : "0/particles.vtp", "time" : 0 }, ... ] }
// It lists the times of the run that wrote it (and those it started from),
// so utilities read the times it lists rather than every time directory.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace isph
{

// The index file of a case.
std::filesystem::path timeSeriesIndexFile(const std::filesystem::path& caseDir);

// Its entries (time, file relative to caseDir) in file order, or nullopt
// when the case has no index.  FatalError naming the file, the line and what
// was expected when it is not that JSON (an entry without "name" or "time"
// included).
std::optional<std::vector<std::pair<double, std::string>>>
readTimeSeriesIndex(const std::filesystem::path& caseDir);

} // namespace isph
