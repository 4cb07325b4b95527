// The energy guard's sum, against values worked out by hand: two fluid
// particles and a wall particle (which does not count), gravity along -y and
// along a tilted direction, and no gravity.
#include "dynamics/MechanicalEnergy.hpp"
#include "particles/ParticleSet.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace isph;

namespace
{
Vector vec(scalar x, scalar y)
{
    Vector v = Vector::Zero();
    v[0] = x;
    v[1] = y;
    return v;
}

ParticleSet threeParticles()
{
    ParticleSet p;
    p.add(vec(0, 0.5), ParticleType::fluid, 0, vec(3, 4)); // |u| = 5
    p.add(vec(1, 2.5), ParticleType::fluid, 1, vec(0, 0));
    p.add(vec(0, -1), ParticleType::wall, 2, vec(0, 0));
    return p;
}
} // namespace

TEST(MechanicalEnergy, KineticPlusPotentialAboveTheLowestFluidParticle)
{
    const ParticleSet p = threeParticles();
    const Vector g = vec(0, -9.81);
    const scalar datum = lowestFluidHeight(p, g);
    EXPECT_DOUBLE_EQ(datum, 0.5); // the wall particle below does not count
    const MechanicalEnergy e = mechanicalEnergy(p, 2.0, g, datum);
    EXPECT_NEAR(e.kinetic, 0.5 * 2 * 25, 1e-12);
    EXPECT_NEAR(e.potential, 2 * 9.81 * 2.0, 1e-12);
    EXPECT_NEAR(e.total(), 25 + 39.24, 1e-12);
}

TEST(MechanicalEnergy, HeightIsMeasuredAgainstGravity)
{
    const ParticleSet p = threeParticles();
    const Vector g = vec(-9.81 / std::sqrt(2.0), -9.81 / std::sqrt(2.0)); // pulls along -(1, 1)
    const scalar datum = lowestFluidHeight(p, g);
    EXPECT_NEAR(datum, 0.5 / std::sqrt(2.0), 1e-12);
    // The second particle is (1 + 2.5 - 0.5)/sqrt(2) higher than the first.
    EXPECT_NEAR(mechanicalEnergy(p, 1.0, g, datum).potential, 9.81 * 3 / std::sqrt(2.0), 1e-12);
}

TEST(MechanicalEnergy, NoGravityNoPotential)
{
    const ParticleSet p = threeParticles();
    const MechanicalEnergy e = mechanicalEnergy(p, 1.0, Vector::Zero(), 0);
    EXPECT_DOUBLE_EQ(e.potential, 0);
    EXPECT_NEAR(e.kinetic, 12.5, 1e-12);
}
