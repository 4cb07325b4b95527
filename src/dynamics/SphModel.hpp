#pragma once
// What every sweep needs to know about the discretisation and the fluid.
// Built once from the case's dictionaries by the program; the physics code
// only ever receives it.
#include "core/Types.hpp"
#include "dynamics/ParticleShifting.hpp"
#include "dynamics/WallCollision.hpp"
#include "kernels/SmoothingKernel.hpp"

namespace isph
{

struct SphModel
{
    SmoothingKernel kernel{SmoothingKernel::Type::cubicSpline, 1};
    scalar spacing = 0;             // initial particle spacing dx
    scalar mass = 0;                // particle mass (uniform)
    scalar rho0 = 1000;             // reference density
    Vector g = Vector::Zero();      // gravity
    scalar freeSurfaceRatio = 0.99; // beta: rho* < beta rho0 marks the free surface
    // > 0: the density test is confirmed by div r < this (see
    // DensityAndDivergenceDetector); 0: the density test alone.
    scalar freeSurfaceDivergence = 0;
    scalar freeSurfaceGapRatio = 0; // ... for rho* >= this rho0 only (0: any)

    // The source of the pressure Poisson equation,
    //   -div(grad P / rho) = densitySourceWeight (rho* - rho0)/(rho0 dt^2) - [div u*/dt],
    // the bracket only with divergenceSource.  The reference paper's
    // density-invariant source is weight 1 without divergence (a weight below
    // 1 relaxes it: the density error is corrected over several steps); the
    // mixed source (divergence plus a small density weight) is smoother.
    scalar densitySourceWeight = 1;
    bool divergenceSource = false;

    // Wall particles on the free surface take the pressure extrapolated from
    // their fluid neighbours instead of P = 0 (see WallPressure).
    bool dryWallExtrapolation = true;

    // The walls in the viscous term: no-slip (wall and dummy particles carry
    // u = 0) or slip (they take no part in it: no shear stress at the wall).
    bool noSlipWalls = true;

    // Free-surface particles take the kernel-gradient-corrected difference
    // form of grad P instead of the symmetric one (see SurfacePressureGradient).
    bool correctedSurfaceGradient = false;

    // Particles next to the free surface (a Dirichlet particle in their
    // support) let only compression, rho* > rho0, into the density source.
    // Their kernel is truncated, so a density deficit there (about 1% for the
    // second row with the cubic spline, h = 1.3 dx, just above beta = 0.99) is
    // the missing support, not expansion; the full source would make the PPE
    // pull the top rows together every step.
    bool compressionOnlySurfaceSource = false;

    // Particle shifting after each step (off by default).
    ShiftingSettings shifting;

    // Fluid kept at least minDistance dx from wall particles (off by default).
    WallCollisionSettings wallCollision;

    // Regularisation of 1/r^2 in the Laplacian and viscous operators.
    scalar eta2() const { return 0.01 * kernel.h() * kernel.h(); }
};

// The particle mass that makes the summation density of a full, regular
// lattice of spacing dx exactly rho0 (rather than rho0 dx^dim, which is off
// by the kernel's lattice-sum error and would bias the free-surface test).
scalar latticeParticleMass(const SmoothingKernel& kernel, scalar spacing, scalar rho0);

} // namespace isph
