#pragma once
// Which side of a wall a point is on, by the wall's nearest point: p lies
// behind the wall (on its solid side) when, at the point of the wall chain
// nearest to p, p is on the side the wall's layers are built on
// (WallLayers.hpp: solidSide, seen walking along the chain).  At a corner
// the two edges' solid-side normals are added (the corner's pseudo-normal),
// so that a point off a corner is behind it exactly when it lies in the
// corner's solid wedge.  An open chain has no solid beyond its ends: a point
// whose nearest wall point is an end point, past the end, is not behind it.
// For a block (a closed counter-clockwise chain, solid on the left) behind
// is inside.
#include "setup/Polygon.hpp"
#include "setup/WallLayers.hpp"

namespace isph
{

// How far p lies behind the chain, its distance from the nearest wall point;
// 0 when p is on the fluid side, on the line, or past an open end.
double depthBehindWall(const PointChain& chain, bool closed, SolidSide solidSide, const Point2& p);

} // namespace isph
