// The dimension of a case (case/CaseDimension.hpp) and of a particle file
// (io/ParticleFile.hpp): how each program picks its 2D or 3D build.
#include "case/CaseDimension.hpp"
#include "core/FatalError.hpp"
#include "io/ParticleFile.hpp"

#include "TestDirectory.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using namespace isph;
namespace fs = std::filesystem;

namespace
{
std::string setupDict(const std::string& entries)
{
    return "FoamFile { version 2.0; format ascii; class dictionary; object particleSetupDict; }\n" +
           entries;
}

ParticleFile twoParticles()
{
    ParticleFile data;
    data.particles.spacing = 0.01;
    Vector r = Vector::Zero();
    data.particles.add(r, ParticleType::fluid, 0, Vector::Zero(), 0, 1000);
    r[0] = 0.01;
    data.particles.add(r, ParticleType::wall, 1, Vector::Zero(), 0, 1000);
    return data;
}

std::string readText(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The same file with its field data 'dimension' changed to `value` (an ascii
// file: the value is text after the array's header).
void rewriteDimension(const fs::path& file, int value)
{
    std::string text = readText(file);
    const auto name = text.find("Name=\"dimension\"");
    ASSERT_NE(name, std::string::npos);
    const auto open = text.find('>', name);
    const auto close = text.find('<', open);
    text.replace(open + 1, close - open - 1, "\n" + std::to_string(value) + "\n");
    std::ofstream(file, std::ios::binary) << text;
}
} // namespace

TEST(CaseDimension, SetupDictSaysItAndTwoIsTheDefault)
{
    test::TestDirectory dir;
    EXPECT_EQ(setupDictDimension(dir.path()), 2); // no dictionary
    dir.write("system/particleSetupDict", setupDict("spacing 0.1;\n"));
    EXPECT_EQ(setupDictDimension(dir.path()), 2);
    dir.write("system/particleSetupDict", setupDict("spacing 0.1;\ndimension 3;\n"));
    EXPECT_EQ(setupDictDimension(dir.path()), 3);
    EXPECT_EQ(caseDimension(dir.path(), DimensionSource::caseFiles), 3); // no particle files
}

TEST(CaseDimension, ADimensionOtherThanTwoOrThreeIsAnErrorWithItsLine)
{
    test::TestDirectory dir;
    dir.write("system/particleSetupDict", setupDict("spacing 0.1;\n\ndimension 4;\n"));
    try
    {
        setupDictDimension(dir.path());
        FAIL() << "dimension 4 accepted";
    }
    catch (const FatalError& e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("particleSetupDict:4"), std::string::npos) << what;
        EXPECT_NE(what.find("expected 2 or 3, found 4"), std::string::npos) << what;
    }
}

TEST(CaseDimension, ParticleFilesCarryTheirDimensionAndDecideForTheSolver)
{
    test::TestDirectory dir;
    // The dictionary says the other dimension: the files are what a run reads.
    dir.write("system/particleSetupDict",
              setupDict(std::string("dimension ") + (dim == 2 ? "3" : "2") + ";\n"));
    fs::create_directories(dir.path() / "0");
    writeParticleFile(dir.path() / "0/particles.vtp", twoParticles());
    EXPECT_EQ(particleFileDimension(dir.path() / "0/particles.vtp"), dim);
    EXPECT_EQ(caseDimension(dir.path(), DimensionSource::caseFiles), dim);
    EXPECT_EQ(caseDimension(dir.path(), DimensionSource::setupDict), dim == 2 ? 3 : 2);
}

TEST(CaseDimension, AFileOfTheOtherDimensionIsRefusedSayingSo)
{
    test::TestDirectory dir;
    const fs::path file = dir.path() / "particles.vtp";
    writeParticleFile(file, twoParticles(), WriteFormat::ascii);
    ASSERT_NO_THROW(readParticleFile(file));
    const int other = dim == 2 ? 3 : 2;
    rewriteDimension(file, other);
    EXPECT_EQ(particleFileDimension(file), other);
    try
    {
        readParticleFile(file);
        FAIL() << "a " << other << "D file read by the " << dim << "D build";
    }
    catch (const FatalError& e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("holds a " + std::to_string(other) + "D case"), std::string::npos)
            << what;
        EXPECT_NE(what.find("run particleSetup again"), std::string::npos) << what;
    }
    rewriteDimension(file, 5);
    EXPECT_THROW(particleFileDimension(file), FatalError);
}

TEST(CaseDimension, AFileWithoutTheFieldIsTwoDimensional)
{
    test::TestDirectory dir;
    const fs::path file = dir.path() / "particles.vtp";
    writeParticleFile(file, twoParticles(), WriteFormat::ascii);
    std::string text = readText(file);
    const auto name = text.find("<DataArray type=\"Float64\" Name=\"dimension\"");
    ASSERT_NE(name, std::string::npos);
    const auto end = text.find("</DataArray>", name) + std::string("</DataArray>").size();
    text.erase(name, end - name);
    std::ofstream(file, std::ios::binary) << text;
    EXPECT_EQ(particleFileDimension(file), 2);
}
