#include "CaseRunner.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <sys/wait.h>

namespace isph::test
{

ScratchCase::ScratchCase(const std::string& tutorial, const std::string& name)
    : dir_(std::filesystem::path(ISPH_SCRATCH_DIR) / name)
{
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_.parent_path());
    // The case's input only: a run of the tutorial in the source tree leaves
    // time directories, logs and postProcessing/ there, which are not input.
    namespace fs = std::filesystem;
    const fs::path source = fs::path(ISPH_SOURCE_DIR) / "tutorials" / tutorial;
    fs::create_directories(dir_);
    for (const fs::directory_entry& e : fs::directory_iterator(source))
    {
        const std::string name = e.path().filename().string();
        const bool input =
            e.is_directory()
                ? (name == "constant" || name == "system" || name == "plot" || name == "validation")
                : name.rfind("log.", 0) != 0 && e.path().extension() != ".series" &&
                      e.path().extension() != ".pvd";
        if (input)
            fs::copy(e.path(), dir_ / name, fs::copy_options::recursive);
    }
}

void ScratchCase::set(const std::string& file, const std::string& keyword,
                      const std::string& value) const
{
    const auto path = dir_ / file;
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    const std::regex line("(^|\n)([ \t]*" + keyword + ")[ \t]+[^;\n]*;");
    std::smatch m;
    const std::string s = text.str();
    ASSERT_TRUE(std::regex_search(s, m, line)) << file << " has no keyword " << keyword;
    const std::string replaced =
        m.prefix().str() + m[1].str() + m[2].str() + " " + value + ";" + m.suffix().str();
    std::ofstream(path) << replaced;
}

int ScratchCase::run(const std::string& program, const std::string& args,
                     const std::string& logSuffix) const
{
    const std::string command = "cd '" + dir_.string() + "' && '" + ISPH_BIN_DIR + "/" + program +
                                "' " + args + " > log." + program + logSuffix + " 2>&1";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string ScratchCase::log(const std::string& program, const std::string& logSuffix) const
{
    std::ifstream in(dir_ / ("log." + program + logSuffix));
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

ParticleFile ScratchCase::read(const std::string& timeName) const
{
    return readParticleFile(dir_ / timeName / "particles.vtp");
}

} // namespace isph::test
