#pragma once
// Nothing already written is lost or left half-written: every output goes to a
// temporary file beside its target and is renamed over it once complete.
#include <filesystem>
#include <string>
#include <vector>

namespace isph
{

// Writes text to file atomically (temporary file in the same folder, then rename).
void writeFileAtomically(const std::filesystem::path& file, const std::string& contents);

// A temporary name beside file, unique to this process, for writers (such as
// VTK's) that need a path rather than a string.
std::filesystem::path temporaryPathFor(const std::filesystem::path& file);

// Renames temporary onto file; throws FatalError naming both on failure.
void commitTemporary(const std::filesystem::path& temporary, const std::filesystem::path& file);

// True (and pid set) when `fileName` is a temporary of temporaryPathFor:
// "<name>.tmp.<pid>" with a non-empty name and a decimal pid.
bool isTemporaryName(const std::string& fileName, long& pid);

// Removes from `folder` (not its sub-folders) the temporaries that a writer
// killed between writing and renaming left behind: those whose process is
// gone (kill(pid, 0) fails with ESRCH) or is this process (whose writes are
// all complete when it cleans up).  A temporary of a live process is kept:
// it may be a utility writing into the case at this moment.  (The pid is
// this host's; a writer on another host sharing the case over NFS is not
// told apart.)  Returns the files removed; a missing folder has none.
std::vector<std::filesystem::path> removeStaleTemporaries(const std::filesystem::path& folder);

} // namespace isph
