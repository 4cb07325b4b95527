#pragma once
// Builds the initial particles of a case from its ParticleSetupSpec.  The
// rules below are those of a 2D case; a 3D case (spec.dimension 3, in a 3D
// build) follows the same ones in three dimensions (ParticleGenerator3D.hpp).
//
//  * Fluid: the points ((i + 1/2) dx, (j + 1/2) dx) of one lattice, for all
//    integers i, j, that fall inside a fluid region, so that a box [0,1]x[0,2]
//    at dx = 0.02 holds exactly 50 x 100 particles.  Overlapping regions
//    share their points.
//  * Walls: one layer of wall particles dx/2 behind each wall line, then
//    dummyLayers layers of dummy particles at (k + 1/2) dx (WallLayers.hpp).
//    A particle closer than dx/2 to one already placed is skipped, so that
//    walls meeting at a corner do not double it; wall layers are placed
//    before any dummy layer.  Each dummy belongs to (wallId) its nearest wall
//    particle.
//  * bedFittedLattice (optional): each lattice point is moved vertically to
//    stand (k + 1/2) dx above the wall line beneath it (latticeShift), so
//    that over a sloping bed the columns follow the bed as they do over a
//    flat bed on the lattice's lines; without it the lowest point of a column
//    over a slope is anywhere from 0.4 to 1.5 dx above the wall line (on
//    average dx instead of dx/2), and the water settles into that gap.
//  * A lattice point closer than 0.99 dx to a wall or dummy particle, or
//    inside a solid block, is not fluid.
//  * A fluid region may not reach onto a wall's solid side (WallSide.hpp:
//    behind a polyline, inside a block) by more than dx/4: its lattice
//    points there are a FatalError naming the region, the wall and how many,
//    or, when the region says clipToWalls yes, are dropped with a warning
//    saying how many.  (A region drawn up to the wall line, or a rounding
//    error past it, is not an error.)
//  * ids 0..N-1: fluid (row by row), then wall, then dummy particles.
//    Density rho, velocity 0, pressure hydrostatic if asked for, else 0.
//
// Bad geometry (a region outside the domain, a self-intersecting polygon, a
// box with min >= max, a region left with no particles, ...) is a FatalError
// naming the region and where it was defined.  So is a setup that would make
// more than spec.maxParticles particles, found before any is made
// (ParticleBudget.hpp).
#include "particles/ParticleSet.hpp"
#include "setup/ParticleSetupSpec.hpp"

#include <iosfwd>

namespace isph
{

// warnings: where the points dropped by clipToWalls are reported (none if null).
ParticleSet generateParticles(const ParticleSetupSpec& spec, std::ostream* warnings = nullptr);

// FatalError naming the line of 'dimension' when spec.dimension is not the
// build's (isph::dim): particleSetup makes cases of its build's dimension.
void checkCaseDimension(const ParticleSetupSpec& spec);

// Throws FatalError for the first bad piece of geometry in spec, and for a
// setup over its particle budget (called by generateParticles; exposed for
// utilities that only check a case).
void checkParticleSetupSpec(const ParticleSetupSpec& spec);

// How far the lattice point p = ((i + 1/2) dx, (j + 1/2) dx) moves up (+) or
// down (-) when spec.bedFittedLattice is set, 0 otherwise.  The bed beneath
// p is the highest crossing, below p, of the vertical line through p with a
// wall edge that has the fluid above it (a floor: not a vertical edge, not a
// ceiling); with that crossing at y_b the shift is y_b - dx round(y_b / dx),
// at most dx/2 either way, which puts the column's points at
// y_b + (k + 1/2) dx.  No floor beneath p: no shift.  The columns stay
// vertical, so each point still stands for an area dx^2 (a sheared lattice);
// over a slope of angle a the lowest point is (dx/2) cos a from the wall
// line and about dx from the wall particles facing it.  The shift is the
// same for every point of a column over one floor, so a column's points stay
// dx apart; where neighbouring columns' floors are at heights differing by
// more than dx/2 modulo dx (a step), the columns are offset against each
// other.  Meant for gentle slopes: a point within 0.99 dx of a wall particle
// is dropped as without it, which over a slope steeper than about 1:5 takes
// the lowest point of some columns.
double latticeShift(const ParticleSetupSpec& spec, const Point2& p);

} // namespace isph
