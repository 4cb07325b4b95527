#pragma once
// Reads a ParticleSetupSpec from a case's dictionaries; no geometry is built
// here (generateParticles does that), only the entries are read and checked
// for their kind.  Errors name the file, the line and the region.
//
// system/particleSetupDict:
//   spacing 0.02;                       dx [m], > 0
//   domain { min (x y 0); max (x y 0); } particles must lie inside
//   hydrostaticPressure yes;            optional, default no
//   dummyLayers auto;                   optional, default auto = ceil(2 h/dx),
//                                       h = smoothingLengthRatio dx; or an integer >= 0
//   maxParticles 20000000;              optional, default 2e7: particleSetup stops
//                                       before allocating more (ParticleBudget.hpp)
//   fluid { <name> { type box; min (..); max (..); }
//           <name> { type polygon; points ((x y) (x y) (x y) ...); } }
//           each may add clipToWalls yes; (default no) to drop its lattice
//           points on a wall's solid side instead of stopping
//   walls { <name> { type polyline; points (...); fluidSide left; }  // or right
//           <name> { type box; min (..); max (..); } }           // a solid block
//           a polyline may add edgeNames (a b ...); one word per edge: the
//           names function objects (forces) use for parts of the wall; every
//           wall and edge name must differ from the others
//   initialCondition { type solitaryWave; depth d; height H; crest x0;
//                      stillWaterLevel 0; }   optional (SolitaryWave.hpp)
// system/sphSchemes: smoothingLengthRatio (h/dx).
// constant/physicalProperties: rho.  constant/g: value.
#include "dictionary/Dictionary.hpp"
#include "setup/ParticleSetupSpec.hpp"

#include <iosfwd>

namespace isph
{

// warnings: where unknown keywords are reported (none if null).
ParticleSetupSpec readParticleSetupSpec(const Dictionary& setupDict, const Dictionary& sphSchemes,
                                        const Dictionary& physicalProperties,
                                        const Dictionary& gravity,
                                        std::ostream* warnings = nullptr);

} // namespace isph
