#pragma once
// The discretisation the operator and solver tests share: water (rho0 1000)
// on a lattice of spacing dx, cubic spline with h = 1.3 dx (the default), the
// lattice-consistent particle mass, no gravity unless a test sets it.
#include "dictionary/Dictionary.hpp"
#include "dynamics/FreeSurfaceDetector.hpp"
#include "dynamics/PressureSource.hpp"
#include "dynamics/SphModel.hpp"
#include "pressure/PressurePoissonEquation.hpp"

#include <vector>

namespace isph::test
{

inline SphModel latticeModel(scalar dx = 0.02)
{
    SphModel model;
    model.spacing = dx;
    model.rho0 = 1000;
    model.kernel = SmoothingKernel(SmoothingKernel::Type::cubicSpline, 1.3 * dx);
    model.mass = latticeParticleMass(model.kernel, dx, model.rho0);
    return model;
}

// Assembles the reference paper's equation (the density-invariant source,
// the defaults of the pressureSource family) for the particles' density and
// free-surface flags as they are.
inline void assemblePaperEquation(PressurePoissonEquation& ppe, const ParticleSet& particles,
                                  const NeighbourList& neighbours, const SphModel& model, scalar dt)
{
    const Dictionary defaults;
    const DensityThresholdDetector surface(0.99, model.rho0);
    std::vector<scalar> source;
    PressureSource::New(defaults, model, surface)
        ->compute(particles, neighbours, model, dt, source);
    ppe.assemble(particles, neighbours, {model.kernel, model.mass, model.eta2()}, source);
}

} // namespace isph::test
