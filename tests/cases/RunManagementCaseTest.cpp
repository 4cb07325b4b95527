// Runs and re-runs of a case as a user makes them (issue #17): a second
// solver on a running case, kills, a start at or past endTime, a fresh run
// over an earlier run's times, the temporaries of an interrupted write, the
// log while the run goes on, the utilities' times and Allclean.  Each test
// states its pass criterion beside it.
#include "CaseRunner.hpp"

#include "case/TimeDirectories.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <fstream>
#include <set>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using namespace isph;
using isph::test::ScratchCase;
namespace fs = std::filesystem;

namespace
{

// The coarse dam break (dx = 0.05), as in SolverCaseTest.
ScratchCase coarseDamBreak(const std::string& name, double endTime, double writeInterval)
{
    ScratchCase c("damBreak", name);
    c.set("system/particleSetupDict", "spacing", "0.05");
    c.set("system/controlDict", "endTime", std::to_string(endTime));
    c.set("system/controlDict", "writeInterval", std::to_string(writeInterval));
    return c;
}

std::string readText(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

std::vector<std::string> timeNames(const fs::path& caseDir)
{
    std::vector<std::string> out;
    for (const auto& t : listTimeDirectories(caseDir))
        out.push_back(t.name);
    return out;
}

// A copy of the time directory 0 under another time's name (a time an
// earlier run wrote, for the tests that do not need its contents).
void copyTime(const ScratchCase& c, const std::string& name)
{
    fs::copy(c.dir() / "0", c.dir() / name, fs::copy_options::recursive);
}

// The id of a process that has ended.
long deadPid()
{
    const pid_t child = ::fork();
    if (child == 0)
        ::_exit(0);
    int status = 0;
    ::waitpid(child, &status, 0);
    return static_cast<long>(child);
}

// A program of the project running in the case in the background, its
// output to `log` in the case, one OpenMP thread.  Killed if still running
// when destroyed.
class Background
{
public:
    Background(const ScratchCase& c, const std::string& program, const std::string& log)
    {
        const std::string binary = std::string(ISPH_BIN_DIR) + "/" + program;
        const std::string logFile = (c.dir() / log).string();
        const std::string caseDir = c.dir().string();
        pid_ = ::fork();
        if (pid_ == 0)
        {
            const int fd = ::open(logFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            if (fd < 0 || ::chdir(caseDir.c_str()) != 0)
                ::_exit(126);
            ::dup2(fd, 1);
            ::dup2(fd, 2);
            ::setenv("OMP_NUM_THREADS", "1", 1);
            ::execl(binary.c_str(), binary.c_str(), static_cast<char*>(nullptr));
            ::_exit(127);
        }
    }
    ~Background()
    {
        if (running())
        {
            ::kill(pid_, SIGKILL);
            wait();
        }
    }
    Background(const Background&) = delete;
    Background& operator=(const Background&) = delete;

    pid_t pid() const { return pid_; }
    bool running()
    {
        if (pid_ <= 0 || done_)
            return false;
        const pid_t r = ::waitpid(pid_, &status_, WNOHANG);
        done_ = r == pid_;
        return r == 0;
    }
    // The wait status (waitpid) once the process has ended.
    int wait()
    {
        if (!done_ && pid_ > 0)
        {
            ::waitpid(pid_, &status_, 0);
            done_ = true;
        }
        return status_;
    }

private:
    pid_t pid_ = -1;
    int status_ = 0;
    bool done_ = false;
};

// Waits (up to a minute) until `file` holds `text`; false on timeout.
bool waitForText(const fs::path& file, const std::string& text)
{
    for (int i = 0; i < 3000; ++i)
    {
        if (readText(file).find(text) != std::string::npos)
            return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
}

} // namespace

// A second isphFoam on a running case stops at once (well within 30 s;
// the first one runs for minutes) with exit 1 and a message naming the first
// one's process id, and the first one keeps running.  SIGTERM ends the first
// one and removes its lock; kill -9 leaves the lock, and the next run takes
// it over with a warning naming the killed process, runs (exit 0) and
// removes the lock at its end; a run that stops on a FatalError removes it
// too.
TEST(CaseLock, SecondSolverStopsAtOnceAndAKilledOnesLockIsTakenOver)
{
    ScratchCase c = coarseDamBreak("CaseLockSecondSolver", 10, 10);
    ASSERT_EQ(c.run("particleSetup"), 0) << c.log("particleSetup");
    const fs::path lock = c.dir() / ".isphFoam.lock";
    {
        Background first(c, "isphFoam", "log.isphFoam.first");
        const std::string firstPid = std::to_string(first.pid());
        ASSERT_TRUE(waitForText(lock, firstPid + " ")) << readText(c.dir() / "log.isphFoam.first");

        {
            Background secondRun(c, "isphFoam", "log.isphFoam.second");
            for (int i = 0; i < 1500 && secondRun.running(); ++i)
                std::this_thread::sleep_for(std::chrono::milliseconds(20));
            ASSERT_FALSE(secondRun.running()) << "the second isphFoam still runs after 30 s";
            const int status = secondRun.wait();
            EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << status;
        }
        const std::string second = c.log("isphFoam", ".second");
        EXPECT_NE(second.find("FOAM FATAL ERROR"), std::string::npos) << second;
        EXPECT_NE(second.find("is in use: isphFoam process " + firstPid), std::string::npos)
            << second;
        EXPECT_TRUE(first.running());
        EXPECT_NE(readText(lock).find(firstPid + " "), std::string::npos);

        ::kill(first.pid(), SIGTERM);
        const int status = first.wait();
        EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
        EXPECT_FALSE(fs::exists(lock));
    }
    std::string killedPid;
    {
        Background killed(c, "isphFoam", "log.isphFoam.killed");
        killedPid = std::to_string(killed.pid());
        ASSERT_TRUE(waitForText(lock, killedPid + " "));
        ::kill(killed.pid(), SIGKILL);
        killed.wait();
        EXPECT_TRUE(fs::exists(lock)) << "kill -9 leaves the lock";
    }
    c.set("system/controlDict", "endTime", "0.005");
    EXPECT_EQ(c.run("isphFoam", "", ".takeover"), 0) << c.log("isphFoam", ".takeover");
    const std::string takeover = c.log("isphFoam", ".takeover");
    EXPECT_NE(takeover.find("--> FOAM Warning: took over the stale case lock"), std::string::npos)
        << takeover;
    EXPECT_NE(takeover.find("of isphFoam process " + killedPid + " on host"), std::string::npos)
        << takeover;
    EXPECT_NE(takeover.find("\nEnd\n"), std::string::npos) << takeover;
    EXPECT_FALSE(fs::exists(lock));
    EXPECT_EQ(timeNames(c.dir()), (std::vector<std::string>{"0", "0.005"}));

    c.set("system/controlDict", "endTime", "abc");
    EXPECT_EQ(c.run("isphFoam", "", ".fatal"), 1);
    EXPECT_NE(c.log("isphFoam", ".fatal").find("keyword 'endTime'"), std::string::npos);
    EXPECT_FALSE(fs::exists(lock));
}

// startFrom latestTime with the latest time (1.2) past endTime (1): a line
// saying so and what to do, End, exit 0; nothing written, no lock left.
TEST(Rerun, LatestTimeAtOrPastEndTimeHasNothingToDo)
{
    ScratchCase c = coarseDamBreak("RerunNothingToDo", 1, 0.05);
    ASSERT_EQ(c.run("particleSetup"), 0) << c.log("particleSetup");
    copyTime(c, "1.2");
    c.set("system/controlDict", "startFrom", "latestTime");
    EXPECT_EQ(c.run("isphFoam"), 0) << c.log("isphFoam");
    const std::string log = c.log("isphFoam");
    EXPECT_NE(log.find("Nothing to do: the latest time 1.2 is at or past endTime 1 ("),
              std::string::npos)
        << log;
    EXPECT_NE(log.find("system/controlDict); raise endTime to continue\n\nEnd\n"),
              std::string::npos)
        << log;
    EXPECT_EQ(log.find("Starting time loop"), std::string::npos) << log;
    EXPECT_EQ(timeNames(c.dir()), (std::vector<std::string>{"0", "1.2"}));
    EXPECT_FALSE(fs::exists(c.dir() / ".isphFoam.lock"));
}

// startFrom startTime (0) in a case holding an earlier run's 0.05, 0.1 and
// 0.15: exit 1, a message with their number, the first and the last, and the
// ways on (./Allclean, startFrom latestTime); every directory is still there,
// untouched, and nothing new was written.
TEST(Rerun, FreshRunOverAnEarlierRunsTimesIsRefused)
{
    ScratchCase c = coarseDamBreak("RerunOverLaterTimes", 0.2, 0.05);
    ASSERT_EQ(c.run("particleSetup"), 0) << c.log("particleSetup");
    for (const char* t : {"0.05", "0.1", "0.15"})
        copyTime(c, t);
    std::vector<fs::file_time_type> before;
    for (const auto& t : listTimeDirectories(c.dir()))
        before.push_back(fs::last_write_time(t.particleFile()));
    const std::string index = readText(c.dir() / "particles.vtp.series");

    EXPECT_EQ(c.run("isphFoam"), 1);
    const std::string log = c.log("isphFoam");
    for (const char* part :
         {"FOAM FATAL ERROR", "startFrom startTime (", "starts a new run from time 0, but case '",
          "holds 3 later time directories (the first 0.05, the last 0.15) of an earlier run",
          "Nothing was deleted", "./Allclean",
          "to continue the earlier run from 0.15, set "
          "startFrom latestTime"})
        EXPECT_NE(log.find(part), std::string::npos) << part << "\n" << log;
    EXPECT_EQ(log.find("Starting time loop"), std::string::npos) << log;

    EXPECT_EQ(timeNames(c.dir()), (std::vector<std::string>{"0", "0.05", "0.1", "0.15"}));
    std::vector<fs::file_time_type> after;
    for (const auto& t : listTimeDirectories(c.dir()))
        after.push_back(fs::last_write_time(t.particleFile()));
    EXPECT_EQ(before, after);
    EXPECT_EQ(readText(c.dir() / "particles.vtp.series"), index);
    EXPECT_FALSE(fs::exists(c.dir() / ".isphFoam.lock"));
}

// The temporaries a kill during a write left (of a process that is gone: in
// 0/, the series index's in the case folder, and the only file of a time
// folder 0.05 whose first write was killed) are removed when isphFoam starts,
// with a line naming their number; the run then goes on (exit 0).
TEST(InterruptedWrite, TemporariesAreRemovedAtTheNextStart)
{
    ScratchCase c = coarseDamBreak("InterruptedWrite", 0.005, 0.05);
    ASSERT_EQ(c.run("particleSetup"), 0) << c.log("particleSetup");
    const std::string gone = std::to_string(deadPid());
    const std::vector<fs::path> temporaries{c.dir() / ("0/particles.vtp.tmp." + gone),
                                            c.dir() / ("particles.vtp.series.tmp." + gone),
                                            c.dir() / ("0.05/particles.vtp.tmp." + gone)};
    for (const auto& t : temporaries)
    {
        fs::create_directories(t.parent_path());
        std::ofstream(t) << "half a file";
    }

    EXPECT_EQ(c.run("isphFoam"), 0) << c.log("isphFoam");
    const std::string log = c.log("isphFoam");
    EXPECT_NE(log.find("Removed 3 temporary files of an interrupted write"), std::string::npos)
        << log;
    EXPECT_NE(log.find("0.05/particles.vtp.tmp." + gone), std::string::npos) << log;
    for (const auto& t : temporaries)
        EXPECT_FALSE(fs::exists(t)) << t;
    EXPECT_FALSE(fs::exists(c.dir() / "0.05"));
    EXPECT_EQ(timeNames(c.dir()), (std::vector<std::string>{"0", "0.005"}));
}

// The log while isphFoam runs (as tail -f reads it) and after a kill -9 ends
// at the end of a line: every one of several snapshots taken during the
// time loop, and the file the killed run left.  (Fully buffered, the file
// grew in 4 kB blocks that end anywhere in a line.)
TEST(Log, EndsAtALineEndWhileRunningAndAfterAKill)
{
    ScratchCase c = coarseDamBreak("LogWholeLines", 10, 10);
    ASSERT_EQ(c.run("particleSetup"), 0) << c.log("particleSetup");
    const fs::path logFile = c.dir() / "log.isphFoam";
    Background run(c, "isphFoam", "log.isphFoam");
    ASSERT_TRUE(waitForText(logFile, "Starting time loop")) << readText(logFile);
    std::set<std::size_t> sizes;
    std::vector<std::string> cut;
    for (int i = 0; i < 3000 && sizes.size() < 8 && run.running(); ++i)
    {
        const std::string text = readText(logFile);
        if (sizes.insert(text.size()).second && text.back() != '\n')
            cut.push_back(text.substr(text.size() > 80 ? text.size() - 80 : 0));
        std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
    EXPECT_GE(sizes.size(), 8u);
    EXPECT_TRUE(cut.empty()) << cut.size() << " of " << sizes.size()
                             << " snapshots end inside a line, e.g. ..." << cut.front();
    ::kill(run.pid(), SIGKILL);
    run.wait();
    const std::string last = readText(logFile);
    ASSERT_FALSE(last.empty());
    EXPECT_EQ(last.back(), '\n') << "..." << last.substr(last.size() > 200 ? last.size() - 200 : 0);
    EXPECT_NE(last.find("Time = "), std::string::npos);
}

// particlesToCsv (as every utility: CommandLine::selectedTimes) works on the
// times of the series index: 0 and 0.05, not 0.3, which another run left;
// -latestTime is 0.05.  Without the index it falls back to the time
// directories, and -latestTime is 0.3.
TEST(Utilities, ReadTheTimesOfTheSeriesIndex)
{
    ScratchCase c = coarseDamBreak("UtilitiesSeriesIndex", 0.2, 0.05);
    ASSERT_EQ(c.run("particleSetup"), 0) << c.log("particleSetup");
    copyTime(c, "0.05");
    copyTime(c, "0.3");
    writeTimeSeriesIndex(c.dir(), {{0, "0/particles.vtp"}, {0.05, "0.05/particles.vtp"}});

    ASSERT_EQ(c.run("particlesToCsv"), 0) << c.log("particlesToCsv");
    const fs::path out = c.dir() / "postProcessing/particlesToCsv";
    EXPECT_TRUE(fs::exists(out / "0.csv"));
    EXPECT_TRUE(fs::exists(out / "0.05.csv"));
    EXPECT_FALSE(fs::exists(out / "0.3.csv")) << c.log("particlesToCsv");

    ASSERT_EQ(c.run("particlesToCsv", "-latestTime", ".latest"), 0);
    EXPECT_NE(c.log("particlesToCsv", ".latest").find("Time = 0.05:"), std::string::npos)
        << c.log("particlesToCsv", ".latest");
    ASSERT_EQ(c.run("particlesToCsv", "-time '0.01:'", ".range"), 0);
    EXPECT_NE(c.log("particlesToCsv", ".range").find("Time = 0.05:"), std::string::npos);
    EXPECT_EQ(c.log("particlesToCsv", ".range").find("Time = 0.3:"), std::string::npos);

    fs::remove(c.dir() / "particles.vtp.series");
    ASSERT_EQ(c.run("particlesToCsv", "-latestTime", ".noIndex"), 0);
    EXPECT_NE(c.log("particlesToCsv", ".noIndex").find("Time = 0.3:"), std::string::npos)
        << c.log("particlesToCsv", ".noIndex");
}

// The tutorial's Allclean (etc/RunFunctions' cleanCase) removes a lock a
// kill -9 left, with the time directories.
TEST(Allclean, RemovesALeftLock)
{
    ScratchCase c("damBreak", "AllcleanLock");
    ASSERT_TRUE(fs::exists(c.dir() / "Allclean"));
    std::ofstream(c.dir() / ".isphFoam.lock") << "4242 somewhere\n";
    fs::create_directories(c.dir() / "0.1");
    std::ofstream(c.dir() / "0.1/particles.vtp") << "";
    const std::string command = "cd '" + c.dir().string() + "' && ISPH_PROJECT_DIR='" +
                                ISPH_SOURCE_DIR + "' ./Allclean > out.Allclean 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << readText(c.dir() / "out.Allclean");
    EXPECT_FALSE(fs::exists(c.dir() / ".isphFoam.lock"));
    EXPECT_FALSE(fs::exists(c.dir() / "0.1"));
    EXPECT_TRUE(fs::exists(c.dir() / "system/controlDict"));
}
