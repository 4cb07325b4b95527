#pragma once
// One empty folder per fuzzer process: $TMPDIR/isph-fuzz-<pid> (or under
// /tmp).  libFuzzer ends its processes without running atexit handlers, so a
// folder cannot remove itself; instead each new one removes those of the
// processes that are gone.
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <unistd.h>

namespace isph::fuzz
{

inline const std::filesystem::path& temporaryFolder()
{
    namespace fs = std::filesystem;
    static const fs::path folder = []
    {
        const char* tmp = std::getenv("TMPDIR");
        const fs::path root(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp");
        const std::string prefix = "isph-fuzz-";
        std::error_code ec;
        for (const fs::directory_entry& e : fs::directory_iterator(root, ec))
        {
            const std::string name = e.path().filename().string();
            if (name.rfind(prefix, 0) != 0 || name.size() == prefix.size() ||
                name.find_first_not_of("0123456789", prefix.size()) != std::string::npos)
            {
                continue;
            }
            const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
            if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)
            {
                fs::remove_all(e.path(), ec);
            }
        }
        const fs::path made = root / (prefix + std::to_string(::getpid()));
        fs::remove_all(made, ec);
        fs::create_directories(made);
        return made;
    }();
    return folder;
}

} // namespace isph::fuzz
