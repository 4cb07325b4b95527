#pragma once
// One empty folder per fuzzer process, under $TMPDIR (or /tmp), removed when
// the process exits normally.
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace isph::fuzz
{

inline const std::filesystem::path& temporaryFolder()
{
    static const std::filesystem::path folder = [] {
        const char* tmp = std::getenv("TMPDIR");
        std::string pattern = std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") +
                              "/isph-fuzz-XXXXXX";
        std::vector<char> buffer(pattern.begin(), pattern.end());
        buffer.push_back('\0');
        if (::mkdtemp(buffer.data()) == nullptr)
        {
            throw std::runtime_error("cannot create a temporary folder from " + pattern);
        }
        std::filesystem::path made(buffer.data());
        std::atexit([] {
            std::error_code ec;
            std::filesystem::remove_all(temporaryFolder(), ec);
        });
        return made;
    }();
    return folder;
}

} // namespace isph::fuzz
