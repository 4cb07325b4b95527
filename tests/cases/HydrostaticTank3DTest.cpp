// The 3D hydrostatic tank (tutorials/hydrostaticTank3D): still water
// H = 0.5 m deep in an open box 0.5 m long and 0.24 m wide must stay still,
// on the hydrostatic line.  Built for 3D (caseTests3D links the library's
// 3D build), so it reads the 3D particle files itself.  Measured:
//  - max |u| over the fluid, at every written time, relative to sqrt(g H);
//  - the relative L2 error of p against rho g (H - y) over the fluid at the
//    last time: sqrt(sum (p - p_exact)^2 / sum p_exact^2);
//  - no fluid particle crosses a wall;
//  - the force on the tank's x = max face (forces, faceNames) against
//    rho g H^2 W / 2 at the start (the particles start on the hydrostatic
//    line, so this checks the function object's 3D placement).
// Bounds: issue #22's targets for the tutorial (max |u| at most 1 % of
// sqrt(g H) to t = 2 s, L2 at most 2 %), label validation; the default
// suite runs the tank at dx = 0.05 m (H/dx = 10) to t = 0.3 s: the start
// force within 1 %, max |u| within 2 % of sqrt(g H) (twice the target at
// half the tutorial's resolution, as the dam break's fast variant has its
// looser bounds; measured 0.69 %), L2 within 10 % (measured 0.52 %; 8.1 %
// before the tutorial's surface offset, when P = 0 on the rows dx/2 below
// the surface weighed more at H/dx = 10).
#include "CaseRunner.hpp"

#include "case/TimeDirectories.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace isph;
using isph::test::ScratchCase;

namespace
{
constexpr double g = 9.81, rho = 1000, H = 0.5;

struct Stillness
{
    double maxSpeed = 0;
    std::string when;
    double pressureL2 = 0; // at the last time
    double lastTime = 0;
    bool crossed = false;
};

Stillness measure(const ScratchCase& c, double length, double width)
{
    Stillness s;
    ParticleFile last;
    for (const TimeDirectory& t : listTimeDirectories(c.dir()))
    {
        last = readParticleFile(t.particleFile());
        const ParticleSet& p = last.particles;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            if (!isFluid(p.type[i]))
                continue;
            const Vector& r = p.position[i];
            if (!(r[0] > 0 && r[0] < length && r[1] > 0 && r[2] > 0 && r[2] < width))
                s.crossed = true;
            if (p.velocity[i].norm() > s.maxSpeed)
            {
                s.maxSpeed = p.velocity[i].norm();
                s.when = t.name;
            }
        }
        s.lastTime = t.value;
    }
    double error = 0, norm = 0;
    const ParticleSet& p = last.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (!isFluid(p.type[i]))
            continue;
        const double exact = rho * g * (H - p.position[i][1]);
        error += (p.pressure[i] - exact) * (p.pressure[i] - exact);
        norm += exact * exact;
    }
    s.pressureL2 = std::sqrt(error / norm);
    return s;
}

// The first row of force.dat: time, then total_x.
double startForceX(const ScratchCase& c)
{
    std::ifstream in(c.dir() / "postProcessing/rightWallForce/0/force.dat");
    std::string line;
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#')
            continue;
        std::istringstream row(line);
        double t = 0, fx = 0;
        row >> t >> fx;
        return fx;
    }
    ADD_FAILURE() << "no row in force.dat";
    return 0;
}
} // namespace

TEST(HydrostaticTank3D, CoarseTankStaysStillAndLoadsItsWall)
{
    ScratchCase c("hydrostaticTank3D", "HydrostaticTank3DCoarse");
    // dx = 0.05 m: the water 10 x 10 x 5 particles, the tank 0.25 m wide.
    c.set("system/particleSetupDict", "spacing", "0.05");
    const double width = 0.25;
    {
        const auto file = c.dir() / "system/particleSetupDict";
        std::ifstream in(file);
        std::stringstream text;
        text << in.rdbuf();
        std::string s = text.str();
        for (const char* from : {"(0.5 0.5 0.24)", "(0.5 0.7 0.24)"})
        {
            const auto at = s.find(from);
            ASSERT_NE(at, std::string::npos) << from;
            s.replace(at + std::string(from).size() - 5, 4, "0.25");
        }
        std::ofstream(file) << s;
    }
    c.set("system/controlDict", "endTime", "0.3");
    ASSERT_EQ(c.run("particleSetup"), 0) << c.log("particleSetup");
    EXPECT_NE(c.log("particleSetup").find("fluid        500"), std::string::npos)
        << c.log("particleSetup");
    ASSERT_EQ(c.run("isphFoam"), 0) << c.log("isphFoam");
    const Stillness s = measure(c, 0.5, width);
    EXPECT_NEAR(s.lastTime, 0.3, 1e-9);
    EXPECT_FALSE(s.crossed) << "a fluid particle crossed a wall";
    EXPECT_LT(s.maxSpeed / std::sqrt(g * H), 0.02) << "max |u| at t = " << s.when;
    std::cout << "coarse 3D tank: max |u| / sqrt(gH) = " << s.maxSpeed / std::sqrt(g * H)
              << " (t = " << s.when << "), L2(p) = " << s.pressureL2 << "\n";
    EXPECT_LT(s.pressureL2, 0.10);
    EXPECT_NEAR(startForceX(c) / (0.5 * rho * g * H * H * width), 1.0, 0.01);

    // A utility on the 3D case runs its 3D build: particlesToCsv writes z and Uz.
    ASSERT_EQ(c.run("particlesToCsv", "-latestTime"), 0) << c.log("particlesToCsv");
    std::ifstream csv(c.dir() / "postProcessing/particlesToCsv/0.3.csv");
    std::string header;
    std::getline(csv, header);
    EXPECT_EQ(header.rfind("id,type,x,y,z,Ux,Uy,Uz,", 0), 0u) << header;
}

TEST(HydrostaticTank3D, AForceOnAFaceTheTankDoesNotNameListsItsFaces)
{
    ScratchCase c("hydrostaticTank3D", "HydrostaticTank3DBadFace");
    c.set("system/particleSetupDict", "spacing", "0.05");
    c.set("system/controlDict", "endTime", "0.001");
    {
        const auto file = c.dir() / "system/controlDict";
        std::ifstream in(file);
        std::stringstream text;
        text << in.rdbuf();
        std::string s = text.str();
        const auto at = s.find("walls           (rightWall);");
        ASSERT_NE(at, std::string::npos);
        s.replace(at, std::string("walls           (rightWall);").size(),
                  "walls           (outlet);");
        std::ofstream(file) << s;
    }
    ASSERT_EQ(c.run("particleSetup"), 0) << c.log("particleSetup");
    EXPECT_NE(c.run("isphFoam"), 0);
    const std::string log = c.log("isphFoam");
    EXPECT_NE(log.find("unknown wall 'outlet'"), std::string::npos) << log;
    EXPECT_NE(log.find("faces bed leftWall rightWall front back"), std::string::npos) << log;
}

TEST(HydrostaticTank3DTarget, StaysStillToTwoSeconds)
{
    ScratchCase c("hydrostaticTank3D", "HydrostaticTank3D");
    ASSERT_EQ(c.run("particleSetup"), 0) << c.log("particleSetup");
    ASSERT_EQ(c.run("isphFoam"), 0) << c.log("isphFoam");
    const Stillness s = measure(c, 0.5, 0.24);
    EXPECT_NEAR(s.lastTime, 2.0, 1e-9);
    EXPECT_FALSE(s.crossed) << "a fluid particle crossed a wall";
    std::cout << "3D tank: max |u| / sqrt(gH) = " << s.maxSpeed / std::sqrt(g * H)
              << " (t = " << s.when << "), L2(p) = " << s.pressureL2 << "\n";
    EXPECT_LT(s.maxSpeed / std::sqrt(g * H), 0.01) << "max |u| at t = " << s.when;
    EXPECT_LT(s.pressureL2, 0.02);
    EXPECT_NEAR(startForceX(c) / (0.5 * rho * g * H * H * 0.24), 1.0, 0.01);
}
