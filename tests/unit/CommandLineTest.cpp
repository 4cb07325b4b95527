#include "case/CommandLine.hpp"
#include "core/FatalError.hpp"

#include "TestDirectory.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace isph;
namespace fs = std::filesystem;

namespace
{

using TempCase = isph::test::TestDirectory;

CommandLine sampleUtility()
{
    CommandLine cl("sampleUtility", "Computes something from the written particle files.");
    cl.addTimeOptions();
    cl.addOption("maxCo", "value", "Courant number limit");
    cl.addOption("steps", "n", "Number of steps");
    cl.addOption("dict", "file", "Alternative dictionary");
    cl.addBoolOption("overwrite", "Overwrite the latest time");
    cl.addDictionary("system/sampleDict", "what to sample");
    return cl;
}

std::string errorOf(CommandLine& cl, const std::vector<std::string>& args)
{
    std::ostringstream out;
    try
    {
        cl.parse(args, out);
    }
    catch (const FatalError& e)
    {
        return e.what();
    }
    return "";
}

} // namespace

TEST(CommandLine, DefaultsToCurrentCase)
{
    CommandLine cl = sampleUtility();
    std::ostringstream out;
    EXPECT_TRUE(cl.parse({}, out));
    EXPECT_EQ(cl.caseDir(), fs::path("."));
    EXPECT_FALSE(cl.optionFound("overwrite"));
    EXPECT_TRUE(out.str().empty());
}

TEST(CommandLine, CaseAndTypedOptions)
{
    TempCase c;
    CommandLine cl = sampleUtility();
    std::ostringstream out;
    ASSERT_TRUE(cl.parse({"-case", c.path().string(), "-maxCo", "0.25", "-steps", "12",
                          "-overwrite", "-dict", "system/other"},
                         out));
    EXPECT_EQ(cl.caseDir(), c.path());
    EXPECT_TRUE(cl.optionFound("overwrite"));
    EXPECT_TRUE(cl.optionFound("maxCo"));
    EXPECT_DOUBLE_EQ(cl.option<double>("maxCo"), 0.25);
    EXPECT_EQ(cl.option<int>("steps"), 12);
    EXPECT_EQ(cl.option<long>("steps"), 12);
    EXPECT_EQ(cl.option<std::string>("dict"), "system/other");
    EXPECT_EQ(cl.option<fs::path>("dict"), fs::path("system/other"));
    EXPECT_DOUBLE_EQ(cl.optionOrDefault<double>("time", 7.0), 7.0);
    EXPECT_EQ(cl.optionOrDefault<int>("steps", 3), 12);
    EXPECT_EQ(cl.commandText(), "sampleUtility -case " + c.path().string() +
                                    " -maxCo 0.25 -steps 12 -overwrite -dict system/other");
}

TEST(CommandLine, BadValuesAreErrors)
{
    CommandLine cl = sampleUtility();
    std::ostringstream out;
    ASSERT_TRUE(cl.parse({"-maxCo", "abc", "-steps", "1.5"}, out));
    try
    {
        cl.option<double>("maxCo");
        FAIL() << "expected FatalError";
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find("'-maxCo'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("'abc'"), std::string::npos) << e.what();
    }
    EXPECT_THROW(cl.option<int>("steps"), FatalError);
    EXPECT_THROW(cl.option<double>("dict"), FatalError); // not given
}

TEST(CommandLine, UnknownOptionPointsAtHelp)
{
    CommandLine cl = sampleUtility();
    EXPECT_EQ(errorOf(cl, {"-foo"}), "unknown option '-foo' (see -help)");
    EXPECT_NE(errorOf(cl, {"stray"}).find("(see -help)"), std::string::npos);
}

TEST(CommandLine, MissingArgumentIsAnError)
{
    CommandLine cl = sampleUtility();
    const std::string message = errorOf(cl, {"-case"});
    EXPECT_NE(message.find("'-case'"), std::string::npos) << message;
    EXPECT_NE(message.find("(see -help)"), std::string::npos) << message;
    EXPECT_NE(errorOf(cl, {"-maxCo"}), "");
}

TEST(CommandLine, MissingCaseIsAnError)
{
    CommandLine cl = sampleUtility();
    const std::string message = errorOf(cl, {"-case", "/nonexistent/isph/case"});
    EXPECT_NE(message.find("/nonexistent/isph/case"), std::string::npos) << message;
}

TEST(CommandLine, HelpPrintsUsage)
{
    CommandLine cl = sampleUtility();
    std::ostringstream out;
    EXPECT_FALSE(cl.parse({"-maxCo", "1", "-help"}, out));
    const std::string text = out.str();
    for (const char* expected :
         {"Usage: sampleUtility [OPTIONS]", "Computes something from the written particle files.",
          "-case <dir>", "-time <ranges>", "-latestTime", "-maxCo <value>", "Courant number limit",
          "-overwrite", "Overwrite the latest time", "-help", "system/sampleDict",
          "what to sample"})
    {
        EXPECT_NE(text.find(expected), std::string::npos) << expected << "\n" << text;
    }
}

TEST(CommandLine, HelpExitsWithZero)
{
    CommandLine cl = sampleUtility();
    const char* argv[] = {"sampleUtility", "-help"};
    EXPECT_EXIT(cl.parse(2, argv), ::testing::ExitedWithCode(0), "");
}

TEST(CommandLine, TimeSelection)
{
    TempCase c;
    for (const char* t : {"0", "0.1", "0.2", "0.3"})
    {
        c.addTime(t);
    }
    std::ostringstream out;
    {
        CommandLine cl = sampleUtility();
        ASSERT_TRUE(cl.parse({"-case", c.path().string(), "-time", "0.1:0.2"}, out));
        const auto times = cl.selectedTimes();
        ASSERT_EQ(times.size(), 2u);
        EXPECT_EQ(times[0].name, "0.1");
        EXPECT_EQ(times[1].name, "0.2");
    }
    {
        CommandLine cl = sampleUtility();
        ASSERT_TRUE(cl.parse({"-case", c.path().string(), "-latestTime"}, out));
        const auto times = cl.selectedTimes();
        ASSERT_EQ(times.size(), 1u);
        EXPECT_EQ(times[0].name, "0.3");
    }
    {
        CommandLine cl = sampleUtility();
        ASSERT_TRUE(cl.parse({"-case", c.path().string()}, out));
        EXPECT_EQ(cl.selectedTimes().size(), 4u);
    }
    {
        CommandLine cl = sampleUtility();
        ASSERT_TRUE(cl.parse({"-case", c.path().string(), "-time", "5"}, out));
        EXPECT_THROW(cl.selectedTimes(), FatalError);
    }
    {
        CommandLine cl("solverLike", "No time options.");
        EXPECT_EQ(errorOf(cl, {"-latestTime"}), "unknown option '-latestTime' (see -help)");
    }
}

TEST(CommandLine, BannerIsShortAndComplete)
{
    TempCase c;
    std::ostringstream out;
    printBanner(out, "isphFoam", c.path(), "isphFoam -case " + c.path().string());
    const std::string text = out.str();
    for (const char* expected :
         {"isphFoam", "0.1.0", "Exec", "Date", "Time", "Host", "PID", "Case", "nThreads"})
    {
        EXPECT_NE(text.find(expected), std::string::npos) << expected << "\n" << text;
    }
    EXPECT_NE(text.find(c.path().string()), std::string::npos) << text;
    EXPECT_LE(std::count(text.begin(), text.end(), '\n'), 14);
}

// -threads N sets the OpenMP team of every program; a bad count is an error.
TEST(CommandLine, ThreadsOptionSetsTheTeamAndRejectsBadCounts)
{
    const int before = omp_get_max_threads();
    isph::CommandLine a("prog", "test");
    std::ostringstream out;
    ASSERT_TRUE(a.parse(std::vector<std::string>{"-threads", "3"}, out));
    EXPECT_EQ(omp_get_max_threads(), 3);
    omp_set_num_threads(before);
    for (const char* bad : {"0", "-2", "two", "1.5", "5000"})
    {
        isph::CommandLine b("prog", "test");
        try
        {
            b.parse(std::vector<std::string>{"-threads", bad}, out);
            ADD_FAILURE() << bad;
        }
        catch (const isph::FatalError& e)
        {
            EXPECT_NE(std::string(e.what()).find("option '-threads': expected a whole number"),
                      std::string::npos)
                << e.what();
        }
    }
}
