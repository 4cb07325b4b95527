#pragma once
// One solver per case.  Two isphFoam runs in the same case write the same
// time directories and the same series index, each over the other's, and
// leave results that belong to neither run; so isphFoam holds the lock file
// <case>/.isphFoam.lock ("<pid> <host>") while it runs.  A second run stops
// at once naming the first one's process.
//
// The file is held with flock() as well, which the kernel releases when its
// process ends however it ends, so a lock whose process is gone (kill -9, a
// crash, a power cut) is recognised and taken over: its flock is free and
// its process no longer exists (kill(pid, 0) fails with ESRCH on this host).
// The takeover rewrites the file in place under the flock, so two runs
// starting together on a stale lock cannot both take it.  A lock of another
// host, or one whose process id is in use again, is left to the user: the
// message says which file to remove.  (Where the file system has no flock,
// the process check alone decides.)
//
// The lock is removed when the object is destroyed (the run ends, also by a
// FatalError, whose unwinding destroys it) and on SIGINT, SIGTERM and SIGHUP
// (Ctrl-C, kill, a closed terminal), which then end the process as they
// would have.  kill -9 leaves the file; the next run takes it over.
#include <filesystem>
#include <iosfwd>
#include <string>

namespace isph
{

class CaseLock
{
public:
    // The lock file's name in the case folder.  It is no time directory (not
    // a number, and a file), and etc/RunFunctions' cleanCase removes it.
    static constexpr const char* fileName = ".isphFoam.lock";

    // Takes the lock of `caseDir`.  A stale lock taken over is reported on
    // `log` as an OpenFOAM warning.  FatalError when another process holds
    // it, with its process id and host, or when the file cannot be written.
    CaseLock(const std::filesystem::path& caseDir, std::ostream& log);
    ~CaseLock();
    CaseLock(const CaseLock&) = delete;
    CaseLock& operator=(const CaseLock&) = delete;

    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
    int fd_ = -1;
};

} // namespace isph
