#pragma once
// The resource guard of the particle generator: how many particles a setup
// would make and how much memory they would take, estimated from the
// geometry alone before anything is allocated.  A slip in the spacing
// (1e-9 for 1e-2) then stops with a message naming the keyword instead of
// filling the machine's memory without a word.
//
//   fluid        each fluid region's measure / dx^dim (an area in 2D, a
//                volume in 3D: box, cylinder, what an STL surface encloses),
//                plus the solitary wave's volume above still water, if any
//   wall, dummy  each wall's measure / dx^(dim-1) (a length in 2D, a block's
//                perimeter; an area in 3D, a tank's floor and four sides)
//                times its layers, 1 + dummyLayers
//
// dim is the case's (spec.dimension).
// Overlapping regions are counted twice and a block's inner layers as if
// they were as long as its outline; the extra particles of the walls' corner
// patches are not counted.  For the tutorials the estimate is 0.1-2% below
// the count made (damBreak 7300 for 7316, hydrostaticTank 1850 for 1882,
// solitaryWaveRunup 13856 for 13867): close enough for a limit meant to
// catch a slip of orders of magnitude.
#include "setup/ParticleSetupSpec.hpp"

namespace isph
{

// Memory per particle, measured as the growth of the peak resident size
// with the particle count (damBreak at dx = 0.02, 0.004 and 0.002, 7316 to
// 523016 particles).  particleSetup: about 170 bytes: the ParticleSet's
// fields (66 bytes in 2D), the lattice map and solid grid of the generator
// (about 80) and the VTK arrays written.  isphFoam: about 1050 bytes: the
// neighbour lists, the pressure matrix and its factorisation on top.
// In 3D (tank cases, most particles solid): particleSetup about 340 bytes
// (a tank with a cylinder and an STL wall, 290 876 particles), isphFoam
// 0.78-1.10 kB (benchmark/report's 3D rows, damBreakImpact3D at 2 000 and
// 4 000 fluid particles); 1100 is taken.
inline constexpr double setupBytesPerParticle = dim == 2 ? 170 : 340;
inline constexpr double solverBytesPerParticle = dim == 2 ? 1050 : 1100;

struct ParticleEstimate
{
    double fluid = 0;
    double solid = 0; // wall and dummy
    double total() const { return fluid + solid; }
};

// The estimate above; spec's geometry must have passed its checks (boxes
// with min < max, polygons of 3 or more points).
ParticleEstimate estimateParticles(const ParticleSetupSpec& spec);

// FatalError, before anything is allocated, when
//  * the estimate exceeds spec.maxParticles (the message names the spacing
//    keyword and its value, the estimated count and memory and the limit);
//  * a fluid region's bounding box holds more than 4 maxParticles lattice
//    points (the generator visits each; a long thin slanted region can have
//    a small area and a huge box);
//  * a domain corner lies more than 1e15 spacings from the origin, where
//    the lattice's integer indices i in (i + 1/2) dx stop being exact.
void checkParticleBudget(const ParticleSetupSpec& spec);

} // namespace isph
