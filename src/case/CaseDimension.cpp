#include "case/CaseDimension.hpp"

#include "case/TimeDirectories.hpp"
#include "core/FatalError.hpp"
#include "dictionary/Dictionary.hpp"
#include "io/ParticleFile.hpp"

#include <cstring>
#include <iostream>
#include <string>

namespace isph
{

int setupDictDimension(const std::filesystem::path& caseDir)
{
    const std::filesystem::path file = caseDir / "system/particleSetupDict";
    if (!std::filesystem::exists(file))
        return 2;
    const Dictionary dict = Dictionary::readFile(file);
    if (!dict.found("dimension"))
        return 2;
    const int value = dict.get<int>("dimension");
    if (value != 2 && value != 3)
        throw FatalError(dict.location("dimension") +
                         ": keyword 'dimension': expected 2 or 3, found " + std::to_string(value));
    return value;
}

int caseDimension(const std::filesystem::path& caseDir, DimensionSource source)
{
    if (source == DimensionSource::caseFiles)
    {
        // A case folder the program will reject (no times, a bad index) is
        // left to the program, which says so in its own terms.
        std::vector<TimeDirectory> times;
        try
        {
            times = listCaseTimes(caseDir);
        }
        catch (const FatalError&)
        {
        }
        for (const TimeDirectory& t : times)
        {
            if (std::filesystem::exists(t.particleFile()))
                return particleFileDimension(t.particleFile());
        }
    }
    return setupDictDimension(caseDir);
}

int runForCaseDimension(int argc, char* argv[], DimensionSource source, ProgramMain twoD,
                        ProgramMain threeD)
{
    std::filesystem::path caseDir = ".";
    for (int i = 1; i < argc; ++i)
    {
        if (std::strcmp(argv[i], "-help") == 0 || std::strcmp(argv[i], "-doc") == 0)
            return twoD(argc, argv);
        if (std::strcmp(argv[i], "-case") == 0 && i + 1 < argc)
            caseDir = argv[i + 1];
    }
    int dimension = 2;
    try
    {
        dimension = caseDimension(caseDir, source);
    }
    catch (const FatalError& e)
    {
        const std::string program = std::filesystem::path(argv[0]).filename().string();
        std::cerr << "\n--> FOAM FATAL ERROR: (" << program << ")\n" << e.what() << "\n\n";
        return 1;
    }
    return dimension == 3 ? threeD(argc, argv) : twoD(argc, argv);
}

} // namespace isph
