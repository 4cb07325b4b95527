#include "dictionary/EtcDirectories.hpp"

#include <cstdlib>

namespace isph
{

std::vector<std::filesystem::path> etcDirectories()
{
    namespace fs = std::filesystem;
    std::vector<fs::path> candidates;
    if (const char* project = std::getenv("ISPH_PROJECT_DIR"); project && *project)
        candidates.push_back(fs::path(project) / "etc");
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (!ec)
        candidates.push_back(self.parent_path().parent_path() / "etc");
#ifdef ISPH_SOURCE_ETC_DIR
    candidates.push_back(ISPH_SOURCE_ETC_DIR);
#endif
    std::vector<fs::path> dirs;
    std::vector<fs::path> seen;
    for (const fs::path& c : candidates)
    {
        if (!fs::is_directory(c, ec))
            continue;
        const fs::path canonical = fs::weakly_canonical(c, ec);
        bool repeated = false;
        for (const fs::path& s : seen)
            repeated = repeated || s == canonical;
        if (repeated)
            continue;
        seen.push_back(canonical);
        dirs.push_back(canonical);
    }
    return dirs;
}

} // namespace isph
