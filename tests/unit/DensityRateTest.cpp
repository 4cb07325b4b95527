// The density rate of a uniform compression u = -alpha r on a regular
// lattice: D rho/Dt = -rho div u = 2 alpha rho0 in 2D, so the largest
// |D rho/Dt| / rho0 is 2 alpha (inside, where the support is full; the
// edges' truncated sums are smaller).  Within 2%: the lattice gradient
// identity error of the cubic spline at h = 1.3 dx (OperatorTest).  Wall
// particles count as at rest: a fluid block moving uniformly onto a wall
// compresses only next to it.
#include "TestModel.hpp"

#include "TwoDimensionalScene.hpp"
#include "dynamics/DensityRate.hpp"
#include "neighbourhood/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"

#include <gtest/gtest.h>

using namespace isph;

namespace
{
Vector at(int i, int j, scalar dx)
{
    Vector r = Vector::Zero();
    r[0] = (i + 0.5) * dx;
    r[1] = (j + 0.5) * dx;
    return r;
}
} // namespace

TEST(DensityRate, UniformCompressionGivesTwiceItsRate)
{
    ISPH_TWO_DIMENSIONAL_SCENE("a plane lattice of particles");
    const SphModel model = test::latticeModel();
    const scalar dx = model.spacing, alpha = 3;
    ParticleSet p;
    const Vector centre = at(15, 15, dx);
    label id = 0;
    for (int i = 0; i < 30; ++i)
        for (int j = 0; j < 30; ++j)
            p.add(at(i, j, dx), ParticleType::fluid, id++, -alpha * (at(i, j, dx) - centre));
    NeighbourList nl;
    nl.build(p, model.kernel.radius());
    EXPECT_NEAR(maxDensityRate(p, nl, model), 2 * alpha, 0.02 * 2 * alpha);
}

TEST(DensityRate, UniformMotionCompressesOnlyAgainstAWall)
{
    const SphModel model = test::latticeModel();
    const scalar dx = model.spacing;
    ParticleSet p;
    label id = 0;
    Vector down = Vector::Zero();
    down[1] = -1;
    for (int i = 0; i < 20; ++i)
        for (int j = 0; j < 20; ++j)
            p.add(at(i, j + 10, dx), ParticleType::fluid, id++, down);
    NeighbourList free;
    free.build(p, model.kernel.radius());
    EXPECT_NEAR(maxDensityRate(p, free, model), 0, 1e-9); // a rigid translation
    for (int i = 0; i < 20; ++i)
        for (int j = 0; j < 3; ++j)
            p.add(at(i, j + 7, dx), ParticleType::wall, id++);
    NeighbourList walled;
    walled.build(p, model.kernel.radius());
    EXPECT_GT(maxDensityRate(p, walled, model), 10.0); // ~ |u| / dx = 50 per second
}
