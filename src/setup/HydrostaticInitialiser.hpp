#pragma once
// The initial pressure of still water: p = rho |g| (eta - z), z the height
// against gravity and eta the free surface above the particle.  The fluid is
// cut into vertical columns one spacing wide; in each, the free surface of a
// contiguous run of fluid particles is half a spacing above its top one (so
// a drop above a pool does not load the pool).  A wall or dummy particle takes
// the pressure of the water column above it, or, beside the water (the side
// walls of a tank), that of the nearest wet column within `reach`; where
// there is no water it is dry: p = 0.
#include "core/Types.hpp"
#include "particles/ParticleSet.hpp"

namespace isph
{

// Sets particles.pressure of every particle (columns across gravity: 2D one
// spacing wide, 3D one spacing square, along x and z when gravity is along -y).
// reach: how far (laterally, and below a run of water) a solid particle may
// be from the water and still feel it; e.g. (dummy layers + 2) dx.
void initialiseHydrostaticPressure(ParticleSet& particles, const Vector& gravity, scalar density,
                                   scalar reach);

} // namespace isph
