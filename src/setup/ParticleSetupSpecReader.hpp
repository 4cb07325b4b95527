#pragma once
// Reads a ParticleSetupSpec from a case's dictionaries; no geometry is built
// here (generateParticles does that), only the entries are read and checked
// for their kind.  Errors name the file, the line and the region.
//
// system/particleSetupDict:
//   dimension 2;                        optional, 2 (default) or 3; read in
//                                       either build, but generateParticles
//                                       makes only the build's (isph::dim)
//   spacing 0.02;                       dx [m], > 0
//   domain { min (x y 0); max (x y 0); } particles must lie inside (3D: x y z)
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
// A three-dimensional case (dimension 3; y vertical, z spanwise) takes
//   fluid { <name> { type box; min (x y z); max (x y z); }
//           <name> { type cylinder; base (x y z); axis (ax ay az);
//                    radius r; height h; }   // the solid cylinder from base along axis
//           <name> { type stl; file "constant/geometry/name.stl"; } }
//           // a closed surface, relative to the case; the fluid is inside
//   walls { <name> { type tank; min (..); max (..); }  // an open-top box, the
//                                                      // inner faces; solid floor and sides
//           <name> { type box; min (..); max (..); }   // a solid block
//           <name> { type cylinder; ... }              // a solid cylinder
//           <name> { type stl; file "..."; } }         // the solid inside a closed surface
// and no polygon or polyline; a 2D case no tank, cylinder or stl (the
// error names the line of 'type' and the types the case's dimension takes).
// The STL files are read by the program (case/SetupSurfaces.hpp).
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
