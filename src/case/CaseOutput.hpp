#pragma once
// Writing a run's results into the case: <time>/particles.vtp (atomic), the
// case's time-series index (particles.vtp.series and particles.pvd, rewritten
// atomically after every write so ParaView always finds a complete one), and
// purgeWrite.  Time directory names follow OpenFOAM and never collide.
#include "case/RunControl.hpp"
#include "io/ParticleFile.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace isph
{

class CaseOutput
{
public:
    // The index starts with the case's existing time directories up to runStartTime.
    CaseOutput(std::filesystem::path caseDir, const RunControl& control, double runStartTime);

    // Writes the state at state.time; returns the directory name.  Writing
    // the same time twice replaces the file.
    std::string write(const ParticleFile& state);

    // The time of the last write (or the start time before any).
    double lastWriteTime() const { return lastTime_; }

private:
    std::filesystem::path caseDir_;
    RunControl control_;
    double startTime_;
    double lastTime_;
    int precision_;
    std::vector<TimeDirectory> written_;                // by this run, for purgeWrite
    std::vector<std::pair<double, std::string>> index_; // (time, "<name>/particles.vtp")
};

// The temporaries that writes interrupted by a kill left in the case: in the
// case folder (the series index's) and in every time-named folder, also one
// without particles.vtp (a kill during the first write of a time leaves only
// the temporary).  Those of live processes are kept (removeStaleTemporaries);
// a time-named folder left empty by the removal is removed too, since the
// interrupted write made it.  isphFoam calls this at its start, holding the
// case lock, so no other solver writes there.  Returns the files removed.
std::vector<std::filesystem::path> removeInterruptedWrites(const std::filesystem::path& caseDir);

} // namespace isph
