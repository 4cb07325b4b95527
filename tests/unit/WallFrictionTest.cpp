// The friction law of wallShear friction (dynamics/ViscousAcceleration.hpp):
// the first fluid row off a wall decelerates by cf |u_t| u_t / (2 dx), the
// normal velocity and the rows further out feel nothing.
#include "TestModel.hpp"
#include "dictionary/Dictionary.hpp"
#include "dynamics/SphSchemes.hpp"
#include "dynamics/ViscousAcceleration.hpp"
#include "neighbourhood/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"

#include <gtest/gtest.h>

using namespace isph;

TEST(WallFriction, FirstRowFeelsTheBedShearStress)
{
    const scalar dx = 0.02, cf = 0.01;
    const SphModel m = isph::test::latticeModel(dx);
    ParticleSet p;
    p.spacing = dx;
    label id = 0;
    for (int i = 0; i < 20; ++i)
    {
        for (int j = -1; j < 4; ++j) // j = -1: the wall row, dx/2 below the bed line y = 0
        {
            Vector r = Vector::Zero();
            r[0] = (i + 0.5) * dx;
            r[1] = (j + 0.5) * dx;
            Vector u = Vector::Zero();
            if (j >= 0)
                u[0] = 2.0, u[1] = -0.5;
            p.add(r, j < 0 ? ParticleType::wall : ParticleType::fluid, id++, u, 0, m.rho0);
        }
    }
    NeighbourList nl;
    nl.build(p, m.kernel.radius());
    std::vector<Vector> acc(p.size(), Vector::Zero());
    addWallFriction(p, nl, m, cf, acc);
    int firstRow = 0;
    for (std::size_t a = 0; a < p.size(); ++a)
    {
        if (!isFluid(p.type[a]))
            continue;
        const scalar y = p.position[a][1];
        const scalar x = p.position[a][0];
        if (x < 0.1 || x > 0.3)
            continue; // away from the wall row's ends
        if (y < dx)
        {
            EXPECT_NEAR(acc[a][0], -cf * 2.0 * 2.0 / (2 * dx), 1e-12);
            EXPECT_NEAR(acc[a][1], 0, 1e-12); // the normal velocity is the wall's business
            ++firstRow;
        }
        else
            EXPECT_EQ(acc[a], Vector::Zero());
    }
    EXPECT_GT(firstRow, 5);
}

TEST(WallFriction, SelectedWithItsCoefficient)
{
    const Dictionary d = Dictionary::readString(
        "FoamFile { object sphSchemes; }\nwallShear { type friction; frictionCoefficient 0.004; }",
        "system/sphSchemes");
    const SphSchemes s = SphSchemes::read(d, isph::test::latticeModel());
    EXPECT_EQ(s.wallShear, WallShear::friction);
    EXPECT_DOUBLE_EQ(s.wallFriction, 0.004);
}
