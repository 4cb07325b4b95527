// The forces function object in whole runs of the hydrostatic tank
// (tutorials/hydrostaticTank, its controlDict's rightWallForce): still water
// H = 0.5 m deep pushes on the right wall with rho g H^2 / 2 = 1226.25 N per
// metre of width.  Measured: the mean of force.dat's total_x over
// 0.5 <= t <= 1 s (every step; the first steps' transient left out).
// Bound: 1% of rho g H^2 / 2, the issue's target (#23, Targets: "Forces: on
// the hydrostatic tank's side wall, the force within 1 % of rho g H^2 / 2 per
// unit width").  And bad input: a wall the case does not have stops
// isphFoam with the line and the case's walls.
#include "CaseRunner.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace isph;
using isph::test::ScratchCase;

namespace
{
const double rho = 1000, g = 9.81, H = 0.5;

// The mean of column `column` of postProcessing/<name>/0/force.dat over the
// rows from..to in time.
double meanForce(const ScratchCase& c, const std::string& name, int column, double from, double to)
{
    std::ifstream in(c.dir() / "postProcessing" / name / "0/force.dat");
    std::string line;
    double sum = 0;
    int rows = 0;
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#')
            continue;
        std::istringstream s(line);
        std::vector<double> row;
        double x = 0;
        while (s >> x)
            row.push_back(x);
        if (row.size() > static_cast<std::size_t>(column) && row[0] >= from && row[0] <= to)
        {
            sum += row[column];
            ++rows;
        }
    }
    EXPECT_GT(rows, 100) << "too few rows in force.dat";
    return rows ? sum / rows : 0;
}

double rightWallForce(const ScratchCase& c)
{
    EXPECT_EQ(c.run("particleSetup"), 0) << c.log("particleSetup");
    EXPECT_EQ(c.run("isphFoam"), 0) << c.log("isphFoam");
    return meanForce(c, "rightWallForce", 1, 0.5, 1.0);
}
} // namespace

// The tutorial as it stands (the stillWater preset): measured 0.9569
// rho g H^2 / 2 (docs/stillWaterTank.md), 4.3% low.  The gap is the free-surface condition:
// freeSurfacePressure zero puts P = 0 on the top row of particles, which
// sits dx/2 = 0.01 m below the water's surface y = H, so the whole pressure
// field is rho g dx/2 low and the force (H - dx/2)^2 / H^2 = 0.960 of the
// exact one.  The next test moves that condition to the surface and meets
// the bound; the SPH pair sum on the lattice (kappa = 0.987 for Wendland C2,
// h = 1.5 dx: tests/unit/ForcesTest.cpp) is compensated by the solver's
// pressure gradient, steeper by about as much.  A target not met:
// validation label (tests/cases/CMakeLists.txt).
TEST(HydrostaticTankForceTarget, SideWallWithinOnePercentOfRhoGHSquaredOverTwo)
{
    ScratchCase c("hydrostaticTank", "HydrostaticTankForceTarget");
    const double exact = rho * g * H * H / 2;
    const double force = rightWallForce(c);
    EXPECT_NEAR(force / exact, 1.0, 0.01) << "right wall " << force << " N/m";
}

// The same tank with the surface particles' pressure that of the water
// above them (freeSurfacePressure hydrostaticOffset, depth 0.5 dx: the
// surface half a spacing above the top row): measured 1.0010 rho g H^2 / 2.
TEST(HydrostaticTankForce, SideWallWithinOnePercentWithTheSurfacePressureAtTheSurface)
{
    ScratchCase c("hydrostaticTank", "HydrostaticTankForce");
    std::ofstream(c.dir() / "system/sphSchemes", std::ios::app)
        << "\nfreeSurfacePressure { type hydrostaticOffset; depth 0.5; }\n";
    const double exact = rho * g * H * H / 2;
    const double force = rightWallForce(c);
    EXPECT_NEAR(force / exact, 1.0, 0.01) << "right wall " << force << " N/m";
}

// The offset with the corrected gradient on every fluid particle
// (surfacePressureGradient corrected, particles all), which holds the tank
// still (docs/stillWaterTank.md): the pressure field is then the exact
// hydrostatic one, the symmetric pairs would read kappa = 0.987 of its
// force, and the forces function object takes each corrected particle's
// pairs with its L_a (postProcessing/WallForces.hpp): measured 0.9916 of
// rho g H^2 / 2 (0.9847 with the symmetric pairs; the lattice's volume
// dx^2 / S0 leaves 0.995, tests/unit/ForcesTest.cpp).
TEST(HydrostaticTankForce, SideWallWithinOnePercentWithTheCorrectedGradientEverywhere)
{
    ScratchCase c("hydrostaticTank", "HydrostaticTankForceCorrected");
    std::ofstream(c.dir() / "system/sphSchemes", std::ios::app)
        << "\nfreeSurfacePressure { type hydrostaticOffset; depth 0.5; }\n"
           "surfacePressureGradient { type corrected; particles all; }\n";
    const double exact = rho * g * H * H / 2;
    const double force = rightWallForce(c);
    EXPECT_NEAR(force / exact, 1.0, 0.01) << "right wall " << force << " N/m";
}

// forces on a wall the case does not have: isphFoam stops before the first
// step, non-zero, with the controlDict line, the name and the case's walls.
TEST(WallForceBadInput, AnUnknownWallStopsTheRunWithTheCasesWalls)
{
    ScratchCase c("hydrostaticTank", "WallForceBadInput");
    c.set("system/controlDict", "walls", "(sideWall)");
    ASSERT_EQ(c.run("particleSetup"), 0) << c.log("particleSetup");
    EXPECT_NE(c.run("isphFoam"), 0);
    const std::string log = c.log("isphFoam");
    EXPECT_NE(log.find("system/controlDict:48: "), std::string::npos) << log;
    EXPECT_NE(log.find("keyword 'walls' of rightWallForce: unknown wall 'sideWall'; the case's "
                       "walls (system/particleSetupDict): tank (0, "),
              std::string::npos)
        << log;
    EXPECT_NE(log.find("edges leftWall bed rightWall)"), std::string::npos) << log;
    EXPECT_EQ(log.find("Starting time loop"), std::string::npos) << log;
}
