// The wall-force sampler (postProcessing/WallForces): against the solver's
// own operators (pressure gradient, viscous term, friction law, wall function), in any
// dimension; the same on one and two threads; a selection's parts add up.
#include "LatticeTank.hpp"
#include "dynamics/PressureGradient.hpp"
#include "dynamics/SphModel.hpp"
#include "dynamics/SurfacePressureGradient.hpp"
#include "dynamics/ViscousAcceleration.hpp"
#include "neighbourhood/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"
#include "postProcessing/WallForces.hpp"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <omp.h>

#include <array>
#include <random>

using namespace isph;
using isph::test::tankBlock;
using isph::test::wendlandModel;

namespace
{
std::vector<std::uint8_t> allSolids(const ParticleSet& p)
{
    std::vector<std::uint8_t> s(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
        s[i] = !isFluid(p.type[i]);
    return s;
}

// Random pressures (5000 +- 3000 Pa) and densities (rho0 +- 2 %) on every
// particle, the fluid's positions moved by up to 0.2 dx, and with
// `velocities` its velocities in (-1, 1) m/s.
void randomise(ParticleSet& p, const SphModel& m, unsigned seed, bool velocities)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<scalar> unit(-1, 1);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        p.pressure[i] = 5000 + 3000 * unit(random);
        p.density[i] = m.rho0 * (1 + 0.02 * unit(random));
        if (isFluid(p.type[i]))
            for (int d = 0; d < dim; ++d)
            {
                if (velocities)
                    p.velocity[i][d] = unit(random);
                p.position[i][d] += 0.2 * m.spacing * unit(random);
            }
    }
}

scalar relativeDifference(const Vector& a, const Vector& b)
{
    return (a - b).norm() / std::max(b.norm(), 1e-300);
}
} // namespace

// Summed over every solid particle, the force the walls receive is what the
// fluid receives from them with the opposite sign; the fluid-fluid pairs of
// the solver's operators cancel, so the sum over the fluid of m times the
// solver's grad(P)/rho, viscous acceleration and friction acceleration is
// minus the sampled force, for any pressure, density and velocity, and
// after the solver has reordered the particles.  Exact to round-off.
TEST(WallForceSampler, IsMinusWhatTheSolversOperatorsGiveTheFluid)
{
    const scalar dx = 0.02;
    const SphModel m = wendlandModel(dx);
    ParticleSet p = tankBlock(dx, {12, 9, 5}, 3, m);
    randomise(p, m, 7, true);
    const WallForceSampler sampler(p, WallForceSampler::weights(allSolids(p)), m.kernel);
    NeighbourList nl;
    nl.build(p, 1.1 * m.kernel.radius()); // reorders p by cell
    const scalar nu = 1e-3;

    std::vector<Vector> grad, viscous(p.size(), Vector::Zero()), friction(p.size(), Vector::Zero()),
        lawOfTheWall(p.size(), Vector::Zero());
    computePressureGradient(p, nl, m, grad);
    addViscousAcceleration(p, nl, m, nu, viscous, WallShear::noSlip);
    addWallFriction(p, nl, m, WallShearModel{WallShear::friction, 0.005, {}}, 1e-6, friction);
    addWallFriction(p, nl, m, WallShearModel{WallShear::wallFunction, 0, {}}, nu, lawOfTheWall);
    Vector fluidPressure = Vector::Zero(), fluidViscous = Vector::Zero(),
           fluidFriction = Vector::Zero(), fluidLawOfTheWall = Vector::Zero();
    for (std::size_t a = 0; a < p.size(); ++a)
    {
        if (!isFluid(p.type[a]))
            continue;
        fluidPressure += m.mass * grad[a]; // grad(P)/rho: the force is -m grad(P)/rho
        fluidViscous += m.mass * viscous[a];
        fluidFriction += m.mass * friction[a];
        fluidLawOfTheWall += m.mass * lawOfTheWall[a];
    }

    WallForceTerms terms{m.mass, m.eta2(), nu, WallViscousTerm::noSlip, 0, dx};
    const WallForce f = sampler.sample(p, terms);
    EXPECT_GT(f.pressure.norm(), 1.0);
    EXPECT_LT(relativeDifference(f.pressure, fluidPressure), 1e-10) << f.pressure.transpose();
    EXPECT_LT(relativeDifference(f.viscous, -fluidViscous), 1e-10) << f.viscous.transpose();

    terms.wall = WallViscousTerm::friction;
    terms.frictionCoefficient = 0.005;
    const WallForce withFriction = sampler.sample(p, terms);
    EXPECT_LT(relativeDifference(withFriction.viscous, -fluidFriction), 1e-10);
    EXPECT_LT(relativeDifference(withFriction.pressure, f.pressure), 1e-14);

    terms.wall = WallViscousTerm::wallFunction;
    const WallForce withWallFunction = sampler.sample(p, terms);
    EXPECT_GT(fluidLawOfTheWall.norm(), 0);
    EXPECT_LT(relativeDifference(withWallFunction.viscous, -fluidLawOfTheWall), 1e-10);

    terms.wall = WallViscousTerm::slip;
    EXPECT_EQ(sampler.sample(p, terms).viscous, Vector::Zero());
    terms.wall = WallViscousTerm::noSlip;
    terms.nu = 0;
    EXPECT_EQ(sampler.sample(p, terms).viscous, Vector::Zero());
}

TEST(WallForceSampler, TheSameOnOneAndTwoThreadsAndSplitsBySelection)
{
    const scalar dx = 0.02;
    const SphModel m = wendlandModel(dx);
    ParticleSet p = tankBlock(dx, {10, 8, 4}, 3, m);
    for (std::size_t i = 0; i < p.size(); ++i)
        p.pressure[i] = 1000 + 500 * p.position[i][1];
    std::vector<std::uint8_t> left(p.size()), floor(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        left[i] = !isFluid(p.type[i]) && p.position[i][0] < 0 && p.position[i][1] > 0;
        floor[i] = !isFluid(p.type[i]) && !left[i];
    }
    const WallForceTerms terms{m.mass, m.eta2(), 0, WallViscousTerm::noSlip, 0, dx};
    omp_set_num_threads(1);
    const Vector one = WallForceSampler(p, WallForceSampler::weights(allSolids(p)), m.kernel)
                           .sample(p, terms)
                           .pressure;
    omp_set_num_threads(2);
    const Vector two = WallForceSampler(p, WallForceSampler::weights(allSolids(p)), m.kernel)
                           .sample(p, terms)
                           .pressure;
    omp_set_num_threads(1);
    EXPECT_LT(relativeDifference(one, two), 1e-12);
    const Vector l =
        WallForceSampler(p, WallForceSampler::weights(left), m.kernel).sample(p, terms).pressure;
    const Vector f =
        WallForceSampler(p, WallForceSampler::weights(floor), m.kernel).sample(p, terms).pressure;
    EXPECT_LT(relativeDifference(l + f, one), 1e-12);
    EXPECT_LT(l[0], 0); // the fluid pushes the left wall to -x
    EXPECT_LT(f[1], 0); // and the floor down
}

// With the gradient corrected on every fluid particle, each fluid particle
// gives the walls its pairs with its own L_a = K_a^-1, K_a over all its
// neighbours as the solver forms it (dynamics/SurfacePressureGradient's
// differenceSums): against that sum formed here from the solver's K_a,
// for a jittered tank with random pressures and a column of water standing
// above the side wall's top, past the sampler's grid of solid particles
// (its neighbours there complete the K_a of the particles by the wall's
// top).  Exact to round-off.
TEST(WallForceSampler, CorrectedPairsUseTheSolversCorrectionMatrix)
{
    const scalar dx = 0.02;
    const SphModel m = wendlandModel(dx);
    const std::array<int, 3> n{12, 9, 5};
    ParticleSet p = tankBlock(dx, n, 3, m);
    label id = static_cast<label>(p.size());
    for (int k = 0; k < (dim == 3 ? n[2] : 1); ++k)
        for (int j = n[1]; j < n[1] + 10; ++j)
            for (int i = 0; i < 4; ++i)
            {
                Vector r = Vector::Zero();
                r[0] = (i + 0.5) * dx;
                r[1] = (j + 0.5) * dx;
                if (dim == 3)
                    r[dim - 1] = (k + 0.5) * dx;
                p.add(r, ParticleType::fluid, id++, Vector::Zero(), 0, m.rho0);
            }
    randomise(p, m, 11, false);
    const WallForceSampler sampler(p, WallForceSampler::weights(allSolids(p)), m.kernel);
    NeighbourList nl;
    nl.build(p, 1.1 * m.kernel.radius()); // reorders p by cell
    const scalar r2max = m.kernel.radius() * m.kernel.radius();
    Vector expected = Vector::Zero();
    for (std::size_t a = 0; a < p.size(); ++a)
    {
        if (!isFluid(p.type[a]))
            continue;
        const DifferenceSums s = differenceSums(p, nl, m, a);
        // The solver's rule: too sparse a support keeps the uncorrected form.
        using Matrix = Eigen::Matrix<scalar, dim, dim>;
        const Matrix L =
            std::abs(s.K.determinant()) > 0.05 ? Matrix(s.K.inverse()) : Matrix::Identity();
        for (const std::int32_t* it = nl.begin(a); it != nl.end(a); ++it)
        {
            const auto b = static_cast<std::size_t>(*it);
            const Vector rab = p.position[a] - p.position[b];
            const scalar r2 = rab.squaredNorm();
            if (isFluid(p.type[b]) || r2 >= r2max || r2 == 0)
                continue;
            expected += (m.mass * m.mass / p.density[b] * (p.pressure[a] + p.pressure[b]) / m.rho0 *
                         m.kernel.gradientFactor(std::sqrt(r2))) *
                        (L * rab);
        }
    }
    WallForceTerms terms{m.mass, m.eta2(), 0, WallViscousTerm::slip, 0, dx};
    terms.corrected = CorrectedGradient::all;
    terms.rho0 = m.rho0;
    const WallForce f = sampler.sample(p, terms);
    EXPECT_GT(f.pressure.norm(), 1.0);
    EXPECT_LT(relativeDifference(f.pressure, expected), 1e-10)
        << f.pressure.transpose() << " against " << expected.transpose();
    // The symmetric pairs differ from these by the lattice's factor and more.
    terms.corrected = CorrectedGradient::none;
    EXPECT_GT(relativeDifference(sampler.sample(p, terms).pressure, expected), 1e-3);
}
