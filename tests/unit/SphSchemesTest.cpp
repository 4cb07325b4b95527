// The scheme layer: system/sphSchemes as model sub-dictionaries chosen by
// `type` (dynamics/SphSchemes.hpp), the presets of etc/caseDicts/sphSchemes
// included with #includeEtc, and the errors for what a user gets wrong:
// an unknown type or coefficient (file:line, the valid names, the nearest),
// a preset that does not exist (the folders searched), an old flat keyword
// (where it moved).
#include "dynamics/SphSchemes.hpp"
#include "TestModel.hpp"
#include "core/FatalError.hpp"
#include "dictionary/Dictionary.hpp"
#include "dictionary/EtcDirectories.hpp"
#include "kernels/KernelModel.hpp"
#include "pressure/PressureSolver.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

using namespace isph;

namespace
{
const std::string header = "FoamFile { version 2.0; format ascii; class dictionary; "
                           "object sphSchemes; }\n";

Dictionary schemesFrom(const std::string& text)
{
    return Dictionary::readString(header + text, "system/sphSchemes");
}

// The FatalError message SphSchemes::read gives for `text`, or "" if none.
std::string errorOf(const std::string& text)
{
    try
    {
        const Dictionary d = schemesFrom(text);
        readKernelModel(d);
        SphSchemes::read(d, isph::test::latticeModel());
    }
    catch (const FatalError& e)
    {
        return e.what();
    }
    return "";
}

std::string summaryOf(const SphSchemes& s, const std::string& family)
{
    for (const auto& [f, text] : s.summary)
        if (f == family)
            return text;
    return "";
}
} // namespace

TEST(SphSchemes, AnEmptyFileIsTheReferencePapersScheme)
{
    const SphSchemes s = SphSchemes::read(schemesFrom(""), isph::test::latticeModel());
    EXPECT_EQ(summaryOf(s, "freeSurface"), "densityThreshold (densityRatio 0.99, walls density)");
    EXPECT_EQ(summaryOf(s, "pressureSource"), "densityInvariant (relaxation 1, nearSurface full)");
    EXPECT_EQ(summaryOf(s, "surfacePressureGradient"), "symmetric");
    EXPECT_EQ(summaryOf(s, "shifting"), "none");
    EXPECT_EQ(summaryOf(s, "wallCollision"), "none");
    EXPECT_EQ(s.wallShear.kind, WallShear::noSlip);
    EXPECT_DOUBLE_EQ(s.freeSurface->densityRatio(), 0.99);
    const KernelModel k = readKernelModel(schemesFrom(""));
    EXPECT_EQ(k.type, SmoothingKernel::Type::cubicSpline);
    EXPECT_DOUBLE_EQ(k.smoothingLengthRatio, 1.3);
}

TEST(SphSchemes, EachModelReadsItsOwnCoefficients)
{
    const SphSchemes s = SphSchemes::read(
        schemesFrom("freeSurface { type densityAndDivergence; positionDivergence 1.2; }\n"
                    "pressureSource { type mixed; densityWeight 0.1; }\n"
                    "shifting { type fickian; coefficient 0.02; }\n"
                    "wallCollision { type minimumDistance; }\n"
                    "wallShear { type slip; }\n"),
        isph::test::latticeModel());
    EXPECT_EQ(summaryOf(s, "freeSurface"),
              "densityAndDivergence (densityRatio 0.99, positionDivergence 1.2, gapDensityRatio 0, "
              "walls density)");
    EXPECT_EQ(summaryOf(s, "pressureSource"),
              "mixed (densityWeight 0.1, stepAveraging 0, divergenceWeight 1, wallVelocity zero, "
              "nearSurface full)");
    EXPECT_EQ(summaryOf(s, "shifting"), "fickian (coefficient 0.02, maxShift 0.2)");
    EXPECT_EQ(summaryOf(s, "wallCollision"), "minimumDistance (minDistance 0.75, direction line)");
    EXPECT_EQ(s.wallShear.kind, WallShear::slip);
    EXPECT_TRUE(s.freeSurface->keepsSparseInterior());
    const KernelModel k = readKernelModel(schemesFrom("kernel { type wendlandC2; }"));
    EXPECT_EQ(k.type, SmoothingKernel::Type::wendlandC2);
    EXPECT_DOUBLE_EQ(k.smoothingLengthRatio, 1.5); // Wendland C2's own default
    EXPECT_FALSE(k.latticeNormalisedGradient);
    const KernelModel n =
        readKernelModel(schemesFrom("kernel { type cubicSpline; gradient latticeNormalised; }"));
    EXPECT_TRUE(n.latticeNormalisedGradient);
    EXPECT_NE(n.at(0.02).gradientScale(), 1.0);
    EXPECT_EQ(readKernelModel(schemesFrom("")).at(0.02).gradientScale(), 1.0);
}

TEST(SphSchemes, AKernelGradientNotKnownNamesTheLineAndTheChoices)
{
    const std::string e = errorOf("\n\nkernel { type cubicSpline; gradient normalised; }\n");
    EXPECT_NE(e.find("system/sphSchemes:4: keyword 'gradient': expected one of (plain "
                     "latticeNormalised), found 'normalised'"),
              std::string::npos)
        << e;
}

TEST(SphSchemes, UnknownTypeNamesTheLineTheTypesAndTheNearest)
{
    const std::string e = errorOf("\nfreeSurface { type densityThreshhold; }\n");
    EXPECT_NE(e.find("system/sphSchemes:3"), std::string::npos) << e;
    EXPECT_NE(e.find("expected one of (densityThreshold densityAndDivergence)"), std::string::npos)
        << e;
    EXPECT_NE(e.find("did you mean 'densityThreshold'"), std::string::npos) << e;
}

TEST(SphSchemes, UnknownCoefficientNamesTheLineTheValidOnesAndTheNearest)
{
    const std::string e = errorOf("shifting\n{\n    type fickian;\n    coeficient 0.02;\n}\n");
    EXPECT_NE(e.find("system/sphSchemes:5"), std::string::npos) << e;
    EXPECT_NE(e.find("unknown keyword 'coeficient'"), std::string::npos) << e;
    EXPECT_NE(e.find("takes (coefficient maxShift)"), std::string::npos) << e;
    EXPECT_NE(e.find("did you mean 'coefficient'"), std::string::npos) << e;
    // A type without coefficients says so.
    const std::string none = errorOf("wallCollision { type none; minDistance 0.8; }");
    EXPECT_NE(none.find("takes no coefficients"), std::string::npos) << none;
}

TEST(SphSchemes, ModelWithoutTypeAndFamilyThatIsNoDictionaryAreErrors)
{
    const std::string noType = errorOf("wallCollision { minDistance 0.8; }");
    EXPECT_NE(noType.find("keyword 'type' missing: expected one of (none minimumDistance)"),
              std::string::npos)
        << noType;
    const std::string flat = errorOf("kernel cubicSpline;");
    EXPECT_NE(flat.find("expected a sub-dictionary kernel { type cubicSpline; ... }"),
              std::string::npos)
        << flat;
}

TEST(SphSchemes, OldFlatKeywordSaysWhereItMoved)
{
    const std::string e = errorOf("\n\nfreeSurfaceDensityRatio 0.98;\n");
    EXPECT_NE(e.find("system/sphSchemes:4: keyword 'freeSurfaceDensityRatio' has moved: write "
                     "freeSurface { type ...; densityRatio ...; }"),
              std::string::npos)
        << e;
    const std::string typo = errorOf("shiftng { type none; }");
    EXPECT_NE(typo.find("did you mean 'shifting'"), std::string::npos) << typo;
}

TEST(SphSchemes, WallWettingTestIsAWordOfTheFreeSurfaceModel)
{
    const SphSchemes s = SphSchemes::read(
        schemesFrom(
            "freeSurface { type densityThreshold; densityRatio 0.98; walls fluidFraction; }"),
        isph::test::latticeModel());
    EXPECT_EQ(summaryOf(s, "freeSurface"),
              "densityThreshold (densityRatio 0.98, walls fluidFraction)");
    const std::string e = errorOf("\nfreeSurface { type densityAndDivergence; walls wet; }\n");
    EXPECT_NE(e.find("system/sphSchemes:"), std::string::npos) << e;
    EXPECT_NE(e.find("walls"), std::string::npos) << e;
    EXPECT_NE(e.find("fluidFraction"), std::string::npos) << e;
}

TEST(SphSchemes, CoefficientOutOfRangeNamesTheRange)
{
    EXPECT_NE(errorOf("pressureSource { type densityInvariant; relaxation 0; }")
                  .find("keyword 'relaxation' of densityInvariant: expected a value in (0, 1]"),
              std::string::npos);
    EXPECT_NE(errorOf("freeSurface { type densityThreshold; densityRatio 1.2; }")
                  .find("expected a value in (0, 1), found 1.2"),
              std::string::npos);
    EXPECT_NE(errorOf("kernel { type cubicSpline; smoothingLengthRatio 9; }")
                  .find("expected h/dx in (0.5, 4)"),
              std::string::npos);
}

// The presets: each one the project ships parses, selects what its header
// says, and the paper's is the default scheme exactly.
TEST(SphSchemes, PresetsSelectWhatTheySay)
{
    const auto preset = [](const std::string& name)
    {
        return SphSchemes::read(schemesFrom("#includeEtc \"caseDicts/sphSchemes/" + name + "\"\n"),
                                isph::test::latticeModel());
    };
    const SphSchemes paper = preset("shaoGotoh2005");
    const SphSchemes defaults = SphSchemes::read(schemesFrom(""), isph::test::latticeModel());
    EXPECT_EQ(paper.summary, defaults.summary);

    const SphSchemes impact = preset("impactFlow");
    EXPECT_EQ(summaryOf(impact, "freeSurface"),
              std::string("densityAndDivergence (densityRatio 0.99, positionDivergence ") +
                  (dim == 2 ? "1.5" : "2.25") + ", gapDensityRatio 0, walls density)"); // 0.75 dim
    EXPECT_EQ(summaryOf(impact, "pressureSource"),
              "densityInvariant (relaxation 1, nearSurface compressionOnly)");
    EXPECT_EQ(summaryOf(impact, "shifting"), "fickian (coefficient 0.05, maxShift 0.2)");

    const SphSchemes still = preset("stillWater");
    EXPECT_EQ(summaryOf(still, "pressureSource"),
              "mixed (densityWeight 0.05, stepAveraging 0, divergenceWeight 1, wallVelocity zero, "
              "nearSurface "
              "compressionOnly)");
    EXPECT_EQ(summaryOf(still, "surfacePressureGradient"), "corrected (particles surface)");
    EXPECT_EQ(summaryOf(still, "freeSurface"),
              "densityThreshold (densityRatio 0.98, walls density)");
    const KernelModel k =
        readKernelModel(schemesFrom("#includeEtc \"caseDicts/sphSchemes/stillWater\"\n"));
    EXPECT_EQ(k.type, SmoothingKernel::Type::wendlandC2);

    const SphSchemes wave = preset("breakingWave");
    EXPECT_EQ(summaryOf(wave, "shifting"), "fickian (coefficient 0.05, maxShift 0.2)");
    EXPECT_EQ(summaryOf(wave, "freeSurface"),
              "densityThreshold (densityRatio 0.99, walls density)");
}

// After a preset, the same type merges keyword by keyword; another type
// replaces the preset's sub-dictionary (its coefficients mean nothing to it).
TEST(SphSchemes, EntriesAfterAPresetOverrideIt)
{
    const SphSchemes merged =
        SphSchemes::read(schemesFrom("#includeEtc \"caseDicts/sphSchemes/impactFlow\"\n"
                                     "shifting { coefficient 0.02; }\n"
                                     "pressureSource { type mixed; }\n"),
                         isph::test::latticeModel());
    EXPECT_EQ(summaryOf(merged, "shifting"), "fickian (coefficient 0.02, maxShift 0.2)");
    EXPECT_EQ(summaryOf(merged, "pressureSource"),
              "mixed (densityWeight 0.05, stepAveraging 0, divergenceWeight 1, wallVelocity zero, "
              "nearSurface full)");
}

TEST(SphSchemes, MissingPresetNamesTheFoldersSearchedAndWhatIsThere)
{
    const std::string e = errorOf("\n#includeEtc \"caseDicts/sphSchemes/impactFlw\"\n");
    EXPECT_NE(e.find("system/sphSchemes:3"), std::string::npos) << e;
    EXPECT_NE(e.find("'caseDicts/sphSchemes/impactFlw' is in none of the etc folders"),
              std::string::npos)
        << e;
    EXPECT_NE(e.find(std::string(ISPH_SOURCE_DIR) + "/etc"), std::string::npos) << e;
    EXPECT_NE(e.find("holds (breakingWave impactFlow impactPressure shaoGotoh2005 stillWater)"),
              std::string::npos)
        << e;
}

// $ISPH_PROJECT_DIR/etc comes first: a user's own tree of presets wins.
TEST(SphSchemes, IncludeEtcSearchesTheProjectDirFirst)
{
    const auto dir = std::filesystem::temp_directory_path() / "isphIncludeEtcTest";
    std::filesystem::create_directories(dir / "etc/caseDicts/sphSchemes");
    std::ofstream(dir / "etc/caseDicts/sphSchemes/impactFlow") << "shifting { type none; }\n";
    ::setenv("ISPH_PROJECT_DIR", dir.c_str(), 1);
    const auto dirs = etcDirectories();
    const SphSchemes s =
        SphSchemes::read(schemesFrom("#includeEtc \"caseDicts/sphSchemes/impactFlow\"\n"),
                         isph::test::latticeModel());
    ::unsetenv("ISPH_PROJECT_DIR");
    std::filesystem::remove_all(dir);
    ASSERT_FALSE(dirs.empty());
    EXPECT_EQ(dirs.front(), std::filesystem::weakly_canonical(dir / "etc"));
    EXPECT_EQ(summaryOf(s, "shifting"), "none");
    EXPECT_EQ(summaryOf(s, "freeSurface"), "densityThreshold (densityRatio 0.99, walls density)");
}

// The pressure solver and its preconditioner are paired in one table.
TEST(PressureSolverControls, PairingErrorsNameTheLineAndWhatTheSolverTakes)
{
    const auto p = [](const std::string& text)
    { return Dictionary::readString("p\n{\n" + text + "\n}\n", "system/sphSolution"); };
    EXPECT_EQ(readPressureSolverControls(p("solver PBiCGStab;").subDict("p")).preconditioner,
              "DILU");
    EXPECT_EQ(readPressureSolverControls(p("solver CHOLMOD;").subDict("p")).preconditioner, "none");
    try
    {
        readPressureSolverControls(p("solver EigenPCG;\npreconditioner DIC;").subDict("p"));
        FAIL() << "no error";
    }
    catch (const FatalError& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("system/sphSolution:4"), std::string::npos) << m;
        EXPECT_NE(m.find("EigenPCG takes (incompleteCholesky diagonal none)"), std::string::npos)
            << m;
    }
    try
    {
        readPressureSolverControls(p("solver PCG;\ntolerence 1e-6;").subDict("p"));
        FAIL() << "no error";
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find("did you mean 'tolerance'"), std::string::npos)
            << e.what();
    }
}

// preconditioner auto takes multigridAbove; no other preconditioner does.
TEST(PressureSolverControls, MultigridAboveGoesWithAutoOnly)
{
    const auto p = [](const std::string& text)
    { return Dictionary::readString("p\n{\n" + text + "\n}\n", "system/sphSolution"); };
    EXPECT_EQ(readPressureSolverControls(
                  p("solver PCG;\npreconditioner auto;\nmultigridAbove 5000;").subDict("p"))
                  .multigridAbove,
              5000u);
    EXPECT_EQ(readPressureSolverControls(p("solver PCG;\npreconditioner auto;").subDict("p"))
                  .multigridAbove,
              PressureSolverControls().multigridAbove);
    for (const std::string& bad : {std::string("preconditioner AMG;\nmultigridAbove 5000;"),
                                   std::string("preconditioner auto;\nmultigridAbove -1;")})
    {
        try
        {
            readPressureSolverControls(p("solver PCG;\n" + bad).subDict("p"));
            FAIL() << "no error for " << bad;
        }
        catch (const FatalError& e)
        {
            const std::string m = e.what();
            EXPECT_NE(m.find("system/sphSolution:5"), std::string::npos) << m;
            EXPECT_NE(m.find("multigridAbove"), std::string::npos) << m;
        }
    }
}
