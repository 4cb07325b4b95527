// The solitary-wave initial condition (src/setup/SolitaryWave.hpp): the
// surface profile, its volume, the velocity field, the hydrostatic pressure
// and the geometry checks.
#include "setup/SolitaryWave.hpp"
#include "TwoDimensionalScene.hpp"
#include "core/FatalError.hpp"
#include "dictionary/Dictionary.hpp"
#include "setup/ParticleGenerator.hpp"
#include "setup/ParticleSetupSpecReader.hpp"

#include <gtest/gtest.h>

#include <gsl/gsl_integration.h>

#include <cmath>
#include <filesystem>
#include <string>

using namespace isph;
namespace fs = std::filesystem;

namespace
{
const fs::path tutorialDir = fs::path(ISPH_SOURCE_DIR) / "tutorials/solitaryWaveRunup";

ParticleSetupSpec specFromText(const std::string& setupText)
{
    return readParticleSetupSpec(
        Dictionary::readString(setupText, "system/particleSetupDict"),
        Dictionary::readString("smoothingLengthRatio 1.3;", "system/sphSchemes"),
        Dictionary::readString("rho 1000;", "constant/physicalProperties"),
        Dictionary::readString("value (0 -9.81 0);", "constant/g"));
}

// A flat-bed tank 4 m long, d = 0.2 m, with the wave in its middle.
std::string flatTank(double crest, double height = 0.04)
{
    return "spacing 0.01;\n"
           "domain { min (-2.2 -0.3 0); max (2.2 0.4 0); }\n"
           "hydrostaticPressure yes;\n"
           "fluid { water { type box; min (-2 -0.2 0); max (2 0 0); } }\n"
           "initialCondition\n"
           "{\n"
           "    type solitaryWave;\n"
           "    depth 0.2;\n"
           "    height " +
           std::to_string(height) +
           ";\n"
           "    crest " +
           std::to_string(crest) +
           ";\n"
           "}\n"
           "walls { tank { type polyline; points ((-2 0.3) (-2 -0.2) (2 -0.2) (2 0.3)); } }\n";
}

// A flat bed from x = -5.5 to the toe at -2, then a 1:10 beach to (1, 0.1).
std::string beach(double crest)
{
    return "spacing 0.01;\n"
           "domain { min (-5.7 -0.3 0); max (1.2 0.4 0); }\n"
           "hydrostaticPressure yes;\n"
           "fluid { water { type polygon; points ((-5.5 -0.2) (-2 -0.2) (0 0) (-5.5 0)); } }\n"
           "initialCondition { type solitaryWave; depth 0.2; height 0.04;\n"
           "                   crest " +
           std::to_string(crest) +
           "; }\n"
           "walls { bed { type polyline; points ((-5.5 0.3) (-5.5 -0.2) (-2 -0.2) (1 0.1)); } }\n";
}

double etaForGsl(double x, void* p)
{
    return static_cast<const SolitaryWave*>(p)->eta(x);
}

std::string fatalMessage(const std::string& text)
{
    try
    {
        generateParticles(specFromText(text));
    }
    catch (const FatalError& e)
    {
        return e.what();
    }
    return "";
}
} // namespace

TEST(SolitaryWave, ProfileIsSechSquaredWithTheBoussinesqK)
{
    SolitaryWaveSpec s;
    s.depth = 0.21;
    s.height = 0.0588;
    s.crest = -5.0;
    const SolitaryWave w(s, 9.81);
    EXPECT_NEAR(w.k(), std::sqrt(3 * 0.0588 / (4 * std::pow(0.21, 3))), 1e-12);
    EXPECT_NEAR(w.k() * 0.21, std::sqrt(3 * 0.28 / 4), 1e-12); // k d = sqrt(3 H/(4 d))
    EXPECT_NEAR(w.celerity(), std::sqrt(9.81 * (0.21 + 0.0588)), 1e-12);
    EXPECT_DOUBLE_EQ(w.eta(-5.0), 0.0588);
    for (const double a : {0.1, 0.5, 1.3, 4.0})
    {
        const double expected = 0.0588 / std::pow(std::cosh(w.k() * a), 2);
        EXPECT_NEAR(w.eta(-5.0 + a), expected, 1e-14);
        EXPECT_NEAR(w.eta(-5.0 - a), expected, 1e-14);
    }
    // L = (2/k) arccosh(sqrt(20)): eta = H/20 half a wavelength from the crest.
    EXPECT_NEAR(w.wavelength(), 2 * std::acosh(std::sqrt(20.0)) / w.k(), 1e-12);
    EXPECT_NEAR(w.wavelength() / 0.21, 9.5068, 1e-3);
    EXPECT_NEAR(w.eta(-5.0 + 0.5 * w.wavelength()), 0.0588 / 20, 1e-12);
    EXPECT_NEAR(w.eta(-5.0 - w.halfWidthAt(0.01)), 0.01 * 0.0588, 1e-12);
    EXPECT_EQ(w.eta(1e6), 0.0); // no overflow far away
    // Slope: against a central difference.
    const double x = -4.7, e = 1e-6;
    EXPECT_NEAR(w.detadx(x), (w.eta(x + e) - w.eta(x - e)) / (2 * e), 1e-7);
    EXPECT_NEAR(w.dudx(x), (w.u(x + e) - w.u(x - e)) / (2 * e), 1e-6);
}

TEST(SolitaryWave, VolumeIsTwoHOverK)
{
    SolitaryWaveSpec s;
    s.depth = 0.21;
    s.height = 0.0588;
    s.crest = 0;
    const SolitaryWave w(s, 9.81);
    // The whole line: H/k [tanh]_-inf^inf = 2H/k = 4 sqrt(H d^3/3) (not 4H/k).
    const double exact = 2 * 0.0588 / w.k();
    EXPECT_NEAR(exact, 4 * std::sqrt(0.0588 * std::pow(0.21, 3) / 3), 1e-14);
    gsl_integration_workspace* ws = gsl_integration_workspace_alloc(200);
    gsl_function f{&etaForGsl, const_cast<SolitaryWave*>(&w)};
    double integral = 0, error = 0;
    gsl_integration_qagi(&f, 1e-12, 1e-10, 200, ws, &integral, &error);
    gsl_integration_workspace_free(ws);
    EXPECT_NEAR(integral, exact, 1e-9);
    EXPECT_NEAR(w.volume(-1e3, 1e3), exact, 1e-12);
    EXPECT_NEAR(w.volume(-0.5, 0.5), 2 * 0.0588 / w.k() * std::tanh(0.5 * w.k()), 1e-12);
}

TEST(SolitaryWave, ParticlesAboveStillWaterHoldTheWaveVolume)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    const ParticleSetupSpec spec = specFromText(flatTank(0.0));
    const ParticleSet p = generateParticles(spec);
    const SolitaryWave w(*spec.solitaryWave, 9.81);
    std::size_t above = 0, below = 0;
    double top = -1;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (!isFluid(p.type[i]))
            continue;
        const double y = p.position[i][dim - 1];
        (y > 0 ? above : below)++;
        top = std::max(top, y);
        // Every fluid particle is under the surface.
        EXPECT_LT(y, w.eta(p.position[i][0]));
    }
    const double dx = 0.01;
    // Column i gets the points (j + 1/2) dx < eta(x_i): floor(eta/dx + 1/2).
    std::size_t lattice = 0;
    for (int i = -200; i < 200; ++i)
        lattice += static_cast<std::size_t>(std::floor(w.eta((i + 0.5) * dx) / dx + 0.5));
    EXPECT_EQ(above, lattice);
    // Their volume: the wave's, less at most the tails thinner than dx/2,
    // which get no particle (rounding elsewhere evens out).
    const double volume = w.volume(-2, 2);
    const double thin = 2 * (w.volume(0, 2) - w.volume(0, w.halfWidthAt(0.5 * dx / 0.04)));
    EXPECT_LE(above * dx * dx, volume);
    EXPECT_GE(above * dx * dx, volume - thin);
    EXPECT_NEAR(above * dx * dx, volume, 0.05 * volume);
    EXPECT_GT(top, 0.04 - dx);
    // The still water: 400 x 20 lattice points, the outer columns dx/2 from
    // the side walls (one spacing from their wall particles).
    EXPECT_EQ(below, 400u * 20u);
}

TEST(SolitaryWave, VelocityIsDepthUniformUAndContinuityW)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    const ParticleSetupSpec spec = specFromText(flatTank(0.3));
    const ParticleSet p = generateParticles(spec);
    const SolitaryWave w(*spec.solitaryWave, 9.81);
    const double c = std::sqrt(9.81 * 0.24);
    double largestU = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const double x = p.position[i][0];
        const double y = p.position[i][dim - 1];
        if (!isFluid(p.type[i]))
        {
            EXPECT_EQ(p.velocity[i].norm(), 0.0);
            continue;
        }
        const double eta = w.eta(x);
        EXPECT_NEAR(p.velocity[i][0], c * eta / (0.2 + eta), 1e-12);
        EXPECT_NEAR(p.velocity[i][dim - 1], -(y + 0.2) * w.dudx(x), 1e-12);
        largestU = std::max(largestU, p.velocity[i][0]);
    }
    // Near the crest u ~ c H/(d + H).
    EXPECT_NEAR(largestU, c * 0.04 / 0.24, 0.01 * c * 0.04 / 0.24);
    // Ahead of the crest the water rises (w > 0), behind it it falls.
    const double dudxAhead = w.dudx(0.5);
    EXPECT_LT(dudxAhead, 0);
    EXPECT_GT(w.w(0.5, -0.1, -0.2, 0), 0);
    EXPECT_LT(w.w(0.1, -0.1, -0.2, 0), 0);
    EXPECT_EQ(w.w(0.5, -0.2, -0.2, 0), 0); // no flow through the bed
    // Over a slope the bed velocity follows the bed: w = u dz_b/dx there.
    EXPECT_NEAR(w.w(0.5, -0.15, -0.15, 0.1), 0.1 * w.u(0.5), 1e-15);
}

TEST(SolitaryWave, PressureIsHydrostaticUnderTheSurface)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    const ParticleSetupSpec spec = specFromText(flatTank(0.0));
    const ParticleSet p = generateParticles(spec);
    const SolitaryWave w(*spec.solitaryWave, 9.81);
    double largestWall = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const double x = p.position[i][0];
        const double y = p.position[i][dim - 1];
        if (isFluid(p.type[i]))
        {
            EXPECT_NEAR(p.pressure[i], 1000 * 9.81 * (w.eta(x) - y), 1e-9);
            EXPECT_GT(p.pressure[i], 0);
        }
        else
        {
            largestWall = std::max(largestWall, p.pressure[i]);
        }
    }
    // The bed under the crest carries the crest's column (within a spacing).
    EXPECT_NEAR(largestWall, 1000 * 9.81 * (0.24 + 0.035), 1000 * 9.81 * 0.02);
}

TEST(SolitaryWave, BeachToeByRootFinding)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    const ParticleSetupSpec spec = specFromText(beach(-3.2));
    EXPECT_NEAR(beachToe(spec), -2.0, 1e-5);
    EXPECT_NEAR(stillWaterDepth(spec, -3), 0.2, 1e-12);
    EXPECT_NEAR(stillWaterDepth(spec, -1), 0.1, 1e-12);
    EXPECT_EQ(stillWaterDepth(spec, 0.5), 0.0);
    const auto [bed, slope] = bedAt(spec, -1);
    EXPECT_NEAR(bed, -0.1, 1e-12);
    EXPECT_NEAR(slope, 0.1, 1e-9);
    EXPECT_NO_THROW(generateParticles(spec));
}

TEST(SolitaryWave, WaveOnTheBeachIsAFatalErrorNamingTheKeyword)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    // L/2 = arccosh(sqrt 20)/k = 1.1285 m for d = 0.2, H = 0.04: a crest at
    // -2.5 m is only 0.5 m from the toe, eta(toe) = 0.62 H.
    const std::string message = fatalMessage(beach(-2.5));
    EXPECT_NE(message.find("system/particleSetupDict:6"), std::string::npos) << message;
    EXPECT_NE(message.find("keyword 'crest'"), std::string::npos) << message;
    EXPECT_NE(message.find("overlaps the beach"), std::string::npos) << message;
    // Exactly L/2 from the toe is allowed (Synolakis' start).
    SolitaryWaveSpec s;
    s.depth = 0.2;
    s.height = 0.04;
    const double halfL = 0.5 * SolitaryWave(s, 9.81).wavelength();
    EXPECT_EQ(fatalMessage(beach(-2 - halfL - 1e-6)), "");
}

TEST(SolitaryWave, TailBeyondTheSeawardWallIsAFatalError)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    // The 1% half-width arccosh(10)/k = 1.546 m: a crest 1 m from the wall.
    const std::string message = fatalMessage(flatTank(-1.0));
    EXPECT_NE(message.find("system/particleSetupDict:"), std::string::npos) << message;
    EXPECT_NE(message.find("keyword 'crest'"), std::string::npos) << message;
    EXPECT_NE(message.find("1% tail"), std::string::npos) << message;
    // The landward side of a flat tank too: its end wall is no beach.
    const std::string landward = fatalMessage(flatTank(1.0));
    EXPECT_NE(landward.find("1% tail"), std::string::npos) << landward;
    EXPECT_NE(landward.find("landward end"), std::string::npos) << landward;
    // A crest over no water, and a height above the depth.
    EXPECT_NE(fatalMessage(flatTank(2.1)).find("keyword 'crest'"), std::string::npos);
    EXPECT_NE(fatalMessage(flatTank(0, 0.25)).find("keyword 'height'"), std::string::npos);
}

TEST(SolitaryWave, UnknownInitialConditionTypeIsAFatalError)
{
    std::string text = flatTank(0.0);
    text.replace(text.find("solitaryWave"), 12, "cnoidalWave");
    try
    {
        specFromText(text);
        FAIL() << "no error";
    }
    catch (const FatalError& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("unknown type 'cnoidalWave'"), std::string::npos) << m;
        EXPECT_NE(m.find("solitaryWave"), std::string::npos) << m;
    }
}

TEST(SolitaryWave, TutorialStartsHalfAWavelengthSeawardOfTheToe)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    const ParticleSetupSpec spec =
        readParticleSetupSpec(Dictionary::readFile(tutorialDir / "system/particleSetupDict"),
                              Dictionary::readFile(tutorialDir / "system/sphSchemes"),
                              Dictionary::readString("rho 1000;", "constant/physicalProperties"),
                              Dictionary::readFile(tutorialDir / "constant/g"));
    ASSERT_TRUE(spec.solitaryWave.has_value());
    const SolitaryWave w(*spec.solitaryWave, 9.81);
    const double d = 0.21;
    EXPECT_NEAR(spec.solitaryWave->height / d, 0.28, 1e-12);
    EXPECT_NEAR(beachToe(spec) / d, -19.85, 1e-4);
    EXPECT_NEAR(spec.solitaryWave->crest, -19.85 * d - 0.5 * w.wavelength(), 1e-5);
    EXPECT_NEAR(w.eta(beachToe(spec)) / spec.solitaryWave->height, 0.05, 1e-4);
    const ParticleSet p = generateParticles(spec);
    EXPECT_GT(p.count(ParticleType::fluid), 8500u);
    EXPECT_LT(p.count(ParticleType::fluid), 10500u);
}
