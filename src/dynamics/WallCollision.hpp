#pragma once
// A last line of defence at the walls.  The projection keeps fluid out of
// the walls through the wall particles' pressure, but a free-surface
// particle (P = 0) next to a dry wall feels no such pressure, and spray
// hitting the bed or a thin film running up a wall can cross the wall line
// (measured in the stress suite, docs/stability.md).  After each step, a
// fluid particle closer than minDistance (in dx) to a wall or dummy particle
// is moved back to that distance along the line joining them, and the part
// of its velocity towards the wall particle is removed (an inelastic
// contact, as in MPS' collision model).  Wall particles sit dx/2 behind the
// wall line, dx apart: minDistance >= sqrt(0.5) (0.71) keeps fluid on the
// fluid side of the line also between two wall particles; the default 0.75.
// The value is the 2D one: in 3D the distance applied is sqrt(3/2) times it
// (0.92 dx for 0.75), the middle of four wall particles of a face being
// sqrt(3)/2 dx from them.
// direction line (the default) pushes along each joining line and removes
// the velocity towards each wall particle; direction wallNormal pushes and
// stops along the wall's normal only (n from sum_b (r_a - r_b) W_ab over the
// solid neighbours), so that a particle sliding past the wall particles
// keeps its tangential velocity.  With `line`, a particle within minDistance
// of the wall particles' plane loses the part of its velocity towards each
// wall particle it slides towards: in 3D (0.92 dx, the side layers 1 dx
// from the wall particles) that brakes flow along a free-slip wall.
// The wallCollision family of system/sphSchemes:
//   wallCollision { type none; }
//   wallCollision { type minimumDistance; minDistance 0.75; direction line; }
#include "core/Types.hpp"

#include <memory>
#include <string>
#include <vector>

namespace isph
{

struct ParticleSet;
class NeighbourList;
class Dictionary;
struct SphModel;

enum class CollisionDirection
{
    line,      // along each line joining the particle to a wall particle
    wallNormal // along the wall's normal at the particle
};

// minDistance in units of dx; returns how many fluid particles were moved.
std::size_t separateFromWalls(ParticleSet& particles, const NeighbourList& neighbours,
                              const SphModel& model, scalar minDistance, std::vector<Vector>& work,
                              CollisionDirection direction = CollisionDirection::line);

class WallCollision
{
public:
    virtual ~WallCollision() = default;
    // Returns how many fluid particles were moved (work is scratch space).
    virtual std::size_t separate(ParticleSet& particles, const NeighbourList& neighbours,
                                 const SphModel& model, std::vector<Vector>& work) const = 0;

    // The treatment sphSchemes.wallCollision names (none when absent).
    static std::unique_ptr<WallCollision> New(const Dictionary& sphSchemes,
                                              std::string* summary = nullptr);
};

} // namespace isph
