// The hydrostatic tank (tutorials/hydrostaticTank): still water H = 0.5 m in
// a closed 1 m box must stay still.  Measured:
//  - max |u| over the fluid, at every written time, relative to sqrt(g H);
//  - the pressure at the bed, estimated at the bed line from the first row
//    of fluid particles (p + rho g y, mean over the middle 80% of the bed,
//    at the end of the run), relative to rho g H;
//  - no fluid particle crosses a wall;
//  - the RMS speed over the fluid at every written time: a slowly growing
//    mode shows there long before it shows in the maximum.
// The tutorial writes every 0.01 s, so the first steps' transient is seen.
// Bounds: the issue's targets (#3), max |u| < 1% of sqrt(g H) and the bed
// within 2% of rho g H (measured 0.52% and 0.9% with the tutorial's
// schemes; see its README), and the RMS below 0.5% of sqrt(g H) at every
// written time (measured 0.15% at most; the cubic-spline tank of before
// reached 0.96% at 1 s, its interior drifting into streaks, and 3.5% max).
#include "CaseRunner.hpp"

#include "case/TimeDirectories.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace isph;
using isph::test::ScratchCase;

namespace
{
void checkHydrostaticTank(const std::string& name, double speedBound, double bedBound,
                          double rmsBound)
{
    const double g = 9.81, H = 0.5, rho = 1000, width = 1.0, endTime = 1.0;
    ScratchCase c("hydrostaticTank", name);
    ASSERT_EQ(c.run("particleSetup"), 0) << c.log("particleSetup");
    ASSERT_EQ(c.run("isphFoam"), 0) << c.log("isphFoam");

    double maxSpeed = 0, maxRms = 0, lastTime = 0;
    std::string when, rmsWhen;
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
            const Vector& r = p.position[i];
            EXPECT_TRUE(r[0] > 0 && r[0] < width && r[1] > 0) << "crossed a wall at " << t.name;
            sumU2 += p.velocity[i].squaredNorm();
            ++fluid;
            if (p.velocity[i].norm() > maxSpeed)
            {
                maxSpeed = p.velocity[i].norm();
                when = t.name;
            }
        }
        const double rms = std::sqrt(sumU2 / std::max(fluid, 1));
        if (rms > maxRms)
        {
            maxRms = rms;
            rmsWhen = t.name;
        }
        lastTime = t.value;
    }
    EXPECT_NEAR(lastTime, endTime, 1e-9) << "the run did not reach its end";
    EXPECT_LT(maxSpeed / std::sqrt(g * H), speedBound)
        << "max |u| = " << maxSpeed << " m/s at t = " << when;
    EXPECT_LT(maxRms / std::sqrt(g * H), rmsBound)
        << "RMS |u| = " << maxRms << " m/s at t = " << rmsWhen << ": the still water drifts";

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

TEST(HydrostaticTank, StaysStillWithinTheIssueTargets)
{
    checkHydrostaticTank("HydrostaticTank", 0.01, 0.02, 0.005);
}
