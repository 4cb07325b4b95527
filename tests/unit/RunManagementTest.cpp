// Runs and re-runs of a case (issue #17): the case lock, the temporaries of
// interrupted writes, a start at or past endTime, a fresh run over an earlier
// run's times, the utilities' times from the series index, and the pace
// behind the time-left estimate.
#include "case/CaseLock.hpp"
#include "case/CaseOutput.hpp"
#include "case/CommandLine.hpp"
#include "case/MemoryGuard.hpp"
#include "case/RunControl.hpp"
#include "case/StepPace.hpp"
#include "case/TimeDirectories.hpp"
#include "core/AtomicFile.hpp"
#include "core/FatalError.hpp"
#include "io/ParticleFile.hpp"

#include "TestDirectory.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

using namespace isph;
namespace fs = std::filesystem;

namespace
{

using TempCase = isph::test::TestDirectory;

std::string errorOf(const std::function<void()>& f)
{
    try
    {
        f();
    }
    catch (const FatalError& e)
    {
        return e.what();
    }
    return "";
}

// The id of a process that has ended (a child that exits at once, reaped).
long deadPid()
{
    const pid_t child = ::fork();
    if (child == 0)
        ::_exit(0);
    int status = 0;
    ::waitpid(child, &status, 0);
    return static_cast<long>(child);
}

std::string host()
{
    char name[256] = "";
    ::gethostname(name, sizeof(name));
    name[sizeof(name) - 1] = '\0';
    return name;
}

std::string readText(const fs::path& file)
{
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

std::vector<std::string> names(const std::vector<TimeDirectory>& times)
{
    std::vector<std::string> out;
    for (const auto& t : times)
        out.push_back(t.name);
    return out;
}

RunControl controlFrom(StartFrom from, double endTime)
{
    RunControl rc;
    rc.startFrom = from;
    rc.endTime = endTime;
    rc.file = "system/controlDict";
    return rc;
}

} // namespace

// --- Case lock ---------------------------------------------------------------

// While one lock is held, taking the case's lock again fails with the
// holder's process id and host (flock is per open file, so this holds within
// one process too); the lock file is no time directory; it is gone once the
// holder is destroyed, and the case can be locked again.
TEST(CaseLock, SecondLockStopsWithTheHoldersProcessId)
{
    TempCase c;
    c.addTime("0");
    std::ostringstream log;
    {
        const CaseLock first(c.path(), log);
        EXPECT_EQ(first.path(), c.path() / ".isphFoam.lock");
        EXPECT_EQ(readText(first.path()), std::to_string(::getpid()) + " " + host() + "\n");
        const std::string message = errorOf([&] { CaseLock second(c.path(), log); });
        EXPECT_NE(message.find("is in use: isphFoam process " + std::to_string(::getpid()) +
                               " on host " + host()),
                  std::string::npos)
            << message;
        EXPECT_NE(message.find("kill " + std::to_string(::getpid())), std::string::npos) << message;
        EXPECT_NE(message.find(".isphFoam.lock"), std::string::npos) << message;
        // The refused second lock left the first one's file alone.
        EXPECT_TRUE(fs::exists(first.path()));
        EXPECT_EQ(names(listTimeDirectories(c.path())), std::vector<std::string>{"0"});
        EXPECT_EQ(names(listCaseTimes(c.path())), std::vector<std::string>{"0"});
    }
    EXPECT_FALSE(fs::exists(c.path() / ".isphFoam.lock"));
    EXPECT_EQ(log.str(), "");
    EXPECT_NO_THROW(CaseLock again(c.path(), log));
}

// The lock of a process that is gone (kill -9 left it) is taken over, with a
// warning naming that process; the file then names this one.
TEST(CaseLock, StaleLockOfAGoneProcessIsTakenOverWithAWarning)
{
    TempCase c;
    const long gone = deadPid();
    c.write(".isphFoam.lock", std::to_string(gone) + " " + host() + "\n");
    std::ostringstream log;
    {
        const CaseLock lock(c.path(), log);
        EXPECT_NE(log.str().find("--> FOAM Warning: took over the stale case lock"),
                  std::string::npos)
            << log.str();
        EXPECT_NE(log.str().find("of isphFoam process " + std::to_string(gone) + " on host " +
                                 host() + ", which no longer runs"),
                  std::string::npos)
            << log.str();
        EXPECT_EQ(readText(lock.path()), std::to_string(::getpid()) + " " + host() + "\n");
    }
    EXPECT_FALSE(fs::exists(c.path() / ".isphFoam.lock"));
}

// A lock naming a process that runs on this host (its id given to another
// program after a kill -9), or a process on another host, is not taken over:
// the message names the process and the file to remove; the file stays.
TEST(CaseLock, LockOfALiveProcessOrAnotherHostIsLeftToTheUser)
{
    TempCase c;
    std::ostringstream log;
    const long parent = static_cast<long>(::getppid());
    c.write(".isphFoam.lock", std::to_string(parent) + " " + host() + "\n");
    std::string message = errorOf([&] { CaseLock lock(c.path(), log); });
    EXPECT_NE(message.find("locked by process " + std::to_string(parent)), std::string::npos)
        << message;
    EXPECT_NE(message.find("remove '" + (c.path() / ".isphFoam.lock").string() + "'"),
              std::string::npos)
        << message;
    EXPECT_TRUE(fs::exists(c.path() / ".isphFoam.lock"));

    c.write(".isphFoam.lock", "4242 elsewhere.example\n");
    message = errorOf([&] { CaseLock lock(c.path(), log); });
    EXPECT_NE(message.find("locked by isphFoam process 4242 on host elsewhere.example"),
              std::string::npos)
        << message;
    EXPECT_EQ(readText(c.path() / ".isphFoam.lock"), "4242 elsewhere.example\n");
    EXPECT_EQ(log.str(), "");
}

// --- Temporaries of interrupted writes ---------------------------------------

TEST(AtomicFile, TemporaryNames)
{
    long pid = 0;
    EXPECT_TRUE(isTemporaryName("particles.vtp.tmp.1234", pid));
    EXPECT_EQ(pid, 1234);
    const std::string made = temporaryPathFor("0.1/particles.vtp").filename().string();
    EXPECT_TRUE(isTemporaryName(made, pid)) << made;
    EXPECT_EQ(pid, static_cast<long>(::getpid()));
    for (const char* other : {"particles.vtp", "particles.vtp.tmp.", "particles.vtp.tmp.12a",
                              ".tmp.12", "particles.tmp"})
        EXPECT_FALSE(isTemporaryName(other, pid)) << other;
}

// The temporaries of dead writers are removed from the case folder and every
// time-named folder (a folder that only held one goes too); those of a live
// process (a utility writing now) and other files stay.
TEST(AtomicFile, InterruptedWritesAreRemovedFromTheCase)
{
    TempCase c;
    const std::string gone = std::to_string(deadPid());
    const std::string live = std::to_string(::getppid());
    c.addTime("0");
    c.write("0/particles.vtp.tmp." + gone, "half a file");
    c.write("particles.vtp.series.tmp." + gone, "{");
    c.write("0.05/particles.vtp.tmp." + gone, "the first write of 0.05, killed");
    c.write("0/particles.vtp.tmp." + live, "a utility writing now");
    c.write("system/controlDict.tmp." + gone, "not a time folder: left alone");
    c.write("0/notes.tmp", "no pid");

    const auto removed = removeInterruptedWrites(c.path());
    EXPECT_EQ(removed.size(), 3u);
    EXPECT_FALSE(fs::exists(c.path() / ("0/particles.vtp.tmp." + gone)));
    EXPECT_FALSE(fs::exists(c.path() / ("particles.vtp.series.tmp." + gone)));
    EXPECT_FALSE(fs::exists(c.path() / "0.05"));
    EXPECT_TRUE(fs::exists(c.path() / ("0/particles.vtp.tmp." + live)));
    EXPECT_TRUE(fs::exists(c.path() / ("system/controlDict.tmp." + gone)));
    EXPECT_TRUE(fs::exists(c.path() / "0/notes.tmp"));
    EXPECT_TRUE(fs::exists(c.path() / "0/particles.vtp"));
    EXPECT_TRUE(removeInterruptedWrites(c.path()).empty());
}

// --- Start at or past endTime; a fresh run over later times -------------------

TEST(RunControl, NothingToDoAtOrPastEndTime)
{
    TempCase c;
    c.addTime("0");
    c.addTime("1.2");
    const RunControl latest = controlFrom(StartFrom::latestTime, 1);
    const TimeDirectory start = latest.startDirectory(c.path());
    EXPECT_EQ(latest.nothingToDo(start),
              "Nothing to do: the latest time 1.2 is at or past endTime 1 (system/controlDict); "
              "raise endTime to continue");
    // At endTime exactly is nothing to do too; before it there are steps.
    EXPECT_NE(controlFrom(StartFrom::latestTime, 1.2).nothingToDo(start), "");
    EXPECT_EQ(controlFrom(StartFrom::latestTime, 2).nothingToDo(start), "");
}

TEST(RunControl, FreshRunOverLaterTimesIsRefused)
{
    TempCase c;
    for (const char* t : {"0", "0.05", "0.1", "0.15"})
        c.addTime(t);
    const RunControl fresh = controlFrom(StartFrom::startTime, 1);
    const TimeDirectory start = fresh.startDirectory(c.path());
    ASSERT_EQ(start.name, "0");
    const std::string message = errorOf([&] { fresh.checkNoLaterTimes(c.path(), start); });
    for (const char* part :
         {"startFrom startTime (system/controlDict) starts a new run from time 0",
          "holds 3 later time directories (the first 0.05, the last 0.15) of an earlier run",
          "Nothing was deleted", "./Allclean", "set startFrom latestTime"})
        EXPECT_NE(message.find(part), std::string::npos) << part << "\n" << message;
    EXPECT_EQ(names(listTimeDirectories(c.path())),
              (std::vector<std::string>{"0", "0.05", "0.1", "0.15"}));

    const RunControl first = controlFrom(StartFrom::firstTime, 1);
    EXPECT_NE(
        errorOf([&] { first.checkNoLaterTimes(c.path(), start); }).find("startFrom firstTime"),
        std::string::npos);
    // Continuing (latestTime) and a fresh run from the latest time are fine.
    const RunControl latest = controlFrom(StartFrom::latestTime, 1);
    EXPECT_NO_THROW(latest.checkNoLaterTimes(c.path(), latest.startDirectory(c.path())));
    RunControl fromLast = controlFrom(StartFrom::startTime, 1);
    fromLast.startTime = 0.15;
    EXPECT_NO_THROW(fromLast.checkNoLaterTimes(c.path(), fromLast.startDirectory(c.path())));
}

// --- The utilities' times: the series index ---------------------------------

// With an index the case's times are the ones it lists that are on disk (a
// time directory of another run is not among them), in time order; -time and
// -latestTime select among them.  Without an index: the time directories.
TEST(TimeDirectories, CaseTimesFollowTheSeriesIndex)
{
    TempCase c;
    for (const char* t : {"0", "0.1", "0.2", "0.3", "0.7"})
        c.addTime(t);
    using V = std::vector<std::string>;
    EXPECT_EQ(names(listCaseTimes(c.path())), (V{"0", "0.1", "0.2", "0.3", "0.7"}));

    // 0.7 is an earlier run's; 0.25 was listed but removed by hand.
    writeTimeSeriesIndex(c.path(), {{0, "0/particles.vtp"},
                                    {0.1, "0.1/particles.vtp"},
                                    {0.2, "0.2/particles.vtp"},
                                    {0.25, "0.25/particles.vtp"},
                                    {0.3, "0.3/particles.vtp"}});
    std::string source;
    const auto times = listCaseTimes(c.path(), &source);
    EXPECT_EQ(names(times), (V{"0", "0.1", "0.2", "0.3"}));
    EXPECT_EQ(times[1].value, 0.1);
    EXPECT_EQ(times[1].particleFile(), c.path() / "0.1" / "particles.vtp");
    EXPECT_EQ(source, (c.path() / "particles.vtp.series").string());
    EXPECT_EQ(names(selectTimes(c.path(), "", true)), (V{"0.3"}));
    EXPECT_EQ(names(selectTimes(c.path(), "0.2:", false)), (V{"0.2", "0.3"}));
    const std::string message = errorOf([&] { selectTimes(c.path(), "0.7", false); });
    EXPECT_NE(message.find("particles.vtp.series'; available times: 0 0.1 0.2 0.3"),
              std::string::npos)
        << message;

    // Every utility selects through CommandLine::selectedTimes.
    CommandLine cl("sampleUtility", "Works on written times.");
    cl.addTimeOptions();
    std::ostringstream out;
    ASSERT_TRUE(cl.parse({"-case", c.path().string(), "-latestTime"}, out));
    EXPECT_EQ(names(cl.selectedTimes()), (V{"0.3"}));
    ASSERT_TRUE(cl.parse({"-case", c.path().string()}, out));
    EXPECT_EQ(names(cl.selectedTimes()), (V{"0", "0.1", "0.2", "0.3"}));

    fs::remove(c.path() / "particles.vtp.series");
    EXPECT_EQ(names(selectTimes(c.path(), "", true)), (V{"0.7"}));
}

// An index that is not isphFoam's JSON is an error naming the file and the line.
TEST(TimeDirectories, BadSeriesIndexNamesTheFileAndLine)
{
    TempCase c;
    c.addTime("0");
    c.write("particles.vtp.series",
            "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n"
            "    { \"name\" : \"0/particles.vtp\" \"time\" : 0 }\n  ]\n}\n");
    std::string message = errorOf([&] { listCaseTimes(c.path()); });
    EXPECT_NE(message.find("particles.vtp.series:4: expected ',' or '}'"), std::string::npos)
        << message;
    c.write("particles.vtp.series", "{ \"files\" : [ { \"name\" : \"0/particles.vtp\" } ] }");
    message = errorOf([&] { listCaseTimes(c.path()); });
    EXPECT_NE(message.find("with both \"name\" and \"time\""), std::string::npos) << message;
    c.write("particles.vtp.series",
            "{ \"files\" : [ { \"name\" : \"run/p.vtp\", \"time\" : 0 } ] }");
    message = errorOf([&] { listCaseTimes(c.path()); });
    EXPECT_NE(message.find("entry 'run/p.vtp' (time 0"), std::string::npos) << message;
    EXPECT_NE(message.find("expected <time>/particles.vtp"), std::string::npos) << message;
}

// --- The pace behind the time left ------------------------------------------

// 50 slow steps (1 s each) then 50 fast ones (0.1 s each), 0.01 s of
// simulated time each: 0.5 s of simulated time left takes 50 fast steps,
// 5 s.  (The mean since the start, 55 s for 1 s simulated, said 27.5 s.)
TEST(StepPace, TimeLeftFollowsTheRecentSteps)
{
    StepPace pace;
    EXPECT_LT(pace.secondsLeft(1.5), 0);
    double t = 0;
    double clock = 0;
    pace.record(t, clock);
    EXPECT_LT(pace.secondsLeft(1.5), 0);
    for (int i = 0; i < 50; ++i)
        pace.record(t += 0.01, clock += 1);
    EXPECT_NEAR(pace.secondsLeft(t + 0.5), 50, 1e-9);
    for (int i = 0; i < 50; ++i)
        pace.record(t += 0.01, clock += 0.1);
    EXPECT_NEAR(pace.secondsLeft(t + 0.5), 5, 1e-9);
    EXPECT_EQ(pace.secondsLeft(t), 0);
    // A shorter window follows a change sooner.
    StepPace two(2);
    two.record(0, 0);
    two.record(1, 10);
    two.record(2, 11);
    two.record(3, 12);
    EXPECT_NEAR(two.secondsLeft(4), 1, 1e-12);
}

// isphFoam's memory guard: a case larger than the available memory is
// refused with both figures and the file; an unknown available memory (0)
// passes.
TEST(MemoryGuard, RefusesACaseLargerThanTheAvailableMemory)
{
    EXPECT_NO_THROW(isph::checkMemoryFor(10000, 1e9, "0/particles.vtp"));
    EXPECT_NO_THROW(isph::checkMemoryFor(10000000, 0, "0/particles.vtp"));
    try
    {
        isph::checkMemoryFor(10000000, 2e9, "0/particles.vtp");
        FAIL() << "no error";
    }
    catch (const isph::FatalError& e)
    {
        const std::string m = e.what();
        // 1050 bytes a particle in 2D, 1100 in 3D (setup/ParticleBudget.hpp).
        EXPECT_NE(m.find(std::string("0/particles.vtp: 10000000 particles need about ") +
                         (isph::dim == 2 ? "10.5" : "11") + " GB"),
                  std::string::npos)
            << m;
        EXPECT_NE(m.find("more than the 2 GB this machine has available"), std::string::npos) << m;
    }
    EXPECT_GT(isph::availableMemoryBytes(), 0);
}
