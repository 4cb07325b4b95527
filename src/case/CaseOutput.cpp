#include "case/CaseOutput.hpp"

#include "case/TimeName.hpp"
#include "case/WriteSchedule.hpp"
#include "core/AtomicFile.hpp"

#include <algorithm>
#include <system_error>

namespace isph
{

CaseOutput::CaseOutput(std::filesystem::path caseDir, const RunControl& control,
                       double runStartTime)
    : caseDir_(std::move(caseDir)), control_(control), startTime_(runStartTime),
      lastTime_(runStartTime), precision_(control.timePrecision)
{
    for (const TimeDirectory& t : listTimeDirectories(caseDir_))
    {
        if (t.value <= runStartTime)
            index_.emplace_back(t.value, t.name + "/particles.vtp");
    }
}

std::string CaseOutput::write(const ParticleFile& state)
{
    int used = precision_;
    const std::string name = uniqueTimeName(state.time, precision_, lastTime_, &used);
    precision_ = std::max(precision_, used);
    const auto dir = caseDir_ / name;
    std::filesystem::create_directories(dir);
    writeParticleFile(dir / "particles.vtp", state, control_.writeFormat);
    lastTime_ = state.time;

    TimeDirectory written{state.time, name, dir};
    written_.erase(std::remove_if(written_.begin(), written_.end(),
                                  [&](const TimeDirectory& t) { return t.name == name; }),
                   written_.end());
    written_.push_back(written);
    index_.erase(std::remove_if(index_.begin(), index_.end(),
                                [&](const auto& e) { return e.first >= state.time; }),
                 index_.end());
    index_.emplace_back(state.time, name + "/particles.vtp");

    for (const TimeDirectory& old : timesToPurge(written_, control_.purgeWrite, startTime_))
    {
        std::error_code ec;
        std::filesystem::remove_all(old.path, ec);
        index_.erase(std::remove_if(index_.begin(), index_.end(),
                                    [&](const auto& e) { return e.first == old.value; }),
                     index_.end());
        written_.erase(std::remove_if(written_.begin(), written_.end(),
                                      [&](const TimeDirectory& t) { return t.name == old.name; }),
                       written_.end());
    }
    writeTimeSeriesIndex(caseDir_, index_);
    return name;
}

std::vector<std::filesystem::path> removeInterruptedWrites(const std::filesystem::path& caseDir)
{
    std::vector<std::filesystem::path> removed = removeStaleTemporaries(caseDir);
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(caseDir, ec))
    {
        double value = 0;
        std::error_code entryError;
        if (!entry.is_directory(entryError) ||
            !parseTimeName(entry.path().filename().string(), value))
            continue;
        const auto here = removeStaleTemporaries(entry.path());
        removed.insert(removed.end(), here.begin(), here.end());
        if (!here.empty() && std::filesystem::is_empty(entry.path(), entryError))
            std::filesystem::remove(entry.path(), entryError);
    }
    return removed;
}

} // namespace isph
