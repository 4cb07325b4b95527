// The kernels' normalisation and gradients, the properties every SPH operator
// leans on.  A regular lattice reproduces the continuous integrals only to
// the kernel's lattice-sum error, which depends on h/dx.  Measured here
// (|sum dx^2 W - 1|, |I + sum V r (x) gradW|):
//   cubic spline h/dx = 1.3: 4e-4, 1.5e-2   h/dx = 1.5: 3.4e-3, 9.5e-3   h/dx = 2: 3e-4, 1e-3
//   Wendland C2  h/dx = 1.3: 1.0e-2, 3.7e-2 h/dx = 1.5: 5.1e-3, 3.7e-3   h/dx = 2: 1.2e-3, 1.1e-3
// so the tests hold each case to a bound just above its measured error: a
// change to a kernel's formula or normalisation breaks them.  (The solver's
// particle mass removes the summation error: see LatticeMassMakes...)
#include "TwoDimensionalScene.hpp"
#include "dynamics/SphModel.hpp"
#include "kernels/SmoothingKernel.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

using namespace isph;

namespace
{
// Every point of the lattice of spacing dx within reach of the origin (in
// dim dimensions), and the volume a point stands for.
template <class F> void forLattice(scalar dx, scalar reach, F&& f)
{
    const int k = static_cast<int>(std::ceil(reach / dx)) + 1;
    std::array<int, dim> index;
    index.fill(-k);
    for (;;)
    {
        Vector r = Vector::Zero();
        for (int d = 0; d < dim; ++d)
            r[d] = index[d] * dx;
        f(r);
        int d = 0;
        while (d < dim && ++index[d] > k)
            index[d++] = -k;
        if (d == dim)
            return;
    }
}

scalar cellVolume(scalar dx)
{
    return std::pow(dx, dim);
}

// (kernel, h/dx, bound on the lattice sum error, bound on the gradient identity error)
class KernelParam
    : public ::testing::TestWithParam<std::tuple<SmoothingKernel::Type, double, double, double>>
{
};
} // namespace

TEST_P(KernelParam, LatticeSumOfVolumeTimesWIsOne)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the bounds are the 2D lattice's errors");
    const auto [type, ratio, sumBound, gradBound] = GetParam();
    const scalar dx = 0.02;
    const SmoothingKernel W(type, ratio * dx);
    scalar sum = 0;
    forLattice(dx, W.radius(), [&](const Vector& r) { sum += cellVolume(dx) * W.W(r.norm()); });
    EXPECT_NEAR(sum, 1.0, sumBound);
    (void)gradBound;
}

TEST_P(KernelParam, ContinuousIntegralIsOne)
{
    const auto [type, ratio, sumBound, gradBound] = GetParam();
    const SmoothingKernel W(type, 1.0);
    // A fine quadrature of the integral of W over the plane (the space in 3D,
    // coarser there to stay fast): the normalisation of the build's dimension.
    const scalar dx = dim == 2 ? 0.01 : 0.02;
    scalar sum = 0;
    forLattice(dx, W.radius(), [&](const Vector& r) { sum += cellVolume(dx) * W.W(r.norm()); });
    EXPECT_NEAR(sum, 1.0, 1e-5);
    (void)ratio, (void)sumBound, (void)gradBound;
}

TEST_P(KernelParam, DerivativeMatchesFiniteDifferenceAndVanishesAtSupport)
{
    const auto [type, ratio, sumBound, gradBound] = GetParam();
    const SmoothingKernel W(type, 0.7);
    for (scalar r = 0.01; r < W.radius(); r += 0.013)
    {
        const scalar e = 1e-6;
        const scalar fd = (W.W(r + e) - W.W(r - e)) / (2 * e);
        EXPECT_NEAR(W.dWdr(r), fd, 1e-6 * (1 + std::abs(fd))) << "r = " << r;
        EXPECT_LE(W.dWdr(r), 0.0);
    }
    EXPECT_EQ(W.W(W.radius()), 0.0);
    EXPECT_EQ(W.dWdr(W.radius() * 1.01), 0.0);
    (void)ratio, (void)sumBound, (void)gradBound;
}

TEST_P(KernelParam, GradientReproducesTheIdentity)
{
    // -sum_b V_b (r_a - r_b) (x) grad W_ab = I on a full lattice: the gradient
    // of a linear field is exact to the lattice-sum error.
    ISPH_TWO_DIMENSIONAL_SCENE("the bounds are the 2D lattice's errors");
    const auto [type, ratio, sumBound, gradBound] = GetParam();
    const scalar dx = 0.02;
    const SmoothingKernel W(type, ratio * dx);
    (void)sumBound;
    Eigen::Matrix<scalar, dim, dim> M = Eigen::Matrix<scalar, dim, dim>::Zero();
    Vector sumGrad = Vector::Zero();
    forLattice(dx, W.radius(),
               [&](const Vector& rb)
               {
                   const Vector rab = -rb;
                   const Vector g = W.gradW(rab, rab.norm());
                   M -= cellVolume(dx) * rab * g.transpose();
                   sumGrad += g;
               });
    EXPECT_NEAR((M - Eigen::Matrix<scalar, dim, dim>::Identity()).norm(), 0.0, gradBound);
    EXPECT_NEAR(sumGrad.norm(), 0.0, 1e-9);
}

using K = SmoothingKernel::Type;
INSTANTIATE_TEST_SUITE_P(Kernels, KernelParam,
                         ::testing::Values(std::make_tuple(K::cubicSpline, 1.3, 1e-3, 2e-2),
                                           std::make_tuple(K::cubicSpline, 1.5, 4e-3, 1.2e-2),
                                           std::make_tuple(K::cubicSpline, 2.0, 1e-3, 2e-3),
                                           std::make_tuple(K::wendlandC2, 1.3, 1.2e-2, 4e-2),
                                           std::make_tuple(K::wendlandC2, 1.5, 6e-3, 5e-3),
                                           std::make_tuple(K::wendlandC2, 2.0, 2e-3, 1.5e-3)));

TEST(Kernel, LatticeMassMakesInteriorDensityExact)
{
    const scalar dx = 0.02;
    const SmoothingKernel W(SmoothingKernel::Type::cubicSpline, 1.3 * dx);
    const scalar m = latticeParticleMass(W, dx, 1000);
    scalar rho = 0;
    forLattice(dx, W.radius(), [&](const Vector& r) { rho += m * W.W(r.norm()); });
    EXPECT_NEAR(rho, 1000.0, 1e-9);
    // The mass differs from rho0 dx^dim by the lattice-sum error (3D: 2.7e-3).
    const scalar volume = cellVolume(dx);
    EXPECT_NEAR(m, 1000 * volume, 1000 * volume * (dim == 2 ? 1e-3 : 3e-3));
}

TEST(Kernel, UnknownNameIsAnError)
{
    EXPECT_THROW(SmoothingKernel::typeFromName("gaussian"), std::runtime_error);
    EXPECT_EQ(SmoothingKernel::typeFromName("wendlandC2"), SmoothingKernel::Type::wendlandC2);
}

// gradientFactor is dW/dr / r, written without the division where it can be.
TEST(Kernel, GradientFactorIsTheDerivativeOverR)
{
    for (const auto type : {SmoothingKernel::Type::cubicSpline, SmoothingKernel::Type::wendlandC2})
    {
        const SmoothingKernel k(type, 0.013);
        for (int i = 1; i <= 400; ++i)
        {
            const scalar r = k.radius() * i / 401.0;
            EXPECT_NEAR(k.gradientFactor(r), k.dWdr(r) / r,
                        1e-12 * std::abs(k.dWdr(r) / r) + 1e-300)
                << SmoothingKernel::name(type) << " r/h = " << r / k.h();
        }
        EXPECT_EQ(k.gradientFactor(k.radius() * 1.01), 0.0);
    }
}

// kernel { gradient latticeNormalised; }: with each lattice point standing
// for latticeParticleMass's volume 1 / sum W, the unscaled derivative's
// moment matrix is I times a factor of the kernel, h/dx and dimension
// (cubic spline h/dx = 1.3: 1.0106 in 2D, 0.9962 in 3D; Wendland C2
// h/dx = 1.5: 0.9923 and 0.9975), which the normalised one divides out: it
// differentiates a linear field exactly.  W is not touched.
TEST(Kernel, LatticeNormalisedGradientIsExactOnTheLattice)
{
    const scalar dx = 0.02;
    struct Case
    {
        SmoothingKernel::Type type;
        scalar ratio, factor2D, factor3D;
    };
    for (const Case& k : {Case{SmoothingKernel::Type::cubicSpline, 1.3, 1.0106, 0.9962},
                          Case{SmoothingKernel::Type::wendlandC2, 1.5, 0.9923, 0.9975}})
    {
        const SmoothingKernel plain(k.type, k.ratio * dx);
        const SmoothingKernel normalised = plain.latticeNormalisedGradient(dx);
        scalar sumW = 0;
        forLattice(dx, plain.radius(), [&](const Vector& r) { sumW += plain.W(r.norm()); });
        const auto moment = [&](const SmoothingKernel& W)
        {
            Eigen::Matrix<scalar, dim, dim> M = Eigen::Matrix<scalar, dim, dim>::Zero();
            forLattice(dx, W.radius(),
                       [&](const Vector& rb)
                       {
                           const Vector rab = -rb;
                           M -= rab * W.gradW(rab, rab.norm()).transpose() / sumW;
                       });
            return M;
        };
        const auto I = Eigen::Matrix<scalar, dim, dim>::Identity();
        const scalar factor = dim == 2 ? k.factor2D : k.factor3D;
        EXPECT_NEAR((moment(plain) - factor * I).norm(), 0.0, 1e-4)
            << SmoothingKernel::name(k.type);
        EXPECT_NEAR((moment(normalised) - I).norm(), 0.0, 1e-12) << SmoothingKernel::name(k.type);
        EXPECT_NEAR(normalised.gradientScale(), 1 / factor, 1e-4);
        for (scalar r = 0; r < plain.radius(); r += 0.1 * dx)
        {
            EXPECT_EQ(normalised.W(r), plain.W(r));
            EXPECT_NEAR(normalised.dWdr(r), plain.dWdr(r) / factor, 1e-4 * std::abs(plain.dWdr(r)));
        }
    }
}
