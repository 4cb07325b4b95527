#include "case/TimeDirectories.hpp"

#include "core/FatalError.hpp"
#include "io/TimeSeriesIndex.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <system_error>

namespace isph
{

namespace
{

std::string trim(const std::string& text)
{
    std::size_t begin = 0;
    std::size_t end = text.size();
    while (begin < end && std::isspace(static_cast<unsigned char>(text[begin])))
    {
        ++begin;
    }
    while (end > begin && std::isspace(static_cast<unsigned char>(text[end - 1])))
    {
        --end;
    }
    return text.substr(begin, end - begin);
}

// The same time up to round-off of the decimal text (a name written with 6
// digits and the value typed by the user parse to the same double anyway).
bool sameTime(double a, double b)
{
    return std::abs(a - b) <= 1e-12 * std::max({1e-300, std::abs(a), std::abs(b)});
}

double parseBound(const std::string& text, const std::string& spec)
{
    double value = 0;
    if (!parseTimeName(text, value))
    {
        throw FatalError("-time '" + spec +
                         "': expected a time or a range such as 0.1, 0.1:0.5, "
                         ":0.5 or 0.5:, found '" +
                         text + "'");
    }
    return value;
}

std::string listNames(const std::vector<TimeDirectory>& times)
{
    if (times.empty())
    {
        return "none";
    }
    std::string out;
    for (const auto& t : times)
    {
        out += (out.empty() ? "" : " ") + t.name;
    }
    return out;
}

} // namespace

bool parseTimeName(const std::string& name, double& value)
{
    if (name.empty() || std::isspace(static_cast<unsigned char>(name.front())))
    {
        return false;
    }
    // Digits, sign, point and exponent only: strtod would also take "inf",
    // "nan" and hexadecimal numbers.
    for (const char c : name)
    {
        if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' ||
              c == 'e' || c == 'E'))
        {
            return false;
        }
    }
    char* end = nullptr;
    const double v = std::strtod(name.c_str(), &end);
    if (end != name.c_str() + name.size() || !std::isfinite(v))
    {
        return false;
    }
    value = v;
    return true;
}

std::vector<TimeDirectory> listTimeDirectories(const std::filesystem::path& caseDir)
{
    std::error_code ec;
    if (!std::filesystem::is_directory(caseDir, ec))
    {
        throw FatalError("case folder '" + caseDir.string() + "' does not exist");
    }
    std::vector<TimeDirectory> times;
    for (const auto& entry : std::filesystem::directory_iterator(caseDir, ec))
    {
        const std::string name = entry.path().filename().string();
        double value = 0;
        std::error_code entryError;
        if (!entry.is_directory(entryError) || !parseTimeName(name, value))
        {
            continue;
        }
        TimeDirectory t{value, name, entry.path()};
        if (std::filesystem::is_regular_file(t.particleFile(), entryError))
        {
            times.push_back(std::move(t));
        }
    }
    if (ec)
    {
        throw FatalError("cannot list case folder '" + caseDir.string() + "': " + ec.message());
    }
    std::sort(times.begin(), times.end(),
              [](const TimeDirectory& a, const TimeDirectory& b)
              { return a.value < b.value || (a.value == b.value && a.name < b.name); });
    return times;
}

TimeDirectory latestTime(const std::filesystem::path& caseDir)
{
    const auto times = listTimeDirectories(caseDir);
    if (times.empty())
    {
        throw FatalError("no time directories (a number holding particles.vtp) in case '" +
                         caseDir.string() + "'");
    }
    return times.back();
}

bool TimeRange::matches(double t) const
{
    if (single)
    {
        return sameTime(t, value);
    }
    if (hasLower && t < lower && !sameTime(t, lower))
    {
        return false;
    }
    if (hasUpper && t > upper && !sameTime(t, upper))
    {
        return false;
    }
    return true;
}

std::vector<TimeRange> parseTimeRanges(const std::string& spec)
{
    std::vector<TimeRange> ranges;
    std::size_t start = 0;
    while (true)
    {
        const std::size_t comma = spec.find(',', start);
        const std::string item = trim(
            spec.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (item.empty())
        {
            throw FatalError("-time '" + spec + "': empty item in the list");
        }
        TimeRange range;
        const std::size_t colon = item.find(':');
        if (colon == std::string::npos)
        {
            range.single = true;
            range.value = parseBound(item, spec);
        }
        else
        {
            const std::string lower = trim(item.substr(0, colon));
            const std::string upper = trim(item.substr(colon + 1));
            // ":" alone has neither end and selects everything.
            if (!lower.empty())
            {
                range.hasLower = true;
                range.lower = parseBound(lower, spec);
            }
            if (!upper.empty())
            {
                range.hasUpper = true;
                range.upper = parseBound(upper, spec);
            }
            if (range.hasLower && range.hasUpper && range.lower > range.upper)
            {
                throw FatalError("-time '" + spec + "': range '" + item +
                                 "' has its lower end above its upper end");
            }
        }
        ranges.push_back(range);
        if (comma == std::string::npos)
        {
            break;
        }
        start = comma + 1;
    }
    return ranges;
}

std::vector<TimeDirectory> selectTimes(const std::vector<TimeDirectory>& available,
                                       const std::string& spec, bool latestTimeOnly,
                                       const std::string& where)
{
    std::vector<TimeDirectory> selected;
    if (latestTimeOnly)
    {
        if (!available.empty())
        {
            selected.push_back(available.back());
        }
    }
    else if (trim(spec).empty())
    {
        selected = available;
    }
    else
    {
        const auto ranges = parseTimeRanges(spec);
        for (const auto& t : available)
        {
            if (std::any_of(ranges.begin(), ranges.end(),
                            [&](const TimeRange& r) { return r.matches(t.value); }))
            {
                selected.push_back(t);
            }
        }
    }
    if (selected.empty())
    {
        const std::string what = latestTimeOnly       ? "-latestTime"
                                 : trim(spec).empty() ? "all times"
                                                      : "-time '" + spec + "'";
        throw FatalError(what + " selects no time directory in '" + where +
                         "'; available times: " + listNames(available));
    }
    return selected;
}

std::vector<TimeDirectory> listCaseTimes(const std::filesystem::path& caseDir, std::string* source)
{
    const auto index = readTimeSeriesIndex(caseDir);
    if (!index)
    {
        if (source != nullptr)
        {
            *source = caseDir.string();
        }
        return listTimeDirectories(caseDir);
    }
    const std::string indexFile = timeSeriesIndexFile(caseDir).string();
    if (source != nullptr)
    {
        *source = indexFile;
    }
    std::vector<TimeDirectory> times;
    for (const auto& [time, file] : *index)
    {
        const std::filesystem::path relative(file);
        const std::string name = relative.parent_path().string();
        double value = 0;
        if (relative.filename() != "particles.vtp" || relative.parent_path().has_parent_path() ||
            !parseTimeName(name, value))
        {
            throw FatalError(indexFile + ": entry '" + file + "' (time " + std::to_string(time) +
                             "): expected <time>/particles.vtp, the file of a time directory; "
                             "remove the index to let the utilities read every time directory");
        }
        // The value of the folder's name, as listTimeDirectories gives it, so
        // that -time selects the names the user sees.
        TimeDirectory t{value, name, caseDir / name};
        std::error_code ec;
        const bool duplicate = std::any_of(times.begin(), times.end(),
                                           [&](const TimeDirectory& o) { return o.name == name; });
        if (!duplicate && std::filesystem::is_regular_file(t.particleFile(), ec))
        {
            times.push_back(std::move(t));
        }
    }
    std::stable_sort(times.begin(), times.end(),
                     [](const TimeDirectory& a, const TimeDirectory& b)
                     { return a.value < b.value; });
    return times;
}

std::vector<TimeDirectory> selectTimes(const std::filesystem::path& caseDir,
                                       const std::string& spec, bool latestTimeOnly)
{
    std::string source;
    const auto times = listCaseTimes(caseDir, &source);
    return selectTimes(times, spec, latestTimeOnly, source);
}

} // namespace isph
