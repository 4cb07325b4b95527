// pressureSource errorCompensating (dynamics/PressureSource.hpp): the
// divergence source times 1 + |density error|, plus the density error
// weighted by |dt div u*|, against the divergence the velocityDivergence
// type computes for the same particles: a lattice squeezed uniformly
// (u = -c r, div u = -2c) and 1 % denser than rho0.  In still water
// (u = 0) it corrects no density error at all, which mixed does.
#include "dynamics/PressureSource.hpp"
#include "TestModel.hpp"
#include "TwoDimensionalScene.hpp"
#include "dictionary/Dictionary.hpp"
#include "dynamics/DensitySummation.hpp"
#include "dynamics/FreeSurfaceDetector.hpp"
#include "neighbourhood/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace isph;

namespace
{
// The source an sphSchemes entry selects (over a density-threshold surface).
std::unique_ptr<PressureSource> newSource(const std::string& entry, const SphModel& m)
{
    const Dictionary d =
        Dictionary::readString("FoamFile { object sphSchemes; }\n" + entry, "system/sphSchemes");
    const DensityThresholdDetector surface(0.99, m.rho0);
    return PressureSource::New(d, m, surface);
}

std::vector<scalar> sourceOf(const std::string& entry, const ParticleSet& p,
                             const NeighbourList& nl, const SphModel& m, scalar dt)
{
    std::vector<scalar> s;
    newSource(entry, m)->compute(p, nl, m, dt, s);
    return s;
}

// n x n fluid particles of spacing dx centred on the origin, moving at
// u = -c r, of density rho0 (1 + error).
ParticleSet squareLattice(const SphModel& m, scalar dx, int n, scalar c, scalar error)
{
    ParticleSet p;
    p.spacing = dx;
    label id = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
        {
            Vector r = Vector::Zero();
            r[0] = (i - 0.5 * (n - 1)) * dx;
            r[1] = (j - 0.5 * (n - 1)) * dx;
            p.add(r, ParticleType::fluid, id++, Vector(-c * r), 0, m.rho0 * (1 + error));
        }
    return p;
}

// The squeezed lattice of the tests below: 20 x 20 particles moving at
// u = -c r (div u = -2c) and 1 % denser than rho0, with its neighbour list.
struct SqueezedLattice
{
    static constexpr scalar dx = 0.02, c = 0.5, dt = 1e-3, error = 0.01;
    SphModel m = isph::test::latticeModel(dx);
    ParticleSet p = squareLattice(m, dx, 20, c, error);
    NeighbourList nl;
    SqueezedLattice() { nl.build(p, m.kernel.radius()); }
    std::vector<scalar> source(const std::string& entry) const
    {
        return sourceOf(entry, p, nl, m, dt);
    }
    // Calls f(a) for each particle with a full support; returns how many.
    template <class F> int forFullSupport(F f) const
    {
        int n = 0;
        for (std::size_t a = 0; a < p.size(); ++a)
            if (p.position[a].norm() <= 0.1)
            {
                f(a);
                ++n;
            }
        return n;
    }
};
} // namespace

TEST(PressureSource, ErrorCompensatingWeighsEachTermByTheOther)
{
    ISPH_TWO_DIMENSIONAL_SCENE("a plane lattice of particles");
    SqueezedLattice l;
    const scalar c = l.c, dt = l.dt, error = l.error;
    const std::vector<scalar> divergence =
        l.source("pressureSource { type velocityDivergence; }"); // -div u* / dt
    const std::vector<scalar> ecs = l.source("pressureSource { type errorCompensating; }");
    const int checked = l.forFullSupport(
        [&](std::size_t a)
        {
            const scalar rate = -divergence[a] * dt * dt;      // dt div u*
            EXPECT_NEAR(rate, -2 * c * dt, 0.02 * 2 * c * dt); // the squeeze, div u = -2c
            const scalar expected =
                std::abs(rate) * error / (dt * dt) - (1 + error) * rate / (dt * dt);
            EXPECT_NEAR(ecs[a], expected, 1e-9 * std::abs(expected));
        });
    EXPECT_GT(checked, 20);

    for (Vector& u : l.p.velocity)
        u = Vector::Zero();
    for (const scalar s : l.source("pressureSource { type errorCompensating; }"))
        EXPECT_EQ(s, 0);
    const std::vector<scalar> mixed = l.source("pressureSource { type mixed; }");
    EXPECT_NEAR(mixed[0], 0.05 * error / (dt * dt), 1e-9 / (dt * dt));
}

// mixed with stepAveraging: the density weight is densityWeight dt / dtMean,
// so the rate at which the density term asks the flow to relieve the error,
// source x dt = weight error / dt, stays what it was when the step is cut by
// 5 % (with the weight per step it rises by 1 / 0.95), and the weight
// returns to densityWeight once the mean has followed the step.
TEST(PressureSource, StepAveragingKeepsTheDensityRelaxationRateAcrossAStepCut)
{
    ISPH_TWO_DIMENSIONAL_SCENE("a plane lattice of particles");
    const scalar dx = 0.02, error = 0.01, dt = 1e-3;
    const SphModel m = isph::test::latticeModel(dx);
    ParticleSet p = squareLattice(m, dx, 10, 0, error);
    NeighbourList nl;
    nl.build(p, m.kernel.radius());
    const auto averaged =
        newSource("pressureSource { type mixed; densityWeight 0.1; stepAveraging 10; }", m);
    const auto perStep = newSource("pressureSource { type mixed; densityWeight 0.1; }", m);
    std::vector<scalar> s;
    const auto rate = [&](PressureSource& model, scalar step)
    {
        model.compute(p, nl, m, step, s);
        return s[55] * step; // weight x error / step (particle 55 has a full support)
    };
    for (int k = 0; k < 30; ++k)
    {
        EXPECT_NEAR(rate(*averaged, dt), 0.1 * error / dt, 1e-9 * 0.1 * error / dt);
        rate(*perStep, dt);
    }
    const scalar cut = 0.95 * dt;
    EXPECT_NEAR(rate(*averaged, cut), 0.1 * error / dt, 1e-9 * 0.1 * error / dt);
    EXPECT_NEAR(rate(*perStep, cut), 0.1 * error / cut, 1e-9 * 0.1 * error / cut);
    for (int k = 0; k < 200; ++k)
        rate(*averaged, cut);
    EXPECT_NEAR(rate(*averaged, cut), 0.1 * error / cut, 1e-6 * 0.1 * error / cut);

    try
    {
        newSource("pressureSource { type mixed; stepAveraging 0.5; }", m);
        ADD_FAILURE() << "stepAveraging 0.5 was accepted";
    }
    catch (const std::exception& e)
    {
        EXPECT_NE(std::string(e.what()).find("stepAveraging"), std::string::npos) << e.what();
    }
}

// mixed with divergenceWeight: only the divergence term is scaled, so that
// with densityWeight w and divergenceWeight 1 - w the source blends the
// divergence-free and the density-invariant ones (the lattice squeezed and
// 1 % dense, as above).  A weight outside (0, 1] is refused by name.
TEST(PressureSource, DivergenceWeightScalesTheDivergenceTermOnly)
{
    ISPH_TWO_DIMENSIONAL_SCENE("a plane lattice of particles");
    const SqueezedLattice l;
    const scalar dt = l.dt, error = l.error;
    const SphModel& m = l.m;
    const std::vector<scalar> divergence = l.source("pressureSource { type velocityDivergence; }");
    const std::vector<scalar> blended =
        l.source("pressureSource { type mixed; densityWeight 0.1; divergenceWeight 0.9; }");
    const int checked = l.forFullSupport(
        [&](std::size_t a)
        {
            const scalar expected = 0.1 * error / (dt * dt) + 0.9 * divergence[a];
            EXPECT_NEAR(blended[a], expected, 1e-9 * std::abs(expected));
            // divergenceWeight 1 would differ by 0.1 div: a tenth of the source
            EXPECT_GT(std::abs(0.1 * divergence[a]), 0.05 * std::abs(expected));
        });
    EXPECT_GT(checked, 20);

    for (const char* bad : {"0", "1.5"})
    {
        try
        {
            newSource(std::string("pressureSource { type mixed; divergenceWeight ") + bad + "; }",
                      m);
            ADD_FAILURE() << "divergenceWeight " << bad << " was accepted";
        }
        catch (const std::exception& e)
        {
            EXPECT_NE(std::string(e.what()).find("divergenceWeight"), std::string::npos)
                << e.what();
        }
    }
}

// wallVelocity (mixed): a film of water 4 rows thick sliding at U along a
// flat wall (a wall row and two dummy rows under it), ending at x = 0; the
// wall particles beyond the film are dry (flagged free-surface).  With the
// wall particles at rest in their own divergence, the wet wall particles
// near the film's end see water arriving from one side only and nothing
// leaving on the other: a compression of order U / dx that the uniform
// film does not have (what makes a film running up a wall kick each wall
// particle it wets; docs/pressure.md): measured 0.108 U / (dx dt), bound
// 0.05.  With the fluid's tangential
// velocity as theirs the uniform film has no divergence anywhere; under the
// film's middle the three choices agree, and tangentialAtContactLine
// changes only the wall particles with a free-surface particle in their
// support.
TEST(PressureSource, WallVelocityTangentialRemovesTheFilmEndsCompression)
{
    ISPH_TWO_DIMENSIONAL_SCENE("a plane wall under a film");
    const scalar dx = 0.02, U = 1.0, dt = 1e-3;
    const SphModel m = isph::test::latticeModel(dx);
    ParticleSet p;
    p.spacing = dx;
    label id = 0;
    // A point of the scene's plane (built in any dimension; the test runs in 2D).
    const auto at = [](scalar x, scalar y)
    {
        Vector r = Vector::Zero();
        r[0] = x;
        r[1] = y;
        return r;
    };
    const int length = 30; // the film over -30 dx < x < 0, the wall over -40 dx < x < 10 dx
    for (int i = -length; i < 0; ++i)
        for (int j = 0; j < 4; ++j)
        {
            const std::size_t k = p.size();
            p.add(at((i + 0.5) * dx, (j + 0.5) * dx), ParticleType::fluid, id++, at(U, 0), 0,
                  m.rho0);
            p.freeSurface[k] = j == 3 || i == -1;
        }
    for (int i = -length - 10; i < 10; ++i)
        for (int j = 0; j < 3; ++j)
        {
            const std::size_t k = p.size();
            p.add(at((i + 0.5) * dx, -(j + 0.5) * dx),
                  j == 0 ? ParticleType::wall : ParticleType::dummy, id++, Vector::Zero(), 0,
                  m.rho0);
            if (j == 0)
                p.freeSurface[k] = i >= 0 || i < -length; // dry beyond the film
        }
    NeighbourList nl;
    nl.build(p, m.kernel.radius()); // sorts the particles by cell
    const auto source = [&](const std::string& wall)
    {
        return sourceOf("pressureSource { type mixed; densityWeight 0; wallVelocity " + wall +
                            "; }",
                        p, nl, m, dt);
    };
    const std::vector<scalar> zero = source("zero"), tangential = source("tangential"),
                              contact = source("tangentialAtContactLine");
    const scalar scale = U / (dx * dt); // the source of a divergence of U / dx
    scalar largestAtEnd = 0;
    for (std::size_t k = 0; k < p.size(); ++k)
    {
        if (p.type[k] != static_cast<std::uint8_t>(ParticleType::wall))
            continue;
        const scalar x = p.position[k][0];
        if (p.freeSurface[k])
            continue; // a dry wall particle: no equation
        EXPECT_NEAR(tangential[k], 0, 1e-9 * scale) << "x = " << x;
        if (x < -10 * dx && x > -(length - 10) * dx)
        {
            // under the middle of the film
            EXPECT_NEAR(zero[k], 0, 1e-9 * scale) << "x = " << x;
            EXPECT_EQ(contact[k], zero[k]) << "x = " << x;
        }
        if (x > -3 * dx)
        {
            largestAtEnd = std::max(largestAtEnd, std::abs(zero[k]));
            EXPECT_NEAR(contact[k], 0, 1e-9 * scale) << "x = " << x;
        }
    }
    EXPECT_GT(largestAtEnd, 0.05 * scale)
        << "the film's end is not compressed with the wall at rest";

    try
    {
        source("slip");
        ADD_FAILURE() << "wallVelocity slip was accepted";
    }
    catch (const std::exception& e)
    {
        EXPECT_NE(std::string(e.what()).find("wallVelocity"), std::string::npos) << e.what();
    }
}
