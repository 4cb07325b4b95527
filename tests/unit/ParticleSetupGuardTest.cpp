// The particle generator's guards (issue #17, a new user's first hour): the
// resource guard before anything is allocated (ParticleBudget.hpp), fluid
// regions on a wall's solid side (WallSide.hpp, clipToWalls) and the
// maxParticles keyword.
#include "core/FatalError.hpp"
#include "dictionary/Dictionary.hpp"
#include "setup/ParticleBudget.hpp"
#include "setup/ParticleGenerator.hpp"
#include "setup/ParticleSetupSpecReader.hpp"
#include "setup/WallSide.hpp"

#include <gtest/gtest.h>

#include "TestDirectory.hpp"
#include "TwoDimensionalScene.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

using namespace isph;
namespace fs = std::filesystem;

namespace
{
const fs::path tutorialsDir = fs::path(ISPH_SOURCE_DIR) / "tutorials";
const std::string setupFile = "system/particleSetupDict";

// No entries: the default kernel, h/dx = 1.3, 3 dummy layers.
Dictionary sphSchemes()
{
    return Dictionary::readString("", "system/sphSchemes");
}
Dictionary physicalProperties()
{
    return Dictionary::readString("rho [1 -3 0 0 0 0 0] 1000;", "constant/physicalProperties");
}
Dictionary gravity()
{
    return Dictionary::readString("dimensions [0 1 -2 0 0 0 0]; value (0 -9.81 0);", "constant/g");
}

ParticleSetupSpec specFromText(const std::string& text, std::ostream* warnings = nullptr)
{
    return readParticleSetupSpec(Dictionary::readString(text, setupFile), sphSchemes(),
                                 physicalProperties(), gravity(), warnings);
}

ParticleSetupSpec tutorialSpec(const std::string& name)
{
    const fs::path dir = tutorialsDir / name;
    return readParticleSetupSpec(Dictionary::readFile(dir / "system/particleSetupDict"),
                                 Dictionary::readFile(dir / "system/sphSchemes"),
                                 Dictionary::readFile(dir / "constant/physicalProperties"),
                                 Dictionary::readFile(dir / "constant/g"));
}

std::string errorOf(const std::string& text)
{
    try
    {
        generateParticles(specFromText(text));
    }
    catch (const FatalError& e)
    {
        return e.what();
    }
    return "(no error)";
}

void expectParts(const std::string& message, const std::vector<std::string>& parts)
{
    for (const std::string& part : parts)
    {
        EXPECT_NE(message.find(part), std::string::npos) << "expected '" << part << "' in:\n"
                                                         << message;
    }
}

// The dam break of tutorials/damBreak, one entry a line, so that the
// messages' line numbers are known: spacing on line 1, the regions from
// line 5 on (extraFluid, one line, first), the wall 'tank' on line 9 (10
// after an extra region), extraTop on line 11 (12).
std::string damBreak(const std::string& spacing, const std::string& extraFluid = "",
                     const std::string& extraTop = "")
{
    return "spacing " + spacing + ";\n" +                           // 1
           "domain { min (-0.5 -0.5 0); max (8.7 4 0); }\n" +       // 2
           "fluid\n{\n" +                                           // 3, 4
           extraFluid +                                             // one line a region
           "    column { type box; min (0 0 0); max (1 2 0); }\n" + //
           "}\n" +                                                  //
           "walls\n{\n" +                                           //
           "    tank { type polyline; points ((0 3) (0 0) (8.5 0)); }\n" + "}\n" + extraTop;
}

std::size_t fluidCount(const ParticleSet& p)
{
    return p.count(ParticleType::fluid);
}
} // namespace

// ------------------------------------------------------------------------
// The resource guard.

TEST(ParticleSetupGuard, TinySpacingStopsBeforeAllocating)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    // Today's code allocated without limit here; the estimate needs nothing
    // proportional to the count, so this returns at once.
    const std::string message = errorOf(damBreak("1e-9"));
    expectParts(message, {setupFile + ":1: keyword 'spacing': 1e-09 m", "about 2.0e18 particles",
                          "about 3.4e20 bytes in particleSetup", "more than maxParticles 20000000",
                          "the default", "raise maxParticles or coarsen the spacing"});
}

TEST(ParticleSetupGuard, TinySpacingStopsBeforeTheSolitaryWaveChecks)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    // checkSolitaryWave searches for the beach toe a quarter spacing at a
    // time: at 1e-9 m that is 1e10 steps, so the guard must come first.
    ParticleSetupSpec spec = tutorialSpec("solitaryWaveRunup");
    spec.spacing = 1e-9;
    try
    {
        generateParticles(spec);
        FAIL() << "expected FatalError";
    }
    catch (const FatalError& e)
    {
        expectParts(e.what(), {"keyword 'spacing': 1e-09 m", "maxParticles"});
    }
}

TEST(ParticleSetupGuard, MaxParticlesKeywordSetsTheLimit)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    // The dam break makes 7316 particles; the estimate is 5000 + 4 x 575.
    const std::string tight = damBreak("0.02", "", "maxParticles 7000;\n");
    const std::string message = errorOf(tight);
    expectParts(message, {setupFile + ":1: keyword 'spacing': 0.02 m", "about 7300 particles",
                          "5000 fluid, 2300 wall and dummy",
                          "more than maxParticles 7000 (" + setupFile + ":11)"});

    std::ostringstream warnings;
    const ParticleSetupSpec spec =
        specFromText(damBreak("0.02", "", "maxParticles 2e4;\n"), &warnings);
    EXPECT_EQ(spec.maxParticles, 20000);
    EXPECT_EQ(warnings.str(), "") << "maxParticles is a known keyword";
    EXPECT_EQ(generateParticles(spec).size(), 7316u);
}

TEST(ParticleSetupGuard, MaxParticlesMustBeAWholeNumber)
{
    for (const std::string value : {"0", "-5", "1.5", "lots"})
    {
        try
        {
            specFromText(damBreak("0.02", "", "maxParticles " + value + ";\n"));
            ADD_FAILURE() << "expected FatalError for maxParticles " << value;
        }
        catch (const FatalError& e)
        {
            expectParts(e.what(), {setupFile + ":11: keyword 'maxParticles'", "whole number",
                                   "found '" + value + "'"});
        }
    }
}

TEST(ParticleSetupGuard, EstimateIsCloseToTheTutorialCounts)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    for (const std::string name : {"damBreak", "hydrostaticTank", "solitaryWaveRunup"})
    {
        const ParticleSetupSpec spec = tutorialSpec(name);
        const ParticleSet particles = generateParticles(spec);
        const ParticleEstimate estimate = estimateParticles(spec);
        EXPECT_NEAR(estimate.fluid / fluidCount(particles), 1.0, 0.01) << name;
        EXPECT_NEAR(estimate.total() / particles.size(), 1.0, 0.02) << name;
    }
}

TEST(ParticleSetupGuard, LongThinSlantedRegionIsLimitedByItsBoundingBox)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    // Area 0.1 m^2 (250 particles) but (500 + 3) x (501 + 3) lattice points
    // to visit (a spacing of margin each way).
    const std::string message =
        errorOf("spacing 0.02;\nmaxParticles 1000;\ndomain { min (-1 -1 0); max (11 11 0); }\n"
                "fluid { sliver { type polygon; points ((0 0) (10 10) (10 10.02)); } }\n");
    expectParts(message, {setupFile + ":4: fluid region 'sliver'", "bounding box",
                          "about 253512 lattice points", "more than 4 x maxParticles 1000"});
}

TEST(ParticleSetupGuard, DomainFarFromTheOriginIsAnError)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    // 1e10 m from the origin at dx = 1e-6 m the lattice points (i + 1/2) dx
    // are no longer distinct doubles.
    const std::string message =
        errorOf("spacing 1e-6;\ndomain { min (1e10 0 0); max (10000000000.0001 1e-4 0); }\n"
                "fluid { patch { type box; min (1e10 0 0); max (10000000000.0001 1e-4 0); } }\n");
    expectParts(message, {setupFile + ":1: keyword 'spacing'", "1.0e16 spacings from the origin",
                          setupFile + ":2"});
}

// ------------------------------------------------------------------------
// Fluid regions on a wall's solid side.

TEST(ParticleSetupGuard, FluidBehindAWallIsAnError)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    // The box of issue #17: 8 x 20 lattice points behind the left wall,
    // which today's code made into 160 fluid particles.
    const std::string behindLeft =
        "    spill { type box; min (-0.375 0.5 0); max (-0.225 0.9 0); }\n";
    expectParts(errorOf(damBreak("0.02", behindLeft)),
                {setupFile + ":5: fluid region 'spill'", "160 of its 160 lattice points",
                 "solid side of wall 'tank' (" + setupFile + ":10)", "behind its line",
                 "fluidSide left", "clipToWalls yes;"});
    // Under the bed, and off the corner in the solid's wedge.
    expectParts(
        errorOf(damBreak("0.02", "    under { type box; min (2 -0.4 0); max (3 -0.2 0); }\n")),
        {"fluid region 'under'", "wall 'tank'", "500 of its 500"});
    expectParts(errorOf(damBreak(
                    "0.02", "    corner { type box; min (-0.4 -0.4 0); max (-0.2 -0.2 0); }\n")),
                {"fluid region 'corner'", "wall 'tank'", "100 of its 100"});
    // Above the wall's open top end there is no solid: a drop falling in.
    const ParticleSet drop = generateParticles(specFromText(
        damBreak("0.02", "    drop { type box; min (-0.3 3.1 0); max (-0.1 3.3 0); }\n")));
    EXPECT_EQ(fluidCount(drop), 5000u + 100u);
}

TEST(ParticleSetupGuard, RegionsDrawnUpToOrAHairPastTheWallPass)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    // The left wall moved to x = 0.013: the column's first lattice column,
    // x = 0.01, is 0.15 dx behind its line, which is not an error (it is
    // within 0.99 dx of the wall layer and dropped as before) ...
    const auto shiftedWall = [](const std::string& x)
    {
        return "spacing 0.02;\ndomain { min (-0.5 -0.5 0); max (8.7 4 0); }\n"
               "fluid { column { type box; min (0 0 0); max (1 2 0); } }\n"
               "walls { tank { type polyline; points ((" +
               x + " 3) (" + x + " 0) (8.5 0)); } }\n";
    };
    EXPECT_EQ(fluidCount(generateParticles(specFromText(shiftedWall("0.013")))), 4900u);
    // ... but 0.3 dx behind it is (0.25 dx the limit).
    expectParts(errorOf(shiftedWall("0.016")), {"fluid region 'column'", "100 of its 5000"});
    // The tutorials, the solitary wave's bed-fitted lattice over its beach
    // among them, make the particles they made before the check.
    EXPECT_EQ(generateParticles(tutorialSpec("damBreak")).size(), 7316u);
    EXPECT_EQ(generateParticles(tutorialSpec("hydrostaticTank")).size(), 1882u);
    const ParticleSet wave = generateParticles(tutorialSpec("solitaryWaveRunup"));
    EXPECT_EQ(fluidCount(wave), 9311u);
    EXPECT_EQ(wave.size(), 13867u);
    // ... and without the bed fitting, its lattice points over the slope
    // (as near the wall line as 0.4 dx) are still in front of it.
    ParticleSetupSpec unfitted = tutorialSpec("solitaryWaveRunup");
    unfitted.bedFittedLattice = false;
    EXPECT_NO_THROW(generateParticles(unfitted));
}

TEST(ParticleSetupGuard, ClipToWallsDropsThePointsBehindAWall)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    // The column drawn 0.2 m into the left wall, clipped: the points behind
    // the wall line go (10 columns of 100) and the rest is the dam break's.
    std::ostringstream warnings;
    const ParticleSet p = generateParticles(
        specFromText("spacing 0.02;\ndomain { min (-0.5 -0.5 0); max (8.7 4 0); }\n"
                     "fluid { column { type box; min (-0.2 0 0); max (1 2 0); "
                     "clipToWalls yes; } }\n"
                     "walls { tank { type polyline; points ((0 3) (0 0) (8.5 0)); } }\n"),
        &warnings);
    EXPECT_EQ(fluidCount(p), 5000u);
    EXPECT_EQ(p.size(), 7316u);
    expectParts(warnings.str(), {"Warning", setupFile + ":3: fluid region 'column'",
                                 "clipToWalls: dropped 1000 of its 6000 lattice points",
                                 "wall 'tank' (" + setupFile + ":4)"});
}

TEST(ParticleSetupGuard, FluidInsideABlockIsAnErrorUnlessClipped)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    const std::string walls = "walls { block { type box; min (0.8 0 0); max (1.2 0.4 0); } }\n";
    const std::string domain = "spacing 0.02;\ndomain { min (-0.5 -0.5 0); max (3 3 0); }\n";
    expectParts(
        errorOf(domain + "fluid { pool { type box; min (0 0 0); max (2 1 0); } }\n" + walls),
        {setupFile + ":3: fluid region 'pool'", "400 of its 5000 lattice points",
         "wall 'block' (" + setupFile + ":4), inside the solid block", "clipToWalls"});

    std::ostringstream warnings;
    const ParticleSet p = generateParticles(
        specFromText(
            domain + "fluid { pool { type box; min (0 0 0); max (2 1 0); clipToWalls yes; } }\n" +
                walls,
            &warnings),
        &warnings);
    EXPECT_EQ(fluidCount(p), 5000u - 400u);
    expectParts(warnings.str(), {"fluid region 'pool'", "dropped 400 of its 5000", "wall 'block'",
                                 "inside the solid block"});
    EXPECT_EQ(warnings.str().find("unknown keyword"), std::string::npos) << warnings.str();
}

TEST(ParticleSetupGuard, SeveralWallsAreEachNamedWithTheirCount)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    const std::string message =
        errorOf("spacing 0.02;\ndomain { min (-0.5 -0.5 0); max (3 3 0); }\n"
                "fluid { pool { type box; min (0 0 0); max (2 1 0); } }\n"
                "walls { a { type box; min (0.2 0.2 0); max (0.4 0.4 0); }\n"
                "        b { type box; min (1.2 0.2 0); max (1.6 0.6 0); } }\n");
    expectParts(message,
                {"fluid region 'pool'", "500 of its 5000", "100 on wall 'a'", "400 on wall 'b'"});
}

TEST(ParticleSetupGuard, DepthBehindAWall)
{
    // The dam break's wall: down the left wall, along the bed; solid on the right.
    const PointChain tank = {{0, 3}, {0, 0}, {8.5, 0}};
    const auto depth = [&](double x, double y)
    { return depthBehindWall(tank, false, SolidSide::right, Point2(x, y)); };
    EXPECT_EQ(depth(0.5, 1), 0.0);            // the water's side
    EXPECT_DOUBLE_EQ(depth(-0.3, 1), 0.3);    // behind the left wall
    EXPECT_DOUBLE_EQ(depth(4, -0.2), 0.2);    // under the bed
    EXPECT_DOUBLE_EQ(depth(-0.3, -0.4), 0.5); // off the corner, in the solid's wedge
    EXPECT_EQ(depth(-0.1, 3.2), 0.0);         // past the open top end
    EXPECT_EQ(depth(9, -0.1), 0.0);           // past the open end of the bed
    EXPECT_EQ(depth(0, 1), 0.0);              // on the line
    // The same line with the fluid on its right: the sides swap.
    EXPECT_DOUBLE_EQ(depthBehindWall(tank, false, SolidSide::left, Point2(0.5, 1)), 0.5);
    EXPECT_EQ(depthBehindWall(tank, false, SolidSide::left, Point2(-0.3, 1)), 0.0);
    // A concave corner of the solid (a V-shaped roof, solid above): below
    // the vertex is water, above it solid.
    const PointChain roof = {{0, 1}, {0.5, 0}, {1, 1}};
    EXPECT_EQ(depthBehindWall(roof, false, SolidSide::left, Point2(0.5, -0.2)), 0.0);
    EXPECT_GT(depthBehindWall(roof, false, SolidSide::left, Point2(0.5, 0.2)), 0.0);
    // A block, counter-clockwise with the solid on the left: inside is behind.
    const PointChain block = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    EXPECT_DOUBLE_EQ(depthBehindWall(block, true, SolidSide::left, Point2(0.5, 0.2)), 0.2);
    EXPECT_EQ(depthBehindWall(block, true, SolidSide::left, Point2(1.5, 1.5)), 0.0);
}

// ------------------------------------------------------------------------
// The program: the dam break's input with the two slips.

namespace
{
int runProgram(const std::string& command)
{
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string readText(const fs::path& file)
{
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The case's input only (constant/ and system/), as a user copies a tutorial.
void copyInput(const fs::path& tutorial, const fs::path& to)
{
    fs::create_directories(to);
    for (const char* folder : {"constant", "system"})
    {
        fs::copy(tutorial / folder, to / folder, fs::copy_options::recursive);
    }
}

void replaceInFile(const fs::path& file, const std::string& from, const std::string& to)
{
    std::string text = readText(file);
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from << " not in " << file;
    text.replace(at, from.size(), to);
    std::ofstream(file, std::ios::trunc) << text;
}
} // namespace

TEST(ParticleSetupGuard, ProgramStopsAtOnceOnATinySpacingAndWarnsWhenClipping)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    const fs::path program = fs::path(ISPH_BIN_DIR) / "particleSetup";
    if (!fs::exists(program))
    {
        GTEST_SKIP() << program << " is not built";
    }
    isph::test::TestDirectory tmp;
    const fs::path caseDir = tmp.path() / "damBreak";
    copyInput(tutorialsDir / "damBreak", caseDir);
    const fs::path dict = caseDir / "system/particleSetupDict";
    const std::string original = readText(dict);
    const fs::path log = tmp.path() / "log";
    const std::string run =
        program.string() + " -case " + caseDir.string() + " > " + log.string() + " 2>&1";

    replaceInFile(dict, "spacing             0.02;", "spacing             1e-9;");
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(runProgram(run), 1);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
    const std::string message = readText(log);
    expectParts(message, {"FOAM FATAL ERROR", "particleSetupDict:25: keyword 'spacing': 1e-09 m",
                          "about 2.0e18 particles", "bytes", "maxParticles 20000000"});
    EXPECT_FALSE(fs::exists(caseDir / "0/particles.vtp"));

    // The column drawn into the left wall, clipped: a warning on stderr and
    // the dam break's 5000 fluid particles.
    std::ofstream(dict, std::ios::trunc) << original;
    replaceInFile(dict, "min         (0 0 0);", "min         (-0.2 0 0); clipToWalls yes;");
    ASSERT_EQ(runProgram(run), 0) << readText(log);
    expectParts(readText(log), {"--> Warning:", "fluid region 'column'",
                                "clipToWalls: dropped 1000 of its 6000 lattice points",
                                "wall 'tank'", "fluid        5000"});
}
