#pragma once
// The particle generator for three-dimensional cases (spec.dimension == 3),
// called by generateParticles (ParticleGenerator.hpp), whose rules it keeps:
//
//  * Fluid: the lattice points ((i + 1/2) dx, (j + 1/2) dx, (k + 1/2) dx)
//    inside a fluid region (box, cylinder, stl), ordered by k, then j, then
//    i (each z plane as a 2D case's rows).
//  * Walls (tank, box, cylinder, stl): every lattice point near a wall is
//    classified by its depth behind the surface (Solid3D.hpp): 0 < depth <=
//    dx a wall particle, dx < depth <= (1 + dummyLayers) dx a dummy, all
//    walls' wall particles first, then the dummies depth by depth; a point
//    closer than dx/2 to one already placed is skipped (solids that touch).
//    Each dummy belongs to (wallId) its nearest wall particle.
//  * A lattice point inside a solid or closer than 0.99 dx to a wall or
//    dummy particle is not fluid; one more than dx/4 inside a solid is an
//    error naming the region and the solid unless the region says
//    clipToWalls yes (then it is dropped with a warning).
//  * Errors as in 2D: a region or wall outside the domain, a region with no
//    particles (naming the solids that took its points), a solid particle
//    outside the domain, an STL surface that is not closed (naming the file
//    and its open edges), a setup over its particle budget.  The solitary
//    wave and bedFittedLattice are 2D only.
#include "particles/ParticleSet.hpp"
#include "setup/ParticleSetupSpec.hpp"

#include <iosfwd>

namespace isph
{

ParticleSet generateParticles3D(const ParticleSetupSpec& spec, std::ostream* warnings);

void checkParticleSetupSpec3D(const ParticleSetupSpec& spec);

} // namespace isph
