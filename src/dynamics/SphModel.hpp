#pragma once
// What every sweep needs to know about the discretisation and the fluid:
// the kernel, the particles' spacing and mass, the reference density and
// gravity.  The scheme (which free-surface test, which source, ...) is not
// here: each choice is a model of SphSchemes.  Built once by the program;
// the physics code only ever receives it.
#include "core/Types.hpp"
#include "kernels/SmoothingKernel.hpp"

namespace isph
{

struct SphModel
{
    SmoothingKernel kernel{SmoothingKernel::Type::cubicSpline, 1};
    scalar spacing = 0;        // initial particle spacing dx
    scalar mass = 0;           // particle mass (uniform)
    scalar rho0 = 1000;        // reference density
    Vector g = Vector::Zero(); // gravity

    // Regularisation of 1/r^2 in the Laplacian and viscous operators.
    scalar eta2() const { return 0.01 * kernel.h() * kernel.h(); }
};

// The particle mass that makes the summation density of a full, regular
// lattice of spacing dx exactly rho0 (rather than rho0 dx^dim, which is off
// by the kernel's lattice-sum error and would bias the free-surface test).
scalar latticeParticleMass(const SmoothingKernel& kernel, scalar spacing, scalar rho0);

} // namespace isph
