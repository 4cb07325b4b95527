#pragma once
// The command line of every program, OpenFOAM-style:
//   particleSetup -case damBreak
//   foamToSomething -case damBreak -time '0.1:0.5'
// Options are registered before parse(); -case DIR (default ".") and -help
// are always there, -time RANGES and -latestTime with addTimeOptions().
// Unknown options and missing arguments are FatalErrors pointing at -help.
#include "case/TimeDirectories.hpp"

#include <filesystem>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

namespace isph
{

inline constexpr const char* isphVersion = "0.1.0";

class CommandLine
{
public:
    // description: one or two sentences on what the program does (for -help).
    CommandLine(std::string programName, std::string description);

    // An option with an argument, e.g. addOption("dict", "file", "Use this dictionary").
    void addOption(const std::string& name, const std::string& argName,
                   const std::string& description);
    // An option without an argument (a switch).
    void addBoolOption(const std::string& name, const std::string& description);
    // -time RANGES and -latestTime, for utilities working on written times.
    void addTimeOptions();
    // A dictionary the program reads, listed by -help, e.g.
    // addDictionary("system/particleSetupDict", "the geometry and the particle spacing").
    void addDictionary(const std::string& file, const std::string& description);

    // Parses the command line; -help prints the usage to std::cout and exits
    // with status 0.  Errors are FatalError.
    void parse(int argc, const char* const argv[]);
    void parse(int argc, char* argv[]);
    // The same on arguments without the program name; on -help prints the
    // usage to `out` and returns false (the caller returns 0), else true.
    bool parse(const std::vector<std::string>& args, std::ostream& out);

    std::string usage() const;

    const std::string& programName() const { return programName_; }
    // The case folder (-case, default ".").
    const std::filesystem::path& caseDir() const { return caseDir_; }
    // The command as given, for the banner's "Exec" line.
    std::string commandText() const;

    bool optionFound(const std::string& name) const;
    // The option's argument converted to T: std::string, std::filesystem::path,
    // double, int, long, long long.  FatalError if absent or not convertible.
    template <class T> T option(const std::string& name) const;
    template <class T> T optionOrDefault(const std::string& name, const T& deflt) const
    {
        return optionFound(name) ? option<T>(name) : deflt;
    }

    // The times selected by -time / -latestTime (all times without them)
    // among the case's times: those its series index lists, or its time
    // directories when it has no index (listCaseTimes); FatalError listing
    // the available times if none is selected.
    std::vector<TimeDirectory> selectedTimes() const;

private:
    struct OptionSpec
    {
        std::string argName; // empty for a switch
        std::string description;
    };
    const OptionSpec* findSpec(const std::string& name) const;
    const std::string& argument(const std::string& name) const;

    std::string programName_;
    std::string description_;
    std::vector<std::pair<std::string, OptionSpec>> specs_; // in registration order
    std::vector<std::pair<std::string, std::string>> dictionaries_;
    std::map<std::string, std::string> found_;
    std::vector<std::string> args_;
    std::filesystem::path caseDir_ = ".";
};

template <> std::string CommandLine::option<std::string>(const std::string& name) const;
template <>
std::filesystem::path CommandLine::option<std::filesystem::path>(const std::string& name) const;
template <> double CommandLine::option<double>(const std::string& name) const;
template <> int CommandLine::option<int>(const std::string& name) const;
template <> long CommandLine::option<long>(const std::string& name) const;
template <> long long CommandLine::option<long long>(const std::string& name) const;

// OpenFOAM-like header at the start of a run: program and version, the
// command, date, time, host, PID, case and the number of OpenMP threads.
void printBanner(std::ostream& out, const std::string& programName,
                 const std::filesystem::path& caseDir, const std::string& commandText = "");

} // namespace isph
