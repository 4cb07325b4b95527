#include "core/AtomicFile.hpp"

#include "core/FatalError.hpp"

#include <cctype>
#include <cerrno>
#include <csignal>
#include <fstream>
#include <limits>
#include <system_error>
#include <unistd.h>

namespace isph
{

std::filesystem::path temporaryPathFor(const std::filesystem::path& file)
{
    std::filesystem::path tmp = file;
    tmp += ".tmp." + std::to_string(::getpid());
    return tmp;
}

void commitTemporary(const std::filesystem::path& temporary, const std::filesystem::path& file)
{
    std::error_code ec;
    std::filesystem::rename(temporary, file, ec);
    if (ec)
    {
        std::filesystem::remove(temporary, ec);
        throw FatalError("cannot rename '" + temporary.string() + "' to '" + file.string() +
                         "': " + ec.message());
    }
}

bool isTemporaryName(const std::string& fileName, long& pid)
{
    const std::string marker = ".tmp.";
    const std::size_t at = fileName.rfind(marker);
    if (at == std::string::npos || at == 0)
    {
        return false;
    }
    const std::string digits = fileName.substr(at + marker.size());
    if (digits.empty() || digits.size() > 18)
    {
        return false;
    }
    for (const char c : digits)
    {
        if (!std::isdigit(static_cast<unsigned char>(c)))
        {
            return false;
        }
    }
    pid = std::stol(digits);
    return true;
}

std::vector<std::filesystem::path> removeStaleTemporaries(const std::filesystem::path& folder)
{
    std::vector<std::filesystem::path> removed;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(folder, ec))
    {
        long pid = 0;
        std::error_code entryError;
        if (!entry.is_regular_file(entryError) ||
            !isTemporaryName(entry.path().filename().string(), pid))
        {
            continue;
        }
        const bool mine = pid == static_cast<long>(::getpid());
        // A pid no process can have (a cast would wrap it into a process group) is gone.
        const bool gone = pid <= 0 || pid > std::numeric_limits<pid_t>::max() ||
                          (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH);
        if ((mine || gone) && std::filesystem::remove(entry.path(), entryError))
        {
            removed.push_back(entry.path());
        }
    }
    return removed;
}

void writeFileAtomically(const std::filesystem::path& file, const std::string& contents)
{
    if (file.has_parent_path())
    {
        std::filesystem::create_directories(file.parent_path());
    }
    const auto tmp = temporaryPathFor(file);
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out)
        {
            throw FatalError("cannot open '" + tmp.string() + "' for writing");
        }
        out << contents;
        out.flush();
        if (!out)
        {
            std::error_code ec;
            std::filesystem::remove(tmp, ec);
            throw FatalError("cannot write '" + file.string() + "' (disk full?)");
        }
    }
    commitTemporary(tmp, file);
}

} // namespace isph
