#pragma once
// The forces function object (type forces), OpenFOAM's name and layout:
//   downstreamWallForce
//   {
//       type    forces;
//       walls   (downstreamWall);   // names of system/particleSetupDict
//   }
// writes, at the start and after every step, the force of the fluid on the
// walls named (their sum) to postProcessing/<name>/<startTime>/force.dat:
// a header, then one row a step,
//   time  total_x total_y [total_z]  pressure_x ...  viscous_x ...
// in N per metre of width in 2D, N in 3D (postProcessing/WallForces.hpp says
// how each part is computed and why).
//
// What a wall is: a name of particleSetupDict's walls { } (the whole wall),
// one of a polyline's edgeNames (that edge: walls { tank { type polyline;
// points (...); edgeNames (upstreamWall bed downstreamWall); } }), or a
// wall's number in walls { }, from 0.  The particles do not carry their
// wall (a dummy's wallId is the id of its wall particle, not of a wall), so
// each wall and dummy particle is given to the wall edge nearest to it (as
// particleSetup built it, at (k + 1/2) dx behind its line).  The square
// patch behind a corner, past the end of both edges, completes the support
// of both: each edge takes the part of the patch's force along its own
// normal (at a right angle, the bed the vertical part and the side wall the
// horizontal one), so that each wall's normal force is what the half-space
// behind its line gives it; with both edges named the patch counts once.  The
// pairs near a corner leave a force along a wall of the order of
// rho g (2h)^2 per unit width at a hydrostatic pressure (the edges' forces
// must add up to the wall's, so one of them takes it).  In 3D a wall is a
// solid of particleSetupDict (tank, box, cylinder, stl), each solid
// particle going to the solid it lies deepest in, and a tank's faces are
// named by its faceNames (floor, x = min, x = max, z = min, z = max); a
// particle past an edge or a corner of the cavity is shared by the faces
// it lies behind, each taking its force's part along its own normal.  A name
// the case does not have is a FatalError with file:line and the case's
// walls.  Restarts and runs started again behave as the probes' files
// (case/Probes.hpp).  Each row is flushed.
#include "case/FunctionObject.hpp"
#include "postProcessing/WallForces.hpp"

#include <fstream>
#include <memory>

namespace isph
{

class Forces final : public FunctionObject
{
public:
    // `dict`: the entry's sub-dictionary; its name (the entry's keyword) names the output folder.
    Forces(const std::string& name, const Dictionary& dict, const FunctionObjectContext& c);

    void execute(double t, const ParticleSet& particles) override;

private:
    std::string name_;
    std::unique_ptr<WallForceSampler> sampler_;
    WallForceTerms terms_;
    Viscosity viscosity_;
    std::ofstream out_;
};

} // namespace isph
