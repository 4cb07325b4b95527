// The hydrostatic tank (tutorials/hydrostaticTank): still water H = 0.5 m in
// a closed 1 m box must stay still.  Measured:
//  - max |u| over the fluid, at every written time, relative to sqrt(g H);
//  - the pressure at the bed, estimated at the bed line from the first row
//    of fluid particles (p + rho g y, mean over the middle 80% of the bed,
//    at the end of the run), relative to rho g H;
//  - no fluid particle crosses a wall;
//  - the RMS speed over the fluid at the end against its largest value in
//    the first quarter of the run: a slowly growing mode shows there long
//    before it shows in the maximum.
// Two sets of bounds on the same run:
//  - the issue's targets (#3): max |u| < 1% of sqrt(g H), bed within 2%.
//    The bed is met (0.990 rho g H); the speed is NOT (measured 3.9%: one
//    contact-line particle at each side wall, at t = 0.05-0.1 s; everything
//    else stays below 1%, and below 0.6% after 0.6 s), so this test carries
//    the label "validation" and stays out of the default suite until it
//    holds.  The contact-line transient shrinks with dx: 2.3% at dx = 0.01,
//    1.0% at dx = 0.005 (tutorials/hydrostaticTank/README.md);
//  - a regression guard in the default suite: max |u| < 10% of sqrt(g H),
//    bed within 10% (about 3x the measured values), and the final RMS
//    speed below 2x its early value (measured 1.1x with the tutorial's
//    Wendland kernel and mixed source; 6.9x with the cubic spline, whose
//    interior drifts into streaks).
#include "CaseRunner.hpp"

#include "case/TimeDirectories.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace isph;
using isph::test::ScratchCase;

namespace
{
void checkHydrostaticTank(const std::string& name, double speedBound, double bedBound,
                          double rmsGrowthBound)
{
    const double g = 9.81, H = 0.5, rho = 1000, width = 1.0;
    ScratchCase c("hydrostaticTank", name);
    ASSERT_EQ(c.run("particleSetup"), 0) << c.log("particleSetup");
    ASSERT_EQ(c.run("isphFoam"), 0) << c.log("isphFoam");

    double maxSpeed = 0;
    std::string when;
    double earlyRms = 0, lastRms = 0, lastTime = 0;
    const double endTime = 1.0;
    ParticleFile last;
    for (const TimeDirectory& t : listTimeDirectories(c.dir()))
    {
        last = readParticleFile(t.particleFile());
        const ParticleSet& p = last.particles;
        double sumU2 = 0;
        int fluid = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            if (!isFluid(p.type[i]))
                continue;
            sumU2 += p.velocity[i].squaredNorm();
            ++fluid;
            const Vector& r = p.position[i];
            EXPECT_TRUE(r[0] > 0 && r[0] < width && r[1] > 0) << "crossed a wall at " << t.name;
            if (p.velocity[i].norm() > maxSpeed)
            {
                maxSpeed = p.velocity[i].norm();
                when = t.name;
            }
        }
        lastRms = std::sqrt(sumU2 / std::max(fluid, 1));
        lastTime = t.value;
        if (t.value <= 0.25 * endTime)
            earlyRms = std::max(earlyRms, lastRms);
    }
    EXPECT_LT(maxSpeed / std::sqrt(g * H), speedBound)
        << "max |u| = " << maxSpeed << " m/s at t = " << when;
    EXPECT_NEAR(lastTime, endTime, 1e-9) << "the run did not reach its end";
    ASSERT_GT(earlyRms, 0);
    EXPECT_LT(lastRms / earlyRms, rmsGrowthBound)
        << "RMS |u| " << lastRms << " m/s at the end, " << earlyRms
        << " m/s at most before t = " << 0.25 * endTime << " s: the still water drifts";

    const ParticleSet& p = last.particles;
    double sum = 0;
    int count = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const Vector& r = p.position[i];
        if (isFluid(p.type[i]) && r[1] < p.spacing && r[0] > 0.1 * width && r[0] < 0.9 * width)
        {
            sum += p.pressure[i] + rho * g * r[1];
            ++count;
        }
    }
    ASSERT_GT(count, 10);
    EXPECT_NEAR(sum / count / (rho * g * H), 1.0, bedBound);
}
} // namespace

TEST(HydrostaticTank, StaysStillWithinTheRegressionGuard)
{
    checkHydrostaticTank("HydrostaticTankGuard", 0.10, 0.10, 2.0);
}

TEST(HydrostaticTankTarget, StaysStillWithinTheIssueTargets)
{
    checkHydrostaticTank("HydrostaticTankTarget", 0.01, 0.02, 2.0);
}
