// The discrete operators of the projection on a regular lattice, in the
// interior (particles at least one kernel radius from the lattice edge):
//  - the pressure Poisson matrix applied to P = x^2 + y^2 gives
//    -lap(P)/rho0 = -2 dim / rho0 within 2% (the Cummins-Rudman Laplacian is
//    first-order consistent; measured error on this lattice ~0.5%);
//  - the symmetric gradient of a linear P gives grad(P)/rho0 within 1.5%
//    (measured 1.06% at h/dx = 1.3: the cubic spline's lattice gradient
//    identity error, see KernelTest);
//  - the summation density is rho0 and no interior particle is flagged as
//    free surface, while the lattice's edge rows are.
#include "TestModel.hpp"
#include "TwoDimensionalScene.hpp"
#include "dynamics/DensitySummation.hpp"
#include "dynamics/FreeSurfaceDetector.hpp"
#include "dynamics/PressureGradient.hpp"
#include "dynamics/SphModel.hpp"
#include "neighbourhood/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"
#include "pressure/PressurePoissonEquation.hpp"

#include <gtest/gtest.h>

using namespace isph;

namespace
{
struct Lattice
{
    SphModel model;
    ParticleSet particles;
    NeighbourList neighbours;
    int n = 30;

    explicit Lattice(scalar ratio = 1.3)
    {
        const scalar dx = 0.02;
        model.spacing = dx;
        model.rho0 = 1000;
        model.kernel = SmoothingKernel(SmoothingKernel::Type::cubicSpline, ratio * dx);
        model.mass = latticeParticleMass(model.kernel, dx, model.rho0);
        particles.spacing = dx;
        label id = 0;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
            {
                Vector r = Vector::Zero();
                r[0] = (i + 0.5) * dx;
                r[1] = (j + 0.5) * dx;
                particles.add(r, ParticleType::fluid, id++, Vector::Zero(), 0, model.rho0);
            }
        neighbours.build(particles, model.kernel.radius());
        computeSummationDensity(particles, neighbours, model);
    }

    // Far enough from the lattice's edge that the particle and all its
    // neighbours have a full support.
    bool interior(std::size_t i) const
    {
        const scalar margin = 2 * model.kernel.radius() + 1e-9;
        const scalar L = n * model.spacing;
        for (int d = 0; d < dim; ++d)
        {
            const scalar x = particles.position[i][d];
            if (x < margin || x > L - margin)
                return false;
        }
        return true;
    }
};
} // namespace

TEST(Operators, DensityIsExactInsideAndLowAtTheSurface)
{
    ISPH_TWO_DIMENSIONAL_SCENE("a plane lattice of particles");
    Lattice lat;
    DensityThresholdDetector detector(0.99, lat.model.rho0);
    detector.detect(lat.particles, lat.neighbours);
    std::size_t interiorCount = 0;
    for (std::size_t i = 0; i < lat.particles.size(); ++i)
    {
        if (lat.interior(i))
        {
            ++interiorCount;
            // (neighbours of interior particles are far enough in to be exact too)
            EXPECT_NEAR(lat.particles.density[i], 1000.0, 1e-6);
            EXPECT_EQ(lat.particles.freeSurface[i], 0);
        }
        const Vector& r = lat.particles.position[i];
        if (r.minCoeff() < lat.model.spacing) // the outermost row
            EXPECT_EQ(lat.particles.freeSurface[i], 1);
    }
    EXPECT_GT(interiorCount, 200u);
}

TEST(Operators, PoissonMatrixIsTheLaplacianOfAQuadratic)
{
    ISPH_TWO_DIMENSIONAL_SCENE("a plane lattice of particles");
    Lattice lat;
    DensityThresholdDetector(0.99, lat.model.rho0).detect(lat.particles, lat.neighbours);
    auto& p = lat.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
        p.pressure[i] = p.position[i].squaredNorm();
    PressurePoissonEquation ppe;
    isph::test::assemblePaperEquation(ppe, p, lat.neighbours, lat.model, 1e-3);
    const SparseMatrix& A = ppe.matrix();
    EXPECT_NEAR((A - SparseMatrix(A.transpose())).norm(), 0.0, 1e-12 * A.norm());

    // A * P over the unknowns (free-surface particles enter with P = 0, so
    // use only rows whose whole support is made of unknowns).
    const ScalarField x = ppe.solution(); // the initial guess: the current P
    const ScalarField Ax = A * x;
    const scalar expected = -2.0 * dim / lat.model.rho0;
    int checked = 0;
    for (std::size_t i = 0, k = 0; i < p.size(); ++i)
    {
        if (p.freeSurface[i])
            continue;
        const scalar L = lat.n * lat.model.spacing;
        const scalar margin = 2 * lat.model.kernel.radius() + 1e-9;
        const Vector& r = p.position[i];
        if (r.minCoeff() > margin && r.maxCoeff() < L - margin)
        {
            EXPECT_NEAR(Ax[static_cast<Eigen::Index>(k)], expected, 0.02 * std::abs(expected));
            ++checked;
        }
        ++k;
    }
    EXPECT_GT(checked, 100);
}

TEST(Operators, SymmetricGradientOfALinearField)
{
    ISPH_TWO_DIMENSIONAL_SCENE("a plane lattice of particles");
    Lattice lat;
    auto& p = lat.particles;
    Vector slope = Vector::Zero();
    slope[0] = 3000;
    slope[1] = -9810;
    for (std::size_t i = 0; i < p.size(); ++i)
        p.pressure[i] = 5e4 + slope.dot(p.position[i]);
    std::vector<Vector> grad;
    computePressureGradient(p, lat.neighbours, lat.model, grad);
    int checked = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (!lat.interior(i))
            continue;
        const Vector expected = slope / lat.model.rho0;
        EXPECT_NEAR((grad[i] - expected).norm(), 0.0, 0.015 * expected.norm());
        ++checked;
    }
    EXPECT_GT(checked, 200);
}
