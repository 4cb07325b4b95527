// The corrected free-surface gradient: exact for a hydrostatic pressure on
// the truncated support of the top row, where the symmetric form is not.
#include "dynamics/SurfacePressureGradient.hpp"
#include "dynamics/DensitySummation.hpp"
#include "dynamics/PressureGradient.hpp"
#include "dynamics/SphModel.hpp"
#include "neighbourhood/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"

#include "TestModel.hpp"
#include "TwoDimensionalScene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace isph;

namespace
{
// Column i of a lattice of spacing dx: `rows` particles at ((i + 1/2) dx, (j + 1/2) dx).
void addColumn(ParticleSet& p, scalar dx, int i, int rows, ParticleType type, label& id,
               scalar rho0)
{
    for (int j = 0; j < rows; ++j)
    {
        Vector r = Vector::Zero();
        r[0] = (i + 0.5) * dx;
        r[1] = (j + 0.5) * dx;
        p.add(r, type, id++, Vector::Zero(), 0, rho0);
    }
}
} // namespace

TEST(SurfacePressureGradient, HydrostaticGradientOnTheTopRow)
{
    ISPH_TWO_DIMENSIONAL_SCENE("a plane lattice of particles");
    const scalar dx = 0.02;
    SphModel model = isph::test::latticeModel(dx);
    ParticleSet p;
    p.spacing = dx;
    const int nx = 20;
    const int ny = 10;
    label id = 0;
    for (int i = 0; i < nx; ++i)
        addColumn(p, dx, i, ny, ParticleType::fluid, id, model.rho0);
    NeighbourList nl;
    nl.build(p, model.kernel.radius());
    computeSummationDensity(p, nl, model);
    // P = 0 on the top row, rho0 g depth below it; the top row is Dirichlet.
    const scalar top = (ny - 0.5) * dx;
    const scalar g = 9.81;
    for (std::size_t a = 0; a < p.size(); ++a)
    {
        p.pressure[a] = model.rho0 * g * (top - p.position[a][1]);
        p.freeSurface[a] = p.position[a][1] > top - 0.5 * dx ? 1 : 0;
    }
    std::vector<Vector> symmetric;
    computePressureGradient(p, nl, model, symmetric);
    std::vector<Vector> corrected = symmetric;
    correctSurfacePressureGradient(p, nl, model, corrected);

    int checked = 0;
    for (std::size_t a = 0; a < p.size(); ++a)
    {
        const scalar x = p.position[a][0];
        if (!p.freeSurface[a])
        {
            EXPECT_EQ(corrected[a], symmetric[a]); // interior: untouched
            continue;
        }
        if (x < 3 * dx || x > (nx - 3) * dx)
            continue; // away from the side edges
        // grad(P)/rho = (0, -g): exact with the correction; the symmetric
        // form sees the pressure from below only and gets a fraction of it.
        EXPECT_NEAR(corrected[a][0], 0.0, 1e-9 * g);
        EXPECT_NEAR(corrected[a][1], -g, 1e-6 * g);
        EXPECT_LT(std::abs(symmetric[a][1]), 0.8 * g);
        ++checked;
    }
    EXPECT_GT(checked, 10);
}

// The contact line: a wall column at the left of the water rises above the
// water line.  Wet wall particles carry the hydrostatic pressure; dry ones
// above the water carry 0 and are flagged free surface.  The top fluid
// particle next to the wall must still get grad(P)/rho = (0, -g): the dry
// zeros are no samples of the water's pressure.  A dry wall particle with a
// positive (extrapolated) pressure, a wall being wetted, is kept.
TEST(SurfacePressureGradient, DryWallAboveTheWaterIsNoPressureSample)
{
    ISPH_TWO_DIMENSIONAL_SCENE("a plane lattice of particles");
    const scalar dx = 0.02;
    SphModel model = isph::test::latticeModel(dx);
    ParticleSet p;
    p.spacing = dx;
    const int nx = 10, ny = 10, wallTop = 16;
    label id = 0;
    for (int i = -3; i < nx; ++i)
        addColumn(p, dx, i, i < 0 ? wallTop : ny, i < 0 ? ParticleType::wall : ParticleType::fluid,
                  id, model.rho0);
    NeighbourList nl;
    nl.build(p, model.kernel.radius());
    computeSummationDensity(p, nl, model);
    const scalar top = (ny - 0.5) * dx;
    const scalar g = 9.81;
    for (std::size_t a = 0; a < p.size(); ++a)
    {
        const scalar depth = top - p.position[a][1];
        p.pressure[a] = std::max<scalar>(0, model.rho0 * g * depth);
        p.freeSurface[a] = depth < 0.5 * dx ? 1 : 0; // the top row and the dry wall
    }
    std::vector<Vector> grad(p.size(), Vector::Zero());
    correctSurfacePressureGradient(p, nl, model, grad);

    std::size_t corner = p.size();
    for (std::size_t a = 0; a < p.size(); ++a)
    {
        if (isFluid(p.type[a]) && p.freeSurface[a] && p.position[a][0] < dx)
            corner = a;
    }
    ASSERT_LT(corner, p.size());
    EXPECT_NEAR(grad[corner][0], 0.0, 1e-6 * g);
    EXPECT_NEAR(grad[corner][1], -g, 1e-6 * g);

    // A dry wall particle with a positive pressure is a sample: it moves the fit.
    for (std::size_t a = 0; a < p.size(); ++a)
    {
        if (!isFluid(p.type[a]) && p.freeSurface[a] && p.position[a][1] < top + 1.5 * dx)
            p.pressure[a] = model.rho0 * g * dx;
    }
    std::vector<Vector> wetted(p.size(), Vector::Zero());
    correctSurfacePressureGradient(p, nl, model, wetted);
    EXPECT_GT((wetted[corner] - grad[corner]).norm(), 0.01 * g);
}

// particles all: the corrected form on every fluid particle; on a jittered
// lattice it returns a linear pressure's gradient exactly in the interior
// too, where the symmetric form is off by the jitter.
TEST(SurfacePressureGradient, CorrectedEverywhereIsExactForALinearPressureOnJitteredParticles)
{
    ISPH_TWO_DIMENSIONAL_SCENE("a plane lattice of particles");
    const scalar dx = 0.02;
    SphModel model = isph::test::latticeModel(dx);
    ParticleSet p;
    p.spacing = dx;
    label id = 0;
    for (int i = 0; i < 16; ++i)
        for (int j = 0; j < 16; ++j)
        {
            Vector r = Vector::Zero();
            // A fixed jitter of up to 0.15 dx (no random generator: the
            // same particles on every machine).
            r[0] = (i + 0.5 + 0.15 * std::sin(1.7 * i + 2.3 * j)) * dx;
            r[1] = (j + 0.5 + 0.15 * std::cos(2.9 * i - 1.1 * j)) * dx;
            p.add(r, ParticleType::fluid, id++, Vector::Zero(), 0, model.rho0);
        }
    NeighbourList nl;
    nl.build(p, model.kernel.radius());
    computeSummationDensity(p, nl, model);
    Vector slope = Vector::Zero();
    slope[0] = 300;
    slope[1] = -9810;
    for (std::size_t a = 0; a < p.size(); ++a)
        p.pressure[a] = 5000 + slope.dot(p.position[a]);
    std::vector<Vector> symmetric;
    computePressureGradient(p, nl, model, symmetric);
    std::vector<Vector> everywhere = symmetric;
    correctSurfacePressureGradient(p, nl, model, everywhere, CorrectedParticles::all);
    int checked = 0;
    scalar symmetricError = 0;
    for (std::size_t a = 0; a < p.size(); ++a)
    {
        const Vector& r = p.position[a];
        if (r[0] < 4 * dx || r[0] > 12 * dx || r[1] < 4 * dx || r[1] > 12 * dx)
            continue; // a full support
        EXPECT_NEAR((everywhere[a] - slope / model.rho0).norm(), 0, 1e-9 * slope.norm());
        symmetricError = std::max(symmetricError, (symmetric[a] - slope / model.rho0).norm());
        ++checked;
    }
    EXPECT_GT(checked, 40);
    EXPECT_GT(symmetricError, 0.01 * slope.norm() / model.rho0); // the jitter shows there
}

// particles surfaceAndWalls: a fluid particle with a wall or dummy particle
// in its support takes the corrected form, and it is exact for a linear
// pressure there although the fluid has moved off the wall's lattice; one
// that sees no solid keeps the symmetric form.  (The slab of
// tests/validation/damBreakSlab.sh, by hand: with the symmetric form the
// layer next to each free-slip side wall moved 3.6 % slower than the middle
// at t = 0.1 s; with this, as fast.)
TEST(SurfacePressureGradient, CorrectedAtWallsIsExactNextToAWallAndLeavesTheInterior)
{
    ISPH_TWO_DIMENSIONAL_SCENE("a plane lattice against a wall");
    const scalar dx = 0.02;
    const SphModel model = isph::test::latticeModel(dx);
    ParticleSet p;
    p.spacing = dx;
    label id = 0;
    // Three solid columns at x < 0 (the one next to the fluid wall, the rest
    // dummy), twelve fluid columns shifted 0.3 dx along y and jittered.
    for (int i = -3; i < 12; ++i)
        for (int j = 0; j < 16; ++j)
        {
            Vector r = Vector::Zero();
            r[0] = (i + 0.5) * dx;
            r[1] = (j + 0.5) * dx;
            if (i >= 0)
            {
                r[0] += 0.1 * std::sin(1.3 * i + 0.7 * j) * dx;
                r[1] += (0.3 + 0.1 * std::cos(2.1 * i - 0.9 * j)) * dx;
            }
            p.add(r,
                  i >= 0    ? ParticleType::fluid
                  : i == -1 ? ParticleType::wall
                            : ParticleType::dummy,
                  id++, Vector::Zero(), 0, model.rho0);
        }
    NeighbourList nl;
    nl.build(p, model.kernel.radius());
    computeSummationDensity(p, nl, model);
    Vector slope = Vector::Zero();
    slope[0] = -2000;
    slope[1] = -9810;
    for (std::size_t a = 0; a < p.size(); ++a)
        p.pressure[a] = 20000 + slope.dot(p.position[a]);
    std::vector<Vector> symmetric;
    computePressureGradient(p, nl, model, symmetric);
    std::vector<Vector> atWalls = symmetric;
    correctSurfacePressureGradient(p, nl, model, atWalls, CorrectedParticles::surfaceAndWalls);
    int nextToTheWall = 0, interior = 0;
    scalar symmetricError = 0;
    for (std::size_t a = 0; a < p.size(); ++a)
    {
        const Vector& r = p.position[a];
        if (!isFluid(p.type[a]) || r[1] < 4 * dx || r[1] > 12 * dx)
            continue; // the bottom and top rows miss support
        if (r[0] < 1.5 * dx)
        {
            EXPECT_NEAR((atWalls[a] - slope / model.rho0).norm(), 0, 1e-9 * slope.norm());
            symmetricError = std::max(symmetricError, (symmetric[a] - slope / model.rho0).norm());
            ++nextToTheWall;
        }
        else if (r[0] > 4 * dx && r[0] < 8 * dx)
        {
            EXPECT_EQ(atWalls[a], symmetric[a]);
            ++interior;
        }
    }
    EXPECT_GT(nextToTheWall, 10);
    EXPECT_GT(interior, 20);
    EXPECT_GT(symmetricError, 0.02 * slope.norm() / model.rho0);
}
