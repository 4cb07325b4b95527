// The forces function object (case/Forces): the hydrostatic force of the
// exact pressure on a tank's side wall and bed, its file, the walls and
// edges it picks, and its errors for walls the case does not have; the
// edgeNames of particleSetupDict.  The sampler: WallForceSamplerTest.cpp.
#include "case/Forces.hpp"
#include "LatticeTank.hpp"
#include "TestDirectory.hpp"
#include "TwoDimensionalScene.hpp"
#include "case/FunctionObject.hpp"
#include "core/FatalError.hpp"
#include "dictionary/Dictionary.hpp"
#include "dynamics/SphModel.hpp"
#include "particles/ParticleSet.hpp"
#include "setup/ParticleGenerator.hpp"
#include "setup/ParticleSetupSpecReader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

using namespace isph;
using isph::test::wendlandModel;
namespace fs = std::filesystem;

namespace
{
// A case folder with the dictionaries the forces function object reads:
// the tank of tutorials/hydrostaticTank (water 1 x 0.5 m, walls 1 m high)
// at dx, its polyline's edges named, Wendland C2 with h = 1.5 dx.
void writeTankCase(const isph::test::TestDirectory& dir, scalar dx)
{
    dir.write("system/sphSchemes", "kernel { type wendlandC2; smoothingLengthRatio 1.5; }\n");
    dir.write("constant/physicalProperties", "rho [1 -3 0 0 0 0 0] 1000;\n");
    dir.write("constant/g", "dimensions [0 1 -2 0 0 0 0]; value (0 -9.81 0);\n");
    std::ostringstream s;
    s << "spacing " << dx << ";\n"
      << "domain { min (-0.3 -0.3 0); max (1.3 1.5 0); }\n"
      << "hydrostaticPressure yes;\n"
      << "dummyLayers auto;\n"
      << "fluid { water { type box; min (0 0 0); max (1 0.5 0); } }\n"
      << "walls\n{\n    tank\n    {\n        type polyline;\n"
      << "        points ((0 1) (0 0) (1 0) (1 1));\n"
      << "        edgeNames (leftWall bed rightWall);\n    }\n"
      << "    block { type box; min (0.4 0.7 0); max (0.6 0.8 0); }\n}\n";
    dir.write("system/particleSetupDict", s.str());
}

ParticleSet tankParticles(const fs::path& caseDir)
{
    return generateParticles(
        readParticleSetupSpec(Dictionary::readFile(caseDir / "system/particleSetupDict"),
                              Dictionary::readFile(caseDir / "system/sphSchemes"),
                              Dictionary::readFile(caseDir / "constant/physicalProperties"),
                              Dictionary::readFile(caseDir / "constant/g")));
}

// writeTankCase's particles with the exact hydrostatic pressure
// rho g (H - y) on every particle (walls and dummies too, 0 above the water).
ParticleSet hydrostaticTank(const isph::test::TestDirectory& dir, scalar dx, scalar rhoG, scalar H)
{
    writeTankCase(dir, dx);
    ParticleSet p = tankParticles(dir.path());
    for (std::size_t i = 0; i < p.size(); ++i)
        p.pressure[i] = std::max(0.0, rhoG * (H - p.position[i][1]));
    return p;
}

Dictionary controlDict(const std::string& functions)
{
    return Dictionary::readString("FoamFile { object controlDict; }\n" + functions,
                                  "system/controlDict");
}

std::string forcesEntry(const std::string& name, const std::string& walls)
{
    return "    " + name + "\n    {\n        type forces;\n        walls " + walls + ";\n    }\n";
}

std::vector<std::unique_ptr<FunctionObject>> forces(const std::string& entries,
                                                    const FunctionObjectContext& c)
{
    return readFunctionObjects(controlDict("functions\n{\n" + entries + "}\n"), c);
}

// The rows of postProcessing/<name>/<start>/force.dat: time then the columns.
std::vector<std::vector<double>> forceRows(const fs::path& caseDir, const std::string& name,
                                           const std::string& start = "0")
{
    std::ifstream in(caseDir / "postProcessing" / name / start / "force.dat");
    std::vector<std::vector<double>> rows;
    std::string line;
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#')
            continue;
        std::istringstream s(line);
        std::vector<double> row;
        double x = 0;
        while (s >> x)
            row.push_back(x);
        rows.push_back(row);
    }
    return rows;
}

std::string readText(const fs::path& f)
{
    std::ifstream in(f);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
} // namespace

// The lattice's factor on the symmetric pair sum of a pressure on a flat
// wall: a uniform P0 on a lattice of fluid in front of a lattice of wall
// particles gives the wall  kappa P0  per unit length, with
//   kappa = -(dx^2 sum_b y_b dW/dy(r_b)) / (dx^2 sum_b W(r_b))^2
// over a full lattice (the continuum's -integral y dW/dy = integral W = 1;
// the mass m = rho0 / sum_b W makes the density sum exact, and enters
// squared).  0.9872 for Wendland C2 with h = 1.5 dx.
scalar latticeWallFactor(const SmoothingKernel& kernel, scalar dx)
{
    scalar sumW = 0, sumYdW = 0;
    const int n = static_cast<int>(std::ceil(kernel.radius() / dx)) + 1;
    for (int i = -n; i <= n; ++i)
        for (int j = -n; j <= n; ++j)
        {
            const scalar r = std::hypot(i * dx, j * dx);
            sumW += kernel.W(r) * dx * dx;
            if (r > 0)
                sumYdW += kernel.dWdr(r) * (j * dx) * (j * dx) / r * dx * dx;
        }
    return -sumYdW / (sumW * sumW);
}

// The exact hydrostatic pressure p = rho g (H - y) on every particle of the
// hydrostaticTank tutorial's tank (walls and dummies too, 0 above the water;
// no solver run): the force on the right wall is kappa rho g H^2 / 2 per
// unit width, the left wall's its opposite, the bed's the water's weight
// times kappa, with the square patches behind the corners split between
// the walls by their normals.  Bound 0.1% of the force (measured 0.03% on
// the side walls, where the dry wall above the water has p = 0 and not the
// line's negative value; 0.000% on the bed).  With the patches split along
// the corners' bisectors instead, the side walls came out 0.3% and 2.0% low.
// The tank's
// force is the sum of its edges', and the block above the water feels
// nothing.
TEST(Forces, ExactHydrostaticPressureGivesRhoGHSquaredOverTwoOnTheSideWall)
{
    ISPH_TWO_DIMENSIONAL_SCENE("particleSetup's tank");
    isph::test::TestDirectory dir;
    const scalar dx = 0.02, rho = 1000, g = 9.81, H = 0.5;
    ParticleSet p = hydrostaticTank(dir, dx, rho * g, H);
    const SphModel m = wendlandModel(dx);
    const FunctionObjectContext c{dir.path(), m, p, 0, "0", {}, {}};
    auto f = forces(forcesEntry("right", "(rightWall)") + forcesEntry("left", "(leftWall)") +
                        forcesEntry("bed", "(bed)") + forcesEntry("tank", "(tank)") +
                        forcesEntry("all", "(leftWall 0 1)"),
                    c);
    ASSERT_EQ(f.size(), 5u);
    for (auto& fo : f)
        fo->execute(0, p);
    const auto right = forceRows(dir.path(), "right"), left = forceRows(dir.path(), "left"),
               bed = forceRows(dir.path(), "bed"), tank = forceRows(dir.path(), "tank"),
               all = forceRows(dir.path(), "all");
    ASSERT_EQ(right.size(), 1u);
    ASSERT_EQ(right[0].size(), 1u + 3 * dim); // time, total, pressure, viscous
    const double kappa = latticeWallFactor(m.kernel, dx);
    EXPECT_NEAR(kappa, 0.9872, 1e-4);
    const double exact = kappa * rho * g * H * H / 2;
    EXPECT_NEAR(right[0][1] / exact, 1.0, 0.001) << "right wall: " << right[0][1] << " N/m";
    EXPECT_NEAR(left[0][1] / exact, -1.0, 0.001) << "left wall: " << left[0][1] << " N/m";
    EXPECT_NEAR(right[0][2] / exact, 0, 0.001); // a vertical wall: no vertical pressure force
    // The water's weight rho g H per metre of bed.
    EXPECT_NEAR(bed[0][2] / -(kappa * rho * g * H * 1.0), 1.0, 0.001) << bed[0][2];
    EXPECT_NEAR(bed[0][1] / exact, 0, 0.001);
    for (int col = 1; col <= 2 * dim; ++col)
    {
        EXPECT_NEAR(tank[0][col], right[0][col] + left[0][col] + bed[0][col], 1e-7 * rho * g * H);
        // The block above the water feels nothing; wall 0 is the tank.
        EXPECT_NEAR(all[0][col], tank[0][col], 1e-7 * rho * g * H);
    }
    EXPECT_EQ(tank[0][1 + 2 * dim], 0); // at rest: no viscous force
    const std::string header = readText(dir.path() / "postProcessing/right/0/force.dat");
    EXPECT_EQ(header.rfind("# Force\n# Walls : (rightWall), ", 0), 0u) << header;
    EXPECT_NE(header.find("Time         total_x         total_y      pressure_x      pressure_y"
                          "       viscous_x       viscous_y"),
              std::string::npos)
        << header;
}

// The lattice's kernel sum S0 = dx^2 sum_b W(r_b) over a full lattice
// (1.0051 for Wendland C2 with h = 1.5 dx): the particle's volume m / rho0
// is dx^2 / S0, the mass making the density sum exact.
scalar latticeKernelSum(const SmoothingKernel& kernel, scalar dx)
{
    scalar sumW = 0;
    const int n = static_cast<int>(std::ceil(kernel.radius() / dx)) + 1;
    for (int i = -n; i <= n; ++i)
        for (int j = -n; j <= n; ++j)
            sumW += kernel.W(std::hypot(i * dx, j * dx)) * dx * dx;
    return sumW;
}

// The same exact hydrostatic field with the scheme's gradient corrected on
// every fluid particle (surfacePressureGradient corrected, particles all):
// the pairs take the corrected particle's L_a, which removes the symmetric
// pairs' lattice factor kappa = 0.987, and what is left is the particle's
// volume dx^2 / S0: the side wall reads rho g H^2 / 2 / S0 (0.9949 of it),
// as the corrected particle's m grad(P) / rho0 sums over the water to the
// field's integral times its volume per dx^2.  Bound 0.1 % (measured 0.9955
// of rho g H^2 / 2 at dx = 0.02, 0.9950 at 0.01 and 0.9949 at 0.005: the
// cut supports of the top rows add about 0.05 % at this spacing).  With the
// corrected gradient on the surface particles only (impactPressure's),
// only the top row's pairs change: within 0.1 % of the symmetric pairs.
TEST(Forces, CorrectedGradientPairsReadTheHydrostaticForceWithoutTheLatticeFactor)
{
    ISPH_TWO_DIMENSIONAL_SCENE("particleSetup's tank");
    isph::test::TestDirectory dir;
    const scalar dx = 0.02, rho = 1000, g = 9.81, H = 0.5;
    ParticleSet p = hydrostaticTank(dir, dx, rho * g, H);
    // The top row is the free surface (the solver's P = 0 there is not this
    // field's rho g dx / 2, which is the point here).
    for (std::size_t i = 0; i < p.size(); ++i)
        p.freeSurface[i] = isFluid(p.type[i]) && p.position[i][1] > H - dx;
    // The wall particles above the water are dry.
    for (std::size_t i = 0; i < p.size(); ++i)
        if (!isFluid(p.type[i]) && p.position[i][1] > H)
            p.freeSurface[i] = 1;
    const SphModel m = wendlandModel(dx);
    const double exact = rho * g * H * H / 2;
    const double kappa = latticeWallFactor(m.kernel, dx);
    std::map<CorrectedGradient, double> force;
    for (const CorrectedGradient which :
         {CorrectedGradient::none, CorrectedGradient::surfaceParticles, CorrectedGradient::all})
    {
        FunctionObjectContext c{dir.path(), m, p, 0, "0", {}, {}};
        c.correctedGradient = which;
        const std::string name = "right" + std::to_string(static_cast<int>(which));
        auto f = forces(forcesEntry(name, "(rightWall)"), c);
        ASSERT_EQ(f.size(), 1u);
        f[0]->execute(0, p);
        force[which] = forceRows(dir.path(), name)[0][1];
    }
    const double S0 = latticeKernelSum(m.kernel, dx);
    EXPECT_NEAR(S0, 1.0051, 1e-4);
    EXPECT_NEAR(force[CorrectedGradient::none] / (kappa * exact), 1.0, 0.001);
    EXPECT_NEAR(force[CorrectedGradient::surfaceParticles] / force[CorrectedGradient::none], 1.0,
                0.001)
        << force[CorrectedGradient::surfaceParticles] / exact;
    EXPECT_NEAR(force[CorrectedGradient::all] / (exact / S0), 1.0, 0.001)
        << force[CorrectedGradient::all] / exact;
}

// One row per execute(); a run started again from a time keeps the rows
// before it; a restart from a written time has a file of its own.
TEST(Forces, WritesARowEveryStepAndRestartsAsTheProbesDo)
{
    ISPH_TWO_DIMENSIONAL_SCENE("particleSetup's tank");
    isph::test::TestDirectory dir;
    writeTankCase(dir, 0.04);
    const ParticleSet p = tankParticles(dir.path());
    const SphModel m = wendlandModel(0.04);
    const std::string entry = forcesEntry("wallForces", "(rightWall)");
    {
        auto f = forces(entry, {dir.path(), m, p, 0, "0", {}, {}});
        for (double t : {0.0, 0.1, 0.2, 0.3})
            f[0]->execute(t, p);
    }
    {
        auto f = forces(entry, {dir.path(), m, p, 0.2, "0", {}, {}});
        f[0]->execute(0.2, p);
        f[0]->execute(0.25, p);
    }
    const auto rows = forceRows(dir.path(), "wallForces");
    ASSERT_EQ(rows.size(), 4u);
    EXPECT_EQ(rows[3][0], 0.25);
    {
        auto f = forces(entry, {dir.path(), m, p, 0.25, "0.25", {}, {}});
        f[0]->execute(0.25, p);
    }
    EXPECT_EQ(forceRows(dir.path(), "wallForces", "0.25").size(), 1u);
}

namespace
{
std::string errorOf(const std::string& functions, const FunctionObjectContext& c)
{
    try
    {
        readFunctionObjects(controlDict(functions), c);
    }
    catch (const FatalError& e)
    {
        return e.what();
    }
    return "";
}
} // namespace

// A wall name or number the case does not have, or no walls at all: the
// line of controlDict, the function object and the case's walls with
// where they are defined.
TEST(Forces, AnUnknownWallNamesTheLineAndTheCasesWalls)
{
    ISPH_TWO_DIMENSIONAL_SCENE("particleSetup's tank");
    isph::test::TestDirectory dir;
    writeTankCase(dir, 0.04);
    const ParticleSet p = tankParticles(dir.path());
    const SphModel m = wendlandModel(0.04);
    const FunctionObjectContext c{dir.path(), m, p, 0, "0", {}, {}};
    const std::string name =
        errorOf("functions\n{\n  f\n  {\n    type forces;\n    walls (rightWall downstream);\n"
                "  }\n}\n",
                c);
    // The setup file as the case names it (here the test folder's path).
    const std::string setup = (dir.path() / "system/particleSetupDict").string();
    EXPECT_NE(name.find("system/controlDict:7: keyword 'walls' of f: unknown wall 'downstream'; "
                        "the case's walls (system/particleSetupDict): tank (0, " +
                        setup + ":8; edges leftWall bed rightWall), block (1, " + setup + ":14)"),
              std::string::npos)
        << name;
    const std::string number = errorOf("functions { f { type forces; walls (2); } }", c);
    EXPECT_NE(number.find("system/controlDict:2: keyword 'walls' of f: no wall number 2"),
              std::string::npos)
        << number;
    EXPECT_NE(number.find("block (1, " + setup + ":14)"), std::string::npos) << number;
    const std::string empty = errorOf("functions { f { type forces; walls (); } }", c);
    EXPECT_NE(empty.find("expected a list of wall names"), std::string::npos) << empty;
    const std::string patches = errorOf("functions { f { type forces; patches (bed); } }", c);
    EXPECT_NE(patches.find("patches"), std::string::npos) << patches;
    EXPECT_NE(patches.find("walls"), std::string::npos) << patches;
    const std::string type = errorOf("functions { f { type force; walls (bed); } }", c);
    EXPECT_NE(type.find("expected one of (probes forces momentumBudget)"), std::string::npos)
        << type;

    fs::remove(dir.path() / "system/particleSetupDict");
    const std::string noSetup = errorOf("functions { f { type forces; walls (bed); } }", c);
    EXPECT_NE(noSetup.find("system/controlDict:2: keyword 'walls' of f: the walls are named in "
                           "system/particleSetupDict, which this case does not have"),
              std::string::npos)
        << noSetup;
}

// edgeNames: one per edge, none used twice, none a wall's name.
TEST(Forces, EdgeNamesAreCheckedWhereTheyAreRead)
{
    const auto errorOfSetup = [](const std::string& walls)
    {
        try
        {
            readParticleSetupSpec(
                Dictionary::readString("spacing 0.1; domain { min (-1 -1 0); max (2 2 0); }\n"
                                       "fluid { w { type box; min (0 0 0); max (1 1 0); } }\n"
                                       "walls\n{\n" +
                                           walls + "}\n",
                                       "system/particleSetupDict"),
                Dictionary(), Dictionary::readString("rho 1000;", "physicalProperties"),
                Dictionary::readString("value (0 -9.81 0);", "g"));
        }
        catch (const FatalError& e)
        {
            return std::string(e.what());
        }
        return std::string();
    };
    const std::string count = errorOfSetup(
        "  tank { type polyline; points ((0 1) (0 0) (1 0)); edgeNames (left bed right); }\n");
    EXPECT_NE(count.find("system/particleSetupDict:5: keyword 'edgeNames' of wall 'tank': "
                         "expected one name for each of its 2 edges"),
              std::string::npos)
        << count;
    const std::string twice = errorOfSetup(
        "  tank { type polyline; points ((0 1) (0 0) (1 0)); edgeNames (bed bed); }\n");
    EXPECT_NE(twice.find("the name 'bed' is given to edges 0 and 1"), std::string::npos) << twice;
    const std::string clash =
        errorOfSetup("  tank { type polyline; points ((0 1) (0 0) (1 0)); edgeNames (a b); }\n"
                     "  b { type box; min (0.4 0.4 0); max (0.6 0.6 0); }\n");
    EXPECT_NE(clash.find("system/particleSetupDict:6: wall 'b': the name 'b' is already "
                         "system/particleSetupDict:5: edge 1 of wall 'tank'"),
              std::string::npos)
        << clash;
    EXPECT_EQ(errorOfSetup("  tank { type polyline; points ((0 1) (0 0) (1 0)); "
                           "edgeNames (side bed); }\n"),
              "");
}

// In any dimension (in 3D the walls of particleSetupDict's (x, y) section
// extruded in z): the lattice block against a left wall and on a floor,
// named as one polyline with two edges, at the exact hydrostatic pressure.
// The two edges' forces add up to the wall's (to the file's 8 digits), the
// corner patch shared by their normals, and each edge's normal force is
// that of the half-space behind its line.  Along the floor the pairs near
// the corner leave a force of the order of rho g (2h)^2 per unit width
// (the floor's share of the corner, the patch's horizontal part having gone
// to the side wall), whatever the depth: measured 34 N/m against the side
// wall's 496 N/m and a bound of 141 N/m in 2D (8 rows of water), 5.3 N
// against 80 N and 23 N in 3D.  The side wall's vertical force is 0.
TEST(Forces, PicksWallsAndEdgesInAnyDimension)
{
    isph::test::TestDirectory dir;
    const scalar dx = 0.04, rho = 1000, g = 9.81;
    const std::array<int, 3> n{10, 8, 4};
    const scalar H = n[1] * dx, W = (n[0] + 3) * dx;
    std::ostringstream setup;
    setup << "spacing " << dx << ";\ndomain { min (-1 -1 0); max (2 2 0); }\n"
          << "fluid { water { type box; min (0 0 0); max (" << n[0] * dx << " " << H << " 0); } }\n"
          << "walls { tank { type polyline; points ((0 " << H << ") (0 0) (" << W
          << " 0)); edgeNames (side floor); } }\n";
    dir.write("system/particleSetupDict", setup.str());
    dir.write("system/sphSchemes", "kernel { type wendlandC2; smoothingLengthRatio 1.5; }\n");
    dir.write("constant/physicalProperties", "rho 1000;\n");
    dir.write("constant/g", "value (0 -9.81 0);\n");
    const SphModel m = wendlandModel(dx);
    ParticleSet p = isph::test::tankBlock(dx, n, 3, m);
    for (std::size_t i = 0; i < p.size(); ++i)
        p.pressure[i] = std::max(0.0, rho * g * (H - p.position[i][1]));
    const FunctionObjectContext c{dir.path(), m, p, 0, "0", {}, {}};
    auto f = forces(forcesEntry("side", "(side)") + forcesEntry("floor", "(floor)") +
                        forcesEntry("tank", "(tank)") + forcesEntry("both", "(side floor)"),
                    c);
    for (auto& fo : f)
        fo->execute(0, p);
    const auto side = forceRows(dir.path(), "side")[0], floor = forceRows(dir.path(), "floor")[0],
               tank = forceRows(dir.path(), "tank")[0], both = forceRows(dir.path(), "both")[0];
    ASSERT_EQ(side.size(), 1u + 3 * dim);
    for (int col = 1; col <= dim; ++col)
    {
        EXPECT_NEAR(tank[col], side[col] + floor[col], 1e-7 * std::abs(floor[2]));
        EXPECT_EQ(both[col], tank[col]);
    }
    EXPECT_LT(side[1], 0);
    EXPECT_LT(floor[2], 0);
    // The tangential parts: a pressure that varies along a wall within the
    // kernel's support gives the pair sum a tangential part, of the order of
    // rho g (2h)^2 per unit width whatever the depth (near the corner and
    // the surface); the normal parts grow as rho g H^2.
    const double width = dim == 2 ? 1.0 : n[2] * dx;
    const double tangentialScale = rho * g * std::pow(m.kernel.radius(), 2) * width;
    EXPECT_LT(std::abs(side[2]), tangentialScale) << side[2] << " against " << side[1];
    EXPECT_LT(std::abs(floor[1]), tangentialScale) << floor[1] << " against " << floor[2];
}
