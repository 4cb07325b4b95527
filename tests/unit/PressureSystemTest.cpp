// The pressure system's special rows and the wall pressures.
#include "dynamics/DensitySummation.hpp"
#include "dynamics/FreeSurfaceDetector.hpp"
#include "dynamics/SphModel.hpp"
#include "dynamics/WallCollision.hpp"
#include "dynamics/WallPressure.hpp"
#include "neighbourhood/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"
#include "pressure/PressurePoissonEquation.hpp"

#include "TestModel.hpp"
#include "TwoDimensionalScene.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <omp.h>

using namespace isph;

namespace
{
SphModel model()
{
    SphModel m = isph::test::latticeModel();
    m.g[1] = -9.81;
    return m;
}

Vector at(double x, double y)
{
    Vector r = Vector::Zero();
    r[0] = x;
    r[1] = y;
    return r;
}
} // namespace

// A droplet compressed so much that every particle passes the density test
// touches no free-surface particle: without care its rows have no Dirichlet
// condition and the matrix is singular.  Such a floating group gets P = 0.
TEST(PressurePoissonEquation, FloatingCompressedDropletIsPinnedToZero)
{
    ISPH_TWO_DIMENSIONAL_SCENE("a plane lattice of particles");
    const SphModel m = model();
    ParticleSet p;
    p.spacing = m.spacing;
    label id = 0;
    // A 4 x 4 block at half the spacing (4x the density of a lattice).
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            p.add(at(1 + 0.5 * i * m.spacing, 1 + 0.5 * j * m.spacing), ParticleType::fluid, id++,
                  Vector::Zero(), 0, m.rho0);
    NeighbourList nl;
    nl.build(p, m.kernel.radius());
    computeSummationDensity(p, nl, m);
    EXPECT_EQ(DensityThresholdDetector(0.99, m.rho0).detect(p, nl), 0u);
    PressurePoissonEquation ppe;
    isph::test::assemblePaperEquation(ppe, p, nl, m, 1e-3);
    EXPECT_EQ(ppe.unknowns(), 16u);
    EXPECT_EQ(ppe.pinnedUnknowns(), 16u);
    ppe.solution().setConstant(123);
    ppe.distribute(p);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        EXPECT_EQ(p.pressure[i], 0.0);
        EXPECT_EQ(p.freeSurface[i], 1);
    }
}

// The search for floating groups runs one block of rows a thread: a water
// block whose surface lies in one thread's rows must be reached through the
// other threads' rows too, and only the droplet pinned, with any team.  The
// water is a 14 x 14 lattice whose top row alone is the free surface (as
// between two walls); the particles are sorted by rows of cells, so with
// two threads and more the lower blocks of rows hold no surface row.
TEST(PressurePoissonEquation, OnlyTheFloatingGroupIsPinnedWithAnyTeam)
{
    ISPH_TWO_DIMENSIONAL_SCENE("a plane lattice of particles");
    const SphModel m = model();
    for (const int team : {1, 2, 3, 5})
    {
        ParticleSet p;
        p.spacing = m.spacing;
        label id = 0;
        for (int i = 0; i < 14; ++i)
            for (int j = 0; j < 14; ++j)
                p.add(at(1 + i * m.spacing, 1 + j * m.spacing), ParticleType::fluid, id++,
                      Vector::Zero(), 0, m.rho0);
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j)
                p.add(at(1 + 30 * m.spacing + 0.5 * i * m.spacing, 1 + 0.5 * j * m.spacing),
                      ParticleType::fluid, id++, Vector::Zero(), 0, m.rho0);
        NeighbourList nl;
        nl.build(p, m.kernel.radius());
        computeSummationDensity(p, nl, m);
        DensityThresholdDetector(0.99, m.rho0).detect(p, nl);
        for (std::size_t i = 0; i < p.size(); ++i)
            if (p.id[i] < 14 * 14)
                p.freeSurface[i] = p.id[i] % 14 == 13 ? 1 : 0;
        const int before = omp_get_max_threads();
        omp_set_num_threads(team);
        PressurePoissonEquation ppe;
        isph::test::assemblePaperEquation(ppe, p, nl, m, 1e-3);
        omp_set_num_threads(before);
        EXPECT_EQ(ppe.pinnedUnknowns(), 16u) << team << " threads";
        ppe.solution().setConstant(123);
        ppe.distribute(p);
        // The droplet's particles are pinned (P = 0, on the surface from now
        // on); the water's interior ones carry the solution.
        std::size_t pinnedDroplet = 0, interiorWater = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            if (p.id[i] >= 14 * 14)
                pinnedDroplet += p.pressure[i] == 0.0 && p.freeSurface[i] == 1;
            else
                interiorWater += p.pressure[i] == 123.0;
        }
        EXPECT_EQ(pinnedDroplet, 16u) << team << " threads";
        EXPECT_EQ(interiorWater, 14u * 13u) << team << " threads";
    }
}

// Dummy particles take their wall particle's pressure plus the hydrostatic
// difference; a dry wall particle on the free surface takes its fluid
// neighbours' pressure carried to it hydrostatically.
TEST(WallPressure, DummiesFollowTheirWallAndDryWallsTheFluid)
{
    const SphModel m = model();
    ParticleSet p;
    p.spacing = m.spacing;
    p.add(at(0, 0), ParticleType::wall, 0, Vector::Zero(), 1000, m.rho0);
    p.add(at(0, -0.02), ParticleType::dummy, 1, Vector::Zero(), 0, m.rho0, 0);
    p.add(at(0, -0.04), ParticleType::dummy, 2, Vector::Zero(), 0, m.rho0, 0);
    p.add(at(1, 0), ParticleType::wall, 3, Vector::Zero(), 0, m.rho0);
    p.add(at(1, 0.02), ParticleType::fluid, 4, Vector::Zero(), 500, m.rho0);
    p.freeSurface = {0, 0, 0, 1, 0};
    NeighbourList nl;
    nl.build(p, m.kernel.radius());
    WallPressure wp;
    wp.update(p);
    wp.extrapolateToDryWalls(p, nl, m);
    wp.extrapolateToDummies(p, m);
    auto pressureOf = [&](label id)
    {
        for (std::size_t i = 0; i < p.size(); ++i)
            if (p.id[i] == id)
                return p.pressure[i];
        return -1.0;
    };
    EXPECT_NEAR(pressureOf(1), 1000 + 1000 * 9.81 * 0.02, 1e-9);
    EXPECT_NEAR(pressureOf(2), 1000 + 1000 * 9.81 * 0.04, 1e-9);
    EXPECT_NEAR(pressureOf(3), 500 + 1000 * 9.81 * 0.02, 1e-9);
}

// A fluid particle closer than minDistance dx to a wall particle is moved
// back to that distance, and its velocity towards the wall is removed (the
// tangential part is kept).
// A fluid particle sliding along a row of wall particles, within
// minDistance of the one it slides towards.  direction line removes the
// velocity along the joining line, so it loses speed along the wall (the 3D
// slab of damBreakSlab.sh, by hand: the layers next to its free-slip side
// walls 8 % slow at t = 0.7 s, 0.5 % without the collision); wallNormal
// pushes it off and keeps its tangential velocity.
TEST(WallCollision, WallNormalKeepsTheVelocityAlongTheWall)
{
    const SphModel m = model();
    const scalar dx = m.spacing;
    for (const auto direction : {CollisionDirection::line, CollisionDirection::wallNormal})
    {
        ParticleSet p;
        p.spacing = dx;
        for (int i = -4; i <= 4; ++i)
            p.add(at(i * dx, 0), ParticleType::wall, i + 4);
        Vector u = Vector::Zero();
        u[0] = 1;
        p.add(at(-0.3 * dx, 0.55 * dx), ParticleType::fluid, 100, u);
        NeighbourList nl;
        nl.build(p, m.kernel.radius());
        std::vector<Vector> work;
        EXPECT_EQ(separateFromWalls(p, nl, m, 0.75, work, direction), 1u);
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            if (p.id[i] != 100)
                continue;
            EXPECT_GT(p.position[i][1], 0.55 * dx); // pushed off the wall
            if (direction == CollisionDirection::line)
                EXPECT_LT(p.velocity[i][0], 0.9);
            else
            {
                EXPECT_NEAR(p.velocity[i][0], 1.0, 1e-2);
                EXPECT_NEAR(p.position[i][0], -0.3 * dx, 0.02 * dx);
            }
        }
    }
}

TEST(WallCollision, KeepsFluidOffTheWallAndStopsItsApproach)
{
    SphModel m = model();
    ParticleSet p;
    p.spacing = m.spacing;
    p.add(at(0, 0), ParticleType::wall, 0);
    Vector u = Vector::Zero();
    u[0] = 0.3;
    u[1] = -2;
    p.add(at(0, 0.005), ParticleType::fluid, 1, u);
    p.add(at(0.2, 0.2), ParticleType::fluid, 2, u);
    NeighbourList nl;
    nl.build(p, m.kernel.radius());
    std::vector<Vector> work;
    EXPECT_EQ(separateFromWalls(p, nl, m, 0.75, work), 1u);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.id[i] == 1)
        {
            // 0.75 dx in 2D, sqrt(3/2) times that in 3D (WallCollision.hpp).
            EXPECT_NEAR(p.position[i][1], 0.75 * std::sqrt(dim / 2.0) * m.spacing, 1e-12);
            EXPECT_NEAR(p.velocity[i][1], 0.0, 1e-12);
            EXPECT_NEAR(p.velocity[i][0], 0.3, 1e-12);
        }
        if (p.id[i] == 2)
            EXPECT_NEAR(p.velocity[i][1], -2.0, 1e-12);
    }
}
