// The viscous term of the reference paper (eq. 14) on a lattice: zero for a
// uniform flow, nu lap(u) for a quadratic profile in the interior, and the
// two wall conditions (no-slip drags a uniform flow along the wall, slip
// does not).
#include "dynamics/ViscousAcceleration.hpp"
#include "dynamics/DensitySummation.hpp"
#include "dynamics/SphModel.hpp"
#include "neighbourhood/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"

#include "TestModel.hpp"

#include <gtest/gtest.h>

using namespace isph;

namespace
{
// nx x ny fluid particles on [0, nx dx] x [0, ny dx], and `wallRows` rows of
// wall particles below y = 0.
ParticleSet latticeOverBed(scalar dx, int nx, int ny, int wallRows)
{
    ParticleSet p;
    p.spacing = dx;
    label id = 0;
    for (int i = 0; i < nx; ++i)
        for (int j = -wallRows; j < ny; ++j)
        {
            Vector r = Vector::Zero();
            r[0] = (i + 0.5) * dx;
            r[1] = (j + 0.5) * dx;
            p.add(r, j < 0 ? ParticleType::wall : ParticleType::fluid, id++, Vector::Zero(), 0,
                  1000);
        }
    return p;
}

bool interior(const Vector& r, scalar lo, scalar hi)
{
    return r[0] > lo && r[0] < hi && r[1] > lo && r[1] < hi;
}
} // namespace

TEST(ViscousAcceleration, QuadraticProfileGivesNuLaplacianInside)
{
    const scalar dx = 0.02, nu = 1e-3;
    const SphModel model = isph::test::latticeModel(dx);
    ParticleSet p = latticeOverBed(dx, 30, 30, 0);
    NeighbourList nl;
    nl.build(p, model.kernel.radius());
    computeSummationDensity(p, nl, model);
    // u = (y^2, 0): nu lap(u) = (2 nu, 0).
    for (std::size_t a = 0; a < p.size(); ++a)
        p.velocity[a] = Vector::Zero(), p.velocity[a][0] = p.position[a][1] * p.position[a][1];
    std::vector<Vector> acc(p.size(), Vector::Zero());
    addViscousAcceleration(p, nl, model, nu, acc);
    int checked = 0;
    for (std::size_t a = 0; a < p.size(); ++a)
    {
        if (!interior(p.position[a], 4 * dx, 26 * dx))
            continue;
        // The Morris form with the eta^2 = 0.01 h^2 regularisation: within 5%.
        EXPECT_NEAR(acc[a][0], 2 * nu, 0.05 * 2 * nu);
        EXPECT_NEAR(acc[a][1], 0, 1e-3 * 2 * nu);
        ++checked;
    }
    EXPECT_GT(checked, 100);
}

TEST(ViscousAcceleration, UniformFlowFeelsOnlyANoSlipWall)
{
    const scalar dx = 0.02, nu = 1e-3;
    SphModel model = isph::test::latticeModel(dx);
    ParticleSet p = latticeOverBed(dx, 30, 10, 3);
    NeighbourList nl;
    nl.build(p, model.kernel.radius());
    computeSummationDensity(p, nl, model);
    for (std::size_t a = 0; a < p.size(); ++a)
    {
        if (isFluid(p.type[a]))
            p.velocity[a] = Vector::Zero(), p.velocity[a][0] = 1;
    }
    std::vector<Vector> noSlip(p.size(), Vector::Zero());
    addViscousAcceleration(p, nl, model, nu, noSlip);
    std::vector<Vector> slip(p.size(), Vector::Zero());
    addViscousAcceleration(p, nl, model, nu, slip, WallShear::slip);

    int nearWall = 0;
    for (std::size_t a = 0; a < p.size(); ++a)
    {
        const Vector& r = p.position[a];
        if (!isFluid(p.type[a]) || r[0] < 4 * dx || r[0] > 26 * dx)
            continue;
        EXPECT_EQ(slip[a], Vector::Zero()); // u_ab = 0 between fluid particles
        if (r[1] < dx)
        {
            // Dragged back by the bed.  A continuum estimate for the first row
            // (u falls from 1 to 0 over dx/2, the shear spread over dx) is
            // 2 nu/dx^2; the SPH sum gives about 0.4 of it (measured -0.84 nu/dx^2).
            EXPECT_LT(noSlip[a][0], -0.25 * 2 * nu / (dx * dx));
            EXPECT_GT(noSlip[a][0], -2 * nu / (dx * dx));
            ++nearWall;
        }
        else if (r[1] > 3 * dx)
            EXPECT_EQ(noSlip[a], Vector::Zero()); // out of the wall's reach
    }
    EXPECT_GT(nearWall, 10);
}
