// The momentumBudget function object in isphFoam runs (case/MomentumBudget):
// a dam break's surge through a box with every term on closes over the run;
// still water's gravity and pressure gradient cancel; bad boxes stop the
// solver with file:line.  Each test states its pass criterion beside it.
#include "CaseRunner.hpp"

#include "case/MomentumBudget.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

using namespace isph;
using isph::test::ScratchCase;

namespace
{
// Adds `entry` ("name { type momentumBudget; ... }") to the case's functions.
void addFunction(const ScratchCase& c, const std::string& entry)
{
    const auto path = c.dir() / "system/controlDict";
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    const auto at = s.find("\nfunctions\n{\n");
    if (at != std::string::npos)
        s.insert(at + 13, "    " + entry + "\n");
    else
        s += "\nfunctions\n{\n    " + entry + "\n}\n";
    std::ofstream(path) << s;
}

struct Row
{
    double time = 0;
    long count = 0;
    long removed = 0;
    std::vector<double> values;
};

std::vector<Row> readRows(const std::filesystem::path& file)
{
    std::ifstream in(file);
    std::vector<Row> rows;
    std::string line;
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#')
            continue;
        std::istringstream s(line);
        Row r;
        s >> r.time >> r.count >> r.removed;
        double x = 0;
        while (s >> x)
            r.values.push_back(x);
        rows.push_back(r);
    }
    return rows;
}

double column(const Row& r, const std::string& name, int d)
{
    const auto& names = MomentumBudget::vectorColumns();
    const auto i =
        static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
    return r.values.at(i * dim + static_cast<std::size_t>(d));
}

const std::vector<std::string> velocityTerms{"gravity",   "pressure",      "viscous", "turbulence",
                                             "wallShear", "wallCollision", "flux"};

// Sum over the rows after the first of |column| (both components).
double sumOfMagnitudes(const std::vector<Row>& rows, const std::string& name)
{
    double s = 0;
    for (std::size_t i = 1; i < rows.size(); ++i)
        for (int d = 0; d < dim; ++d)
            s += std::abs(column(rows[i], name, d));
    return s;
}
} // namespace

// The coarse dam break (dx = 0.05, impactPressure: Fickian shifting and the
// wall collision, nu = 1e-3 on a no-slip bed) with the SPS model, to
// t = 0.4 s, a budget on the box 1.1 < x < 2, y < 0.5 the surge runs
// through (particles enter and leave it: the flux matters).  Asserted:
//  - the target: over the run, the sum of the term columns and the
//    flux equals the change of the momentum column within 1 % of that
//    change, per component (the change is O(100 m/s) summed over the
//    particles, so 1 % is a loose bound on a closure the step makes exact
//    to round-off: a missing term, e.g. the wall collision's velocity
//    change, shows per row first);
//  - every row closes to 1e-9 of the row's largest column (the file's 15
//    digits), so no term is missing at any step;
//  - each term the scheme has was recorded (non-zero somewhere): gravity,
//    pressure, viscous, SPS, wall shear, wall collision (velocity and
//    displacement), flux, shifting; the count rises
//    from 0 (the box starts dry).
// The closure measured is printed.
TEST(MomentumBudgetCase, DamBreakSurgeClosesOverTheRun)
{
    ScratchCase c("damBreak", "MomentumBudgetSurge");
    c.set("system/particleSetupDict", "spacing", "0.05");
    c.set("system/controlDict", "endTime", "0.4");
    c.set("system/controlDict", "writeInterval", "0.2");
    std::ofstream(c.dir() / "constant/turbulenceProperties")
        << "FoamFile { version 2.0; format ascii; class dictionary; object turbulenceProperties; "
           "}\nsimulationType LES;\nLES { model SPS; Cs 0.12; CI 0.0066; }\n";
    // The wall collision at 0.9 dx, not the preset's 0.75: at 0.75 no particle
    // of this surge comes that close to the bed, and the term would not be
    // exercised.
    std::ofstream(c.dir() / "system/sphSchemes", std::ios::app)
        << "\nwallCollision { type minimumDistance; minDistance 0.9; }\n";
    addFunction(c, "surge { type momentumBudget; min (1.1 -0.1 0); max (2 0.5 0); }");
    ASSERT_EQ(c.run("particleSetup"), 0) << c.log("particleSetup");
    ASSERT_EQ(c.run("isphFoam"), 0) << c.log("isphFoam");
    const auto rows = readRows(c.dir() / "postProcessing/surge/0/momentumBudget.dat");
    ASSERT_GT(rows.size(), 50u);
    EXPECT_EQ(rows.front().count, 0);
    EXPECT_GT(rows.back().count, 20);

    for (int d = 0; d < dim; ++d)
    {
        double terms = 0;
        for (std::size_t i = 1; i < rows.size(); ++i)
        {
            double rowTerms = 0, scale = std::abs(column(rows[i], "momentum", d));
            for (const std::string& name : velocityTerms)
            {
                rowTerms += column(rows[i], name, d);
                scale = std::max(scale, std::abs(column(rows[i], name, d)));
            }
            const double change =
                column(rows[i], "momentum", d) - column(rows[i - 1], "momentum", d);
            EXPECT_NEAR(change, rowTerms, 1e-9 * std::max(scale, 1.0))
                << "row " << i << " (t " << rows[i].time << "), component " << d;
            terms += rowTerms;
        }
        const double change =
            column(rows.back(), "momentum", d) - column(rows.front(), "momentum", d);
        const double closure = std::abs(terms - change) / std::abs(change);
        std::cout << "closure, component " << d << ": momentum change " << change
                  << ", terms + flux " << terms << ", relative difference " << closure << "\n";
        EXPECT_LT(closure, 0.01);
    }
    for (const char* name : {"gravity", "pressure", "viscous", "turbulence", "wallShear",
                             "wallCollision", "flux", "shifting", "collisionMove"})
        EXPECT_GT(sumOfMagnitudes(rows, name), 0) << name << " was never recorded";
}

// The hydrostatic tank (still water 1 x 0.5 m, dx 0.02) to t = 0.3 s with a
// budget on the whole tank: nothing enters or leaves (flux 0, count fixed),
// and over the run the pressure gradient cancels gravity: the sum of the
// pressure column is -(that of gravity) within 1 %, and all the terms
// together (the momentum change) stay below 1 % of gravity's sum.  (The
// still water keeps max |u| below 1 % of sqrt(gH), HydrostaticTankTest;
// the first steps' settling is in the sums.)
TEST(MomentumBudgetCase, StillWaterGravityAndPressureCancel)
{
    ScratchCase c("hydrostaticTank", "MomentumBudgetStillWater");
    c.set("system/controlDict", "endTime", "0.3");
    c.set("system/controlDict", "writeInterval", "0.1");
    addFunction(c, "tank { type momentumBudget; min (-0.1 -0.1 0); max (1.1 0.7 0); }");
    ASSERT_EQ(c.run("particleSetup"), 0) << c.log("particleSetup");
    ASSERT_EQ(c.run("isphFoam"), 0) << c.log("isphFoam");
    const auto rows = readRows(c.dir() / "postProcessing/tank/0/momentumBudget.dat");
    ASSERT_GT(rows.size(), 100u);
    double gravity = 0, pressure = 0, all = 0;
    for (std::size_t i = 1; i < rows.size(); ++i)
    {
        EXPECT_EQ(rows[i].count, rows.front().count);
        EXPECT_EQ(column(rows[i], "flux", 1), 0);
        gravity += column(rows[i], "gravity", 1);
        pressure += column(rows[i], "pressure", 1);
        for (const std::string& name : velocityTerms)
            all += column(rows[i], name, 1);
    }
    std::cout << "still water: sum of gravity " << gravity << ", of the pressure gradient "
              << pressure << ", of all terms " << all << "\n";
    EXPECT_LT(gravity, 0);
    EXPECT_NEAR(pressure / -gravity, 1, 0.01);
    EXPECT_LT(std::abs(all), 0.01 * std::abs(gravity));
}

// Bad boxes stop isphFoam with exit 1, system/controlDict and the line:
// min above max before the first step; a box the fluid never reaches at the
// end of the run (checked there: a box may be dry at the start, as a run-up
// tongue's is), after the run's results are written.
TEST(MomentumBudgetCase, BadBoxesStopTheSolverWithFileAndLine)
{
    ScratchCase c("damBreak", "MomentumBudgetBadBox");
    c.set("system/particleSetupDict", "spacing", "0.05");
    c.set("system/controlDict", "endTime", "0.02");
    c.set("system/controlDict", "writeInterval", "0.01");
    ASSERT_EQ(c.run("particleSetup"), 0) << c.log("particleSetup");
    const auto controlDict = c.dir() / "system/controlDict";
    std::ifstream in(controlDict);
    std::stringstream original;
    original << in.rdbuf();

    addFunction(c, "inverted { type momentumBudget; min (1 2 0); max (2 1 0); }");
    EXPECT_EQ(c.run("isphFoam", "", ".inverted"), 1);
    std::string log = c.log("isphFoam", ".inverted");
    EXPECT_NE(log.find("system/controlDict:"), std::string::npos) << log;
    EXPECT_NE(log.find("is not below max (2 1) in y"), std::string::npos) << log;
    EXPECT_EQ(log.find("Starting time loop"), std::string::npos) << log;

    std::ofstream(controlDict) << original.str();
    addFunction(c, "dry { type momentumBudget; min (7 3 0); max (8 3.5 0); }");
    EXPECT_EQ(c.run("isphFoam", "", ".dry"), 1);
    log = c.log("isphFoam", ".dry");
    EXPECT_NE(log.find("system/controlDict:"), std::string::npos) << log;
    EXPECT_NE(log.find("held no fluid particle"), std::string::npos) << log;
    EXPECT_TRUE(std::filesystem::exists(c.dir() / "0.02/particles.vtp")) << log;
}
