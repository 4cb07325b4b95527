#pragma once
// The fluid's mechanical energy, E = sum m (|u|^2/2 + |g| z), z the height
// against gravity above a datum.  The flows isphFoam solves have no inflow
// and are dissipative, so E should only fall (the coarse dam break gains
// about 2e-4 of its potential energy from the discretisation); a scheme that
// goes unstable shows up first as E rising (a jittered start under the density-invariant source
// gained 17 times its potential energy while every field stayed finite).
// isphFoam stops such a run with a diagnosis instead of writing garbage.
#include "core/Types.hpp"

namespace isph
{

struct ParticleSet;

struct MechanicalEnergy
{
    scalar kinetic = 0;
    scalar potential = 0; // above the datum
    scalar total() const { return kinetic + potential; }
};

// The lowest fluid particle's height against g: the datum that makes the
// potential energy of a state positive and comparable between runs.
scalar lowestFluidHeight(const ParticleSet& particles, const Vector& g);

MechanicalEnergy mechanicalEnergy(const ParticleSet& particles, scalar mass, const Vector& g,
                                  scalar datum);

} // namespace isph
