#pragma once
// The surge front of a dam break: the largest x reached by the main body of
// the fluid.  A fluid particle belongs to the main body when it has at least
// minNeighbours fluid neighbours within `radius`; lone spray particles and
// small droplets thrown ahead of the front have fewer and so never lead.
#include "particles/ParticleSet.hpp"

#include <cstddef>
#include <limits>
#include <vector>

namespace isph
{

struct SurgeFrontOptions
{
    scalar radius = 0;     // neighbour search radius (the kernel radius 2h by default)
    int minNeighbours = 4; // fluid neighbours (itself excluded) needed to count
    // Added to the leading particle's centre: half the spacing puts the front
    // on the particle's leading edge, so that the column at rest has its
    // front at x = a exactly (the particles' centres are at a - dx/2).
    scalar offset = 0;
    // 3D: the front on a line along x, at this z (NaN: across the whole
    // width, the largest x of any main-body particle): only main-body
    // particles with |z - lineZ| <= lineWidth/2 may lead.  Their neighbours
    // are counted over the whole width.
    scalar lineZ = std::numeric_limits<scalar>::quiet_NaN();
    scalar lineWidth = 0;
};

struct SurgeFront
{
    bool found = false;       // false when no fluid particle qualifies
    scalar x = 0;             // the front (leading particle's x + offset)
    std::size_t index = 0;    // the leading particle
    std::size_t mainBody = 0; // how many fluid particles qualified
    std::size_t fluid = 0;    // how many fluid particles there are
};

// The number of fluid neighbours within radius of every fluid particle
// (0 for the others), found with a cell grid.
std::vector<int> countFluidNeighbours(const ParticleSet& particles, scalar radius);

SurgeFront findSurgeFront(const ParticleSet& particles, const SurgeFrontOptions& options);

} // namespace isph
