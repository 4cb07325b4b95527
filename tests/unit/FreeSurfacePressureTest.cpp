// freeSurfacePressure hydrostaticOffset (dynamics/FreeSurfacePressure.hpp):
// the top row of still water, half a spacing below the surface, gets
// rho0 g dx/2, and a particle of the second row that a detector flags gets
// the pressure of its own depth, rho0 g 3 dx/2; the zero type (the default)
// computes nothing.
#include "dynamics/FreeSurfacePressure.hpp"
#include "TestModel.hpp"
#include "TwoDimensionalScene.hpp"
#include "dictionary/Dictionary.hpp"
#include "dynamics/DensitySummation.hpp"
#include "dynamics/FreeSurfaceDetector.hpp"
#include "neighbourhood/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"

#include <gtest/gtest.h>

using namespace isph;

TEST(FreeSurfacePressure, TopRowOfStillWaterGetsItsDepthsHydrostaticPressure)
{
    ISPH_TWO_DIMENSIONAL_SCENE("a plane lattice of particles");
    const scalar dx = 0.02;
    SphModel m = isph::test::latticeModel(dx);
    m.g = Vector::Zero();
    m.g[1] = -9.81;
    ParticleSet p;
    p.spacing = dx;
    label id = 0;
    for (int i = 0; i < 30; ++i)
        for (int j = 0; j < 12; ++j)
        {
            Vector r = Vector::Zero();
            r[0] = (i + 0.5) * dx;
            r[1] = (j + 0.5) * dx;
            p.add(r, ParticleType::fluid, id++, Vector::Zero(), 0, m.rho0);
        }
    NeighbourList nl;
    nl.build(p, m.kernel.radius());
    computeSummationDensity(p, nl, m);
    DensityThresholdDetector(0.99, m.rho0).detect(p, nl);
    const Dictionary d = Dictionary::readString(
        "FoamFile { object sphSchemes; }\nfreeSurfacePressure { type hydrostaticOffset; }",
        "system/sphSchemes");
    const auto model = FreeSurfacePressure::New(d);
    ASSERT_TRUE(model);
    std::vector<scalar> value;
    model->compute(p, nl, m, value);
    int top = 0;
    for (std::size_t a = 0; a < p.size(); ++a)
    {
        const Vector& r = p.position[a];
        if (r[0] < 0.1 || r[0] > 0.5)
            continue; // away from the sides
        if (r[1] > 11 * dx)
        {
            ASSERT_TRUE(p.freeSurface[a]);
            EXPECT_NEAR(value[a], m.rho0 * 9.81 * 0.5 * dx, 1e-6 * m.rho0 * 9.81 * dx);
            ++top;
        }
        else if (r[1] > 2 * dx && r[1] < 9 * dx)
            EXPECT_EQ(value[a], 0); // not on the surface
    }
    EXPECT_GT(top, 10);

    // The second row flagged as well (as a threshold near its summation
    // density does, a particle at a time): its normal still points up,
    // though its neighbours above are the sparse top row, and the water
    // above it is one spacing more.  Measured before the normal was counted
    // by particles rather than by volume: the normal pointed down and the
    // value was 0, the top row's P = 0 condition a spacing too deep.
    int second = 0;
    for (std::size_t a = 0; a < p.size(); ++a)
        if (p.position[a][1] > 10 * dx && p.position[a][1] < 11 * dx)
            p.freeSurface[a] = 1;
    model->compute(p, nl, m, value);
    for (std::size_t a = 0; a < p.size(); ++a)
    {
        const Vector& r = p.position[a];
        if (r[0] < 0.1 || r[0] > 0.5 || r[1] < 10 * dx)
            continue;
        const scalar depth = r[1] > 11 * dx ? 0.5 * dx : 1.5 * dx;
        EXPECT_NEAR(value[a], m.rho0 * 9.81 * depth, 1e-6 * m.rho0 * 9.81 * dx)
            << "at y = " << r[1];
        second += r[1] < 11 * dx;
    }
    EXPECT_GT(second, 10);
    const Dictionary none =
        Dictionary::readString("FoamFile { object sphSchemes; }", "system/sphSchemes");
    EXPECT_FALSE(FreeSurfacePressure::New(none));
}
