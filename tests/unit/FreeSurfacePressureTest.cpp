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
#include "dynamics/SurfacePressureGradient.hpp"
#include "neighbourhood/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"
#include "pressure/PressurePoissonEquation.hpp"

#include <gtest/gtest.h>

using namespace isph;

namespace
{
// A block of still water 30 x 12 spacings, its free-surface flags from the
// density threshold and P on the hydrostatic line of a surface dx/2 above
// the top row's centres: rho0 g (12 dx - y).
struct HydrostaticBlock
{
    SphModel m;
    ParticleSet p;
    NeighbourList nl;
    static constexpr scalar dx = 0.02;
    static constexpr scalar top = 12 * dx;

    HydrostaticBlock() : m(isph::test::latticeModel(dx))
    {
        m.g = Vector::Zero();
        m.g[1] = -9.81;
        p.spacing = dx;
        label id = 0;
        for (int i = 0; i < 30; ++i)
            for (int j = 0; j < 12; ++j)
            {
                Vector r = Vector::Zero();
                r[0] = (i + 0.5) * dx;
                r[1] = (j + 0.5) * dx;
                p.add(r, ParticleType::fluid, id++, Vector::Zero(), m.rho0 * 9.81 * (top - r[1]),
                      m.rho0);
            }
        nl.build(p, m.kernel.radius());
        computeSummationDensity(p, nl, m);
        DensityThresholdDetector(0.99, m.rho0).detect(p, nl);
    }
    bool middle(std::size_t a) const
    {
        return p.position[a][0] > 0.2 && p.position[a][0] < 0.4; // the sides' surfaces out of reach
    }
    std::unique_ptr<FreeSurfacePressure> ghostFluid() const
    {
        return FreeSurfacePressure::New(Dictionary::readString(
            "FoamFile { object sphSchemes; }\nfreeSurfacePressure { type ghostFluid; }",
            "system/sphSchemes"));
    }
};
} // namespace

TEST(FreeSurfacePressure, TopRowOfStillWaterGetsItsDepthsHydrostaticPressure)
{
    ISPH_TWO_DIMENSIONAL_SCENE("a plane lattice of particles");
    HydrostaticBlock b; // the value below does not depend on the particles' pressure
    const scalar dx = HydrostaticBlock::dx;
    const SphModel& m = b.m;
    ParticleSet& p = b.p;
    const NeighbourList& nl = b.nl;
    const Dictionary d = Dictionary::readString(
        "FoamFile { object sphSchemes; }\nfreeSurfacePressure { type hydrostaticOffset; }",
        "system/sphSchemes");
    const auto model = FreeSurfacePressure::New(d);
    ASSERT_TRUE(model);
    std::vector<scalar> value;
    std::vector<Vector> normal;
    model->compute(p, nl, m, value, normal);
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
    model->compute(p, nl, m, value, normal);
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

// freeSurfacePressure ghostFluid: each particle within the support of the
// surface gets the distance to the surface (the top row dx/2, the next rows
// 3dx/2, 5dx/2), the deep water none; with those distances the top row's
// equations are satisfied by the hydrostatic pressure itself (zero source:
// the water at rest), where the zero type puts P = 0 at the top row's
// centres, rho0 g dx/2 below it.  (Rows 1 and 2, which miss no support, keep
// the Laplacian's own residual, 4 % and 1.5 % of the scale below: their pairs
// with the sparse top row weigh more; it is the same without the ghosts.)
TEST(FreeSurfacePressure, GhostFluidRowsHoldTheHydrostaticPressure)
{
    ISPH_TWO_DIMENSIONAL_SCENE("a plane lattice of particles");
    HydrostaticBlock b;
    const auto model = b.ghostFluid();
    ASSERT_TRUE(model);
    ASSERT_TRUE(model->ghost());
    std::vector<scalar> distance;
    std::vector<Vector> normal;
    model->compute(b.p, b.nl, b.m, distance, normal);
    const scalar dx = b.dx;
    int checked = 0;
    for (std::size_t a = 0; a < b.p.size(); ++a)
    {
        if (!b.middle(a))
            continue;
        const scalar depth = b.top - b.p.position[a][1];
        if (depth > 6 * dx)
            continue; // the block's bed is a free surface too
        if (depth < b.m.kernel.radius() + 0.5 * dx)
            EXPECT_NEAR(distance[a], depth, 1e-9) << "at depth " << depth;
        else
            EXPECT_EQ(distance[a], 0) << "at depth " << depth;
        ++checked;
    }
    EXPECT_GT(checked, 50);

    PressurePoissonEquation ppe;
    const std::vector<scalar> zero(b.p.size(), 0);
    SurfaceCondition ghost;
    ghost.ghostDistance = &distance;
    ppe.assemble(b.p, b.nl, {b.m.kernel, b.m.mass, b.m.eta2()}, zero, ghost);
    // The surface particles are unknowns, but for the spray (a support less
    // than minDensityRatio 0.7 full: the block's corners), at P = 0.
    std::size_t spray = 0;
    for (std::size_t a = 0; a < b.p.size(); ++a)
        spray += b.p.freeSurface[a] && b.p.density[a] < 0.7 * b.m.rho0;
    EXPECT_EQ(ppe.unknowns(), b.p.size() - spray);
    EXPECT_LT(spray, 10u);
    ScalarField hydrostatic(static_cast<Eigen::Index>(ppe.unknowns()));
    for (std::size_t k = 0; k < ppe.unknowns(); ++k)
        hydrostatic[static_cast<Eigen::Index>(k)] = b.p.pressure[ppe.particleOf(k)];
    const ScalarField residual = ppe.matrix() * hydrostatic;
    const scalar scale = b.m.rho0 * 9.81 * dx;
    int top = 0;
    for (std::size_t k = 0; k < ppe.unknowns(); ++k)
    {
        const std::size_t a = ppe.particleOf(k);
        if (!b.middle(a) || !b.p.freeSurface[a] || b.p.position[a][1] < 11 * dx)
            continue;
        const auto i = static_cast<Eigen::Index>(k);
        // The residual against the row's own scale, the diagonal times
        // rho0 g dx: the pressure a row's error moves its particle by.
        EXPECT_LT(std::abs(residual[i]) / (ppe.matrix().coeff(i, i) * scale), 0.01)
            << "at y = " << b.p.position[a][1];
        top += b.p.freeSurface[a];
    }
    EXPECT_GT(top, 5);
}

// The ghost-completed gradient of a free-surface particle is the
// hydrostatic one for the hydrostatic field, and it feels the particle's own
// P against the surface's 0: a top-row particle whose P is below its
// depth's is pushed back down (grad P / rho less steep than g), where the
// corrected difference form (surfacePressureGradient corrected) pushes it
// further up, the instability that blew the still tank up in 0.2 s with the
// ghosts in the equation only.
TEST(FreeSurfacePressure, GhostFluidGradientPullsALowSurfaceParticleBack)
{
    ISPH_TWO_DIMENSIONAL_SCENE("a plane lattice of particles");
    HydrostaticBlock b;
    const auto model = b.ghostFluid();
    std::vector<scalar> distance;
    std::vector<Vector> normal;
    model->compute(b.p, b.nl, b.m, distance, normal);
    std::vector<Vector> grad(b.p.size(), Vector::Zero());
    model->completeGradient(b.p, b.nl, b.m, distance, normal, grad);
    std::size_t probe = b.p.size();
    for (std::size_t a = 0; a < b.p.size(); ++a)
    {
        if (!b.middle(a) || !b.p.freeSurface[a] || b.p.position[a][1] < 11 * b.dx)
            continue; // (the block's bed is a free surface too, not at P = 0)
        EXPECT_NEAR(grad[a][1], -9.81, 0.01 * 9.81);
        EXPECT_NEAR(grad[a][0], 0, 0.001 * 9.81);
        probe = a;
    }
    ASSERT_LT(probe, b.p.size());

    b.p.pressure[probe] *= 0.8;
    model->completeGradient(b.p, b.nl, b.m, distance, normal, grad);
    EXPECT_GT(grad[probe][1], -9.81 + 0.01) << "the completed form pulls it back down";
    std::vector<Vector> corrected(b.p.size(), Vector::Zero());
    correctSurfacePressureGradient(b.p, b.nl, b.m, corrected);
    EXPECT_LT(corrected[probe][1], -9.81 - 0.01) << "the corrected form pushes it up";
}

// surfaceSource none zeroes the free-surface particles' source and leaves
// the others'; the default (full) leaves every source as the pressure
// source computed it.
TEST(FreeSurfacePressure, GhostFluidSurfaceSourceNoneZeroesOnlyTheSurfaceParticles)
{
    ISPH_TWO_DIMENSIONAL_SCENE("a plane lattice of particles");
    HydrostaticBlock b;
    const auto none = FreeSurfacePressure::New(
        Dictionary::readString("FoamFile { object sphSchemes; }\n"
                               "freeSurfacePressure { type ghostFluid; surfaceSource none; }",
                               "system/sphSchemes"));
    const std::vector<scalar> given(b.p.size(), 1.0);
    std::vector<scalar> source = given;
    none->adjustSource(b.p, source);
    int surface = 0;
    for (std::size_t a = 0; a < b.p.size(); ++a)
    {
        EXPECT_EQ(source[a], b.p.freeSurface[a] ? 0.0 : 1.0);
        surface += b.p.freeSurface[a];
    }
    EXPECT_GT(surface, 30);
    source = given;
    b.ghostFluid()->adjustSource(b.p, source);
    EXPECT_EQ(source, given);
}
