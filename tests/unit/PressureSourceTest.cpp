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
std::vector<scalar> sourceOf(const std::string& entry, const ParticleSet& p,
                             const NeighbourList& nl, const SphModel& m, scalar dt)
{
    const Dictionary d =
        Dictionary::readString("FoamFile { object sphSchemes; }\n" + entry, "system/sphSchemes");
    const DensityThresholdDetector surface(0.99, m.rho0);
    std::vector<scalar> s;
    PressureSource::New(d, m, surface)->compute(p, nl, m, dt, s);
    return s;
}
} // namespace

TEST(PressureSource, ErrorCompensatingWeighsEachTermByTheOther)
{
    ISPH_TWO_DIMENSIONAL_SCENE("a plane lattice of particles");
    const scalar dx = 0.02, c = 0.5, dt = 1e-3, error = 0.01;
    const SphModel m = isph::test::latticeModel(dx);
    ParticleSet p;
    p.spacing = dx;
    label id = 0;
    for (int i = 0; i < 20; ++i)
        for (int j = 0; j < 20; ++j)
        {
            Vector r = Vector::Zero();
            r[0] = (i - 9.5) * dx;
            r[1] = (j - 9.5) * dx;
            p.add(r, ParticleType::fluid, id++, Vector(-c * r), 0, m.rho0 * (1 + error));
        }
    NeighbourList nl;
    nl.build(p, m.kernel.radius());
    const std::vector<scalar> divergence =
        sourceOf("pressureSource { type velocityDivergence; }", p, nl, m, dt); // -div u* / dt
    const std::vector<scalar> ecs =
        sourceOf("pressureSource { type errorCompensating; }", p, nl, m, dt);
    int checked = 0;
    for (std::size_t a = 0; a < p.size(); ++a)
    {
        if (p.position[a].norm() > 0.1)
            continue;                                      // a full support
        const scalar rate = -divergence[a] * dt * dt;      // dt div u*
        EXPECT_NEAR(rate, -2 * c * dt, 0.02 * 2 * c * dt); // the squeeze, div u = -2c
        const scalar expected = std::abs(rate) * error / (dt * dt) - (1 + error) * rate / (dt * dt);
        EXPECT_NEAR(ecs[a], expected, 1e-9 * std::abs(expected));
        ++checked;
    }
    EXPECT_GT(checked, 20);

    for (Vector& u : p.velocity)
        u = Vector::Zero();
    for (const scalar s : sourceOf("pressureSource { type errorCompensating; }", p, nl, m, dt))
        EXPECT_EQ(s, 0);
    const std::vector<scalar> mixed = sourceOf("pressureSource { type mixed; }", p, nl, m, dt);
    EXPECT_NEAR(mixed[0], 0.05 * error / (dt * dt), 1e-9 / (dt * dt));
}
