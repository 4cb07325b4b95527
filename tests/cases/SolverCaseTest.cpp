// isphFoam as a user runs it.  Each test states its pass criterion beside it.
#include "CaseRunner.hpp"

#include "case/TimeDirectories.hpp"
#include "neighbourhood/NeighbourList.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include <algorithm>
#include <cmath>

using namespace isph;
using isph::test::ScratchCase;

namespace
{

// The dam break at dx = 0.05 (20 x 40 = 800 fluid particles): a coarse,
// fast version of the tutorial.
ScratchCase coarseDamBreak(const std::string& name, double endTime, double writeInterval)
{
    ScratchCase c("damBreak", name);
    c.set("system/particleSetupDict", "spacing", "0.05");
    c.set("system/controlDict", "endTime", std::to_string(endTime));
    c.set("system/controlDict", "writeInterval", std::to_string(writeInterval));
    return c;
}

// Largest x of the fluid particles that have at least 3 fluid particles
// within 1.5 dx (lone spray does not lead).
double frontPosition(ParticleSet p)
{
    NeighbourList neighbours;
    neighbours.build(p, 1.5 * p.spacing);
    double front = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (!isFluid(p.type[i]))
            continue;
        const auto near = std::count_if(neighbours.begin(i), neighbours.end(i),
                                        [&](std::int32_t j) { return isFluid(p.type[j]); });
        if (near >= 3)
            front = std::max(front, p.position[i][0]);
    }
    return front;
}

bool allFinite(const ParticleFile& f)
{
    const ParticleSet& p = f.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (!p.position[i].allFinite() || !p.velocity[i].allFinite() ||
            !std::isfinite(p.pressure[i]) || !std::isfinite(p.density[i]))
            return false;
    return true;
}

} // namespace

// Runs to T = t sqrt(g/a) = 2 (t = 0.64 s) without failure; at every written
// time: no NaN, no fluid particle below the bed (y < 0) or behind the left
// wall (x < 0), fluid mass conserved (no particle lost), and the surge front
// advancing from one write to the next.
TEST(DamBreakCoarse, RunsWithoutNaNAndKeepsFluidInsideAndFrontAdvances)
{
    ScratchCase c = coarseDamBreak("DamBreakCoarse", 0.64, 0.08);
    ASSERT_EQ(c.run("particleSetup"), 0) << c.log("particleSetup");
    ASSERT_EQ(c.run("isphFoam"), 0) << c.log("isphFoam");
    EXPECT_NE(c.log("isphFoam").find("\nEnd\n"), std::string::npos);

    const auto times = listTimeDirectories(c.dir());
    ASSERT_GE(times.size(), 9u);
    EXPECT_DOUBLE_EQ(times.back().value, 0.64);
    double previousFront = 0;
    for (const TimeDirectory& t : times)
    {
        const ParticleFile f = readParticleFile(t.particleFile());
        ASSERT_TRUE(allFinite(f)) << "time " << t.name;
        EXPECT_EQ(f.particles.count(ParticleType::fluid), 800u) << "time " << t.name;
        for (std::size_t i = 0; i < f.particles.size(); ++i)
        {
            if (!isFluid(f.particles.type[i]))
                continue;
            EXPECT_GE(f.particles.position[i][1], 0.0) << "below the bed at " << t.name;
            EXPECT_GE(f.particles.position[i][0], 0.0) << "behind the wall at " << t.name;
        }
        const double front = frontPosition(f.particles);
        if (t.value > 0)
            EXPECT_GT(front, previousFront) << "front at time " << t.name;
        previousFront = front;
    }
    // By T = 2 the front of a 1 x 2 column has run out well past x = 2a
    // (Martin & Moyce: Z ~ 3.2 at T = n t sqrt(g/a) = 2.8).
    EXPECT_GT(previousFront, 2.5);
}

// A run stopped at a write time and restarted with startFrom latestTime
// reproduces the uninterrupted run: same particles, positions within 1e-9 m
// (the restart files hold the state in double precision and the time-step
// history, so the continued run is the same computation).
namespace
{
// Runs the coarse dam break to t = 0.2 in one go and in two halves (the
// second from latestTime) and returns the largest position difference at
// t = 0.2.  maxCo: the controlDict value, with any further keywords after it;
// schemes: appended to both runs' system/sphSchemes.
double restartMismatch(const std::string& name, const std::string& maxCo,
                       const std::string& schemes = "")
{
    ScratchCase whole = coarseDamBreak(name + "Whole", 0.2, 0.05);
    whole.set("system/controlDict", "maxCo", maxCo);
    std::ofstream(whole.dir() / "system/sphSchemes", std::ios::app) << schemes << "\n";
    EXPECT_EQ(whole.run("particleSetup"), 0);
    EXPECT_EQ(whole.run("isphFoam"), 0) << whole.log("isphFoam");

    ScratchCase parts = coarseDamBreak(name + "Parts", 0.1, 0.05);
    parts.set("system/controlDict", "maxCo", maxCo);
    std::ofstream(parts.dir() / "system/sphSchemes", std::ios::app) << schemes << "\n";
    EXPECT_EQ(parts.run("particleSetup"), 0);
    EXPECT_EQ(parts.run("isphFoam", "", ".1"), 0) << parts.log("isphFoam", ".1");
    parts.set("system/controlDict", "startFrom", "latestTime");
    parts.set("system/controlDict", "endTime", "0.2");
    EXPECT_EQ(parts.run("isphFoam", "", ".2"), 0) << parts.log("isphFoam", ".2");
    EXPECT_NE(parts.log("isphFoam", ".2").find("0.1/particles.vtp"), std::string::npos);

    const ParticleFile a = whole.read("0.2");
    const ParticleFile b = parts.read("0.2");
    EXPECT_EQ(a.particles.size(), b.particles.size());
    if (a.particles.size() != b.particles.size())
        return 1e300;
    std::vector<std::size_t> index(a.particles.size());
    for (std::size_t i = 0; i < b.particles.size(); ++i)
        index[static_cast<std::size_t>(b.particles.id[i])] = i;
    double worst = 0;
    for (std::size_t i = 0; i < a.particles.size(); ++i)
    {
        const std::size_t j = index[static_cast<std::size_t>(a.particles.id[i])];
        worst = std::max(worst, (a.particles.position[i] - b.particles.position[j]).norm());
    }
    return worst;
}
} // namespace

TEST(Restart, LatestTimeContinuesTheSameRun)
{
    EXPECT_LT(restartMismatch("Restart", "0.2"), 1e-9);
}

// The time step's state carried in the written field data (deltaT, the
// acceleration and, with the limit on, the density rate) makes a restart
// take the steps the uninterrupted run took.  maxDensityChange 0.005
// limits 50 of the 227 steps of this window.  (0.002 shrinks the steps so
// far that the run goes unstable and the energy guard stops it: the
// density-invariant source's 1/dt^2, docs/stability.md.)
TEST(Restart, ContinuesTheSameRunWithTheDensityChangeLimit)
{
    EXPECT_LT(restartMismatch("RestartDensityLimit", "0.2; maxDensityChange 0.005"), 1e-9);
}

// The mixed source's stepAveraging keeps a mean of the steps: it is carried
// in the written field data (pressureSourceMeanStep) like deltaT, so that a
// restart weighs the density term as the uninterrupted run did.
TEST(Restart, ContinuesTheSameRunWithStepAveraging)
{
    // The tutorial's impactPressure sets stepAveraging 10; the entry keeps
    // the test's subject explicit should the preset change.
    EXPECT_LT(restartMismatch("RestartStepAveraging", "0.03",
                              "pressureSource { type mixed; densityWeight 0.1; "
                              "nearSurface compressionOnly; stepAveraging 10; }"),
              1e-9);
}

// A pressure solve that cannot converge (maxIter 1) stops the run with exit
// code 1 and a message naming the step, the time and the particle count; the
// time directories written before are intact and nothing written is NaN.
TEST(FailedSolve, ExitsNonZeroWithDiagnosisAndKeepsEarlierTimes)
{
    ScratchCase c = coarseDamBreak("FailedSolve", 0.2, 0.05);
    c.set("system/sphSolution", "maxIter", "1");
    ASSERT_EQ(c.run("particleSetup"), 0);
    EXPECT_EQ(c.run("isphFoam"), 1);
    const std::string log = c.log("isphFoam");
    EXPECT_NE(log.find("FATAL ERROR"), std::string::npos) << log;
    EXPECT_NE(log.find("step 1, time"), std::string::npos) << log;
    EXPECT_NE(log.find("particles: the pressure solve failed"), std::string::npos) << log;
    EXPECT_NE(log.find("maxIter = 1"), std::string::npos) << log;
    for (const TimeDirectory& t : listTimeDirectories(c.dir()))
        EXPECT_TRUE(allFinite(readParticleFile(t.particleFile()))) << t.name;
    EXPECT_TRUE(std::filesystem::exists(c.dir() / "0/particles.vtp"));
}

// Bad input: the solver names the file, the line and the keyword, and exits 1.
TEST(BadInput, ControlDictErrorNamesFileLineAndKeyword)
{
    ScratchCase c = coarseDamBreak("BadInput", 0.2, 0.05);
    ASSERT_EQ(c.run("particleSetup"), 0);
    c.set("system/controlDict", "endTime", "abc");
    EXPECT_EQ(c.run("isphFoam"), 1);
    const std::string log = c.log("isphFoam");
    EXPECT_NE(log.find("system/controlDict:"), std::string::npos) << log;
    EXPECT_NE(log.find("keyword 'endTime'"), std::string::npos) << log;
}

// The energy guard: with maxEnergyGrowth set below the coarse dam break's
// own numerical energy rise (about 2e-4 of its potential energy), the run
// stops with exit 1 and the cause, the last good state is on disk and
// finite.  (At its default, 0.1, the guard stops a jittered start under the
// density-invariant source, docs/stability.md.)
TEST(EnergyGuard, StopsARunWhoseEnergyRisesAndSaysWhy)
{
    ScratchCase c = coarseDamBreak("EnergyGuard", 0.3, 0.1);
    c.set("system/controlDict", "maxCo", "0.2; maxEnergyGrowth 1e-6");
    ASSERT_EQ(c.run("particleSetup"), 0);
    EXPECT_EQ(c.run("isphFoam"), 1);
    const std::string log = c.log("isphFoam");
    EXPECT_NE(log.find("particles: the mechanical energy rose by"), std::string::npos) << log;
    EXPECT_NE(log.find("maxEnergyGrowth 1e-06 in"), std::string::npos) << log;
    EXPECT_NE(log.find("Wrote the last good state to"), std::string::npos) << log;
    for (const TimeDirectory& t : listTimeDirectories(c.dir()))
        EXPECT_TRUE(allFinite(readParticleFile(t.particleFile()))) << t.name;
}

namespace
{
// The solver on a case whose setup is done and whose scheme file is then
// spoiled: it exits 1 and its log names system/sphSchemes and says `expected`.
void expectSchemeError(const ScratchCase& c, const std::string& expected)
{
    EXPECT_EQ(c.run("isphFoam"), 1);
    const std::string log = c.log("isphFoam");
    EXPECT_NE(log.find("system/sphSchemes:"), std::string::npos) << log;
    EXPECT_NE(log.find(expected), std::string::npos) << log;
}
} // namespace

// A scheme coefficient out of range, after the tutorial's preset: the
// solver exits 1 with the file, the line, the keyword and the range.
TEST(BadInput, SurfaceDivergenceOutOfRangeNamesKeywordAndRange)
{
    ScratchCase c = coarseDamBreak("BadSurfaceDivergence", 0.2, 0.05);
    ASSERT_EQ(c.run("particleSetup"), 0);
    std::ofstream(c.dir() / "system/sphSchemes", std::ios::app)
        << "freeSurface { positionDivergence 2.5; }\n";
    expectSchemeError(c, "keyword 'positionDivergence' of densityAndDivergence: expected a value "
                         "in (0, 2), found 2.5");
}

// A keyword of the flat format the scheme file once had: where it moved.
TEST(BadInput, FlatSchemeKeywordSaysWhereItMoved)
{
    ScratchCase c = coarseDamBreak("FlatSchemeKeyword", 0.2, 0.05);
    ASSERT_EQ(c.run("particleSetup"), 0);
    std::ofstream(c.dir() / "system/sphSchemes", std::ios::app) << "densitySourceWeight 0.5;\n";
    expectSchemeError(c, "keyword 'densitySourceWeight' has moved: write pressureSource");
}

// A probe placed inside the wall (behind the back wall's line): the solver
// stops before the first step with the file, the line and the probe.
TEST(BadInput, ProbeBehindAWallNamesTheProbeAndTheWall)
{
    ScratchCase c = coarseDamBreak("ProbeBehindWall", 0.2, 0.05);
    ASSERT_EQ(c.run("particleSetup"), 0);
    c.set("system/controlDict", "probeLocations", "((0 0 0) (-0.05 0.5 0))");
    EXPECT_EQ(c.run("isphFoam"), 1);
    const std::string log = c.log("isphFoam");
    EXPECT_NE(log.find("system/controlDict:"), std::string::npos) << log;
    EXPECT_NE(log.find("probe 1 (-0.05 0.5 0) lies inside the solid behind wall 'tank'"),
              std::string::npos)
        << log;
}

// A fixed deltaT too large for the flow (5e-3 s at dx = 0.05: the Courant
// number passes maxCo as the front speeds up) is named in the log, and the
// run writes nothing that is not finite.
TEST(FixedDeltaT, TooLargeForTheFlowIsWarnedAbout)
{
    ScratchCase c = coarseDamBreak("FixedDeltaT", 0.3, 0.1);
    c.set("system/controlDict", "adjustTimeStep", "no");
    c.set("system/controlDict", "deltaT", "5e-3");
    ASSERT_EQ(c.run("particleSetup"), 0);
    c.run("isphFoam");
    const std::string log = c.log("isphFoam");
    EXPECT_NE(log.find("exceeds maxCo 0.2 with a fixed deltaT"), std::string::npos) << log;
    for (const TimeDirectory& t : listTimeDirectories(c.dir()))
        EXPECT_TRUE(allFinite(readParticleFile(t.particleFile()))) << t.name;
}
