#include "case/CaseLock.hpp"

#include "core/FatalError.hpp"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <limits>
#include <ostream>
#include <sstream>
#include <sys/file.h>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

namespace isph
{

namespace
{

struct Holder
{
    long pid = 0;
    std::string host;
    bool valid = false;
    bool empty = true;
};

std::string hostName()
{
    char host[256] = "";
    if (::gethostname(host, sizeof(host)) != 0)
        return "unknown";
    host[sizeof(host) - 1] = '\0';
    return host;
}

Holder readHolder(int fd)
{
    char buffer[512];
    const ssize_t n = ::pread(fd, buffer, sizeof(buffer) - 1, 0);
    Holder h;
    if (n <= 0)
        return h;
    buffer[n] = '\0';
    h.empty = false;
    std::istringstream in(buffer);
    in >> h.pid >> h.host;
    h.valid = !in.fail() && h.pid > 0 && !h.host.empty();
    return h;
}

// The holder of a lock that is held: a run that has just taken it writes its
// process id right after, so an empty file is read again for a moment.
Holder waitForHolder(int fd)
{
    for (int i = 0; i < 50; ++i)
    {
        const Holder h = readHolder(fd);
        if (h.valid)
            return h;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return readHolder(fd);
}

bool sameFile(int fd, const char* path)
{
    struct stat held = {};
    struct stat named = {};
    return ::fstat(fd, &held) == 0 && ::stat(path, &named) == 0 && held.st_dev == named.st_dev &&
           held.st_ino == named.st_ino;
}

// EPERM: the process exists, under another user.  A pid no process can
// have (a cast would wrap it into a process group) runs nowhere.
bool processRuns(long pid)
{
    if (pid <= 0 || pid > std::numeric_limits<pid_t>::max())
        return false;
    return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH;
}

// For the signal handlers: the lock to remove, set while a CaseLock holds it
// (one a process: isphFoam's).
char signalLockPath[4096] = "";
volatile sig_atomic_t signalLockFd = -1;
const int lockSignals[] = {SIGINT, SIGTERM, SIGHUP};
bool handlerInstalled[3] = {false, false, false};

// C linkage for sigaction, internal linkage so that the 2D and the 3D build of
// this file (src/CMakeLists.txt) each have their own.
extern "C"
{
    static void removeLockAndEnd(int signal)
    {
        const int fd = signalLockFd;
        if (fd >= 0 && sameFile(fd, signalLockPath))
            ::unlink(signalLockPath);
        // SA_RESETHAND restored the default action, and the signal is blocked
        // while this handler runs: it ends the process as soon as we return.
        ::raise(signal);
    }
}

void installHandlers(const std::filesystem::path& path, int fd)
{
    const std::string text = path.string();
    if (text.size() >= sizeof(signalLockPath))
        return; // a kill then leaves the lock, which the next run takes over
    std::memcpy(signalLockPath, text.c_str(), text.size() + 1);
    signalLockFd = fd;
    for (int i = 0; i < 3; ++i)
    {
        // A signal the run was started to ignore (nohup ignores SIGHUP) stays
        // ignored: catching it would end a run that is meant to survive it.
        struct sigaction current = {};
        if (::sigaction(lockSignals[i], nullptr, &current) != 0 || current.sa_handler != SIG_DFL)
            continue;
        struct sigaction action = {};
        action.sa_handler = removeLockAndEnd;
        sigemptyset(&action.sa_mask);
        action.sa_flags = SA_RESETHAND;
        handlerInstalled[i] = ::sigaction(lockSignals[i], &action, nullptr) == 0;
    }
}

void removeHandlers()
{
    for (int i = 0; i < 3; ++i)
    {
        if (handlerInstalled[i])
            ::signal(lockSignals[i], SIG_DFL);
        handlerInstalled[i] = false;
    }
    signalLockFd = -1;
    signalLockPath[0] = '\0';
}

} // namespace

CaseLock::CaseLock(const std::filesystem::path& caseDir, std::ostream& log)
    : path_(caseDir / fileName)
{
    const std::string host = hostName();
    const long self = static_cast<long>(::getpid());
    const std::string lock = "'" + path_.string() + "'";
    const std::string removeIt = "if no isphFoam runs on case '" + caseDir.string() + "', remove " +
                                 lock + " and start again";
    // A few attempts: the run holding the lock may end and remove the file
    // between our open and our flock, and then the file we hold is no longer
    // the case's lock.
    for (int attempt = 0; attempt < 10 && fd_ < 0; ++attempt)
    {
        const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (fd < 0)
            throw FatalError("cannot create the case lock " + lock + ": " + std::strerror(errno) +
                             " (isphFoam needs to write in the case folder)");
        bool flocked = true;
        if (::flock(fd, LOCK_EX | LOCK_NB) != 0)
        {
            if (errno == EWOULDBLOCK)
            {
                const Holder h = waitForHolder(fd);
                ::close(fd);
                const std::string who =
                    h.valid ? "isphFoam process " + std::to_string(h.pid) + " on host " + h.host
                            : "another isphFoam (its process id not written)";
                throw FatalError("case '" + caseDir.string() + "' is in use: " + who +
                                 " holds its lock " + lock +
                                 ".  Two solvers in one case would write over each other's "
                                 "time directories; wait for that run to end" +
                                 (h.valid ? ", or stop it (kill " + std::to_string(h.pid) + ")"
                                          : std::string()));
            }
            flocked = false; // no flock on this file system: the process check decides
        }
        if (!sameFile(fd, path_.c_str()))
        {
            ::close(fd);
            continue;
        }
        const Holder h = readHolder(fd);
        if (h.valid && !(h.pid == self && h.host == host))
        {
            std::string refusal;
            if (h.host != host)
                refusal = "case '" + caseDir.string() + "' is locked by isphFoam process " +
                          std::to_string(h.pid) + " on host " + h.host + " (" + lock +
                          "), which cannot be checked from host " + host + ": " + removeIt;
            else if (processRuns(h.pid))
                refusal =
                    "case '" + caseDir.string() + "' is locked by process " +
                    std::to_string(h.pid) + " (" + lock + "), which runs" +
                    (flocked ? " but does not hold the lock: its id belongs to another "
                               "program now, after the isphFoam that wrote the lock was killed"
                             : "") +
                    "; " + removeIt;
            if (!refusal.empty())
            {
                ::close(fd);
                throw FatalError(refusal);
            }
            log << "--> FOAM Warning: took over the stale case lock " << lock
                << " of isphFoam process " << h.pid << " on host " << h.host
                << ", which no longer runs (killed or crashed before removing it)\n";
        }
        else if (!h.valid && !h.empty)
        {
            if (!flocked)
            {
                ::close(fd);
                throw FatalError("case lock " + lock +
                                 " exists but names no process (expected '<pid> <host>'); " +
                                 removeIt);
            }
            log << "--> FOAM Warning: took over the case lock " << lock
                << ", which names no process (expected '<pid> <host>') and is held by none\n";
        }
        const std::string text = std::to_string(self) + " " + host + "\n";
        if (::ftruncate(fd, 0) != 0 ||
            ::pwrite(fd, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size()))
        {
            const std::string cause = std::strerror(errno);
            ::unlink(path_.c_str());
            ::close(fd);
            throw FatalError("cannot write the case lock " + lock + ": " + cause);
        }
        fd_ = fd;
    }
    if (fd_ < 0)
        throw FatalError("cannot take the case lock " + lock +
                         ": it was removed and created again at every attempt (other runs "
                         "starting and ending in case '" +
                         caseDir.string() + "'?)");
    installHandlers(path_, fd_);
}

CaseLock::~CaseLock()
{
    if (fd_ < 0)
        return;
    removeHandlers();
    // Only our own file: after a ./Allclean during the run another run may
    // hold a new lock under the same name.
    if (sameFile(fd_, path_.c_str()))
        ::unlink(path_.c_str());
    ::close(fd_);
}

} // namespace isph
