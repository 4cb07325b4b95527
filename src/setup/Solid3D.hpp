#pragma once
// A 3D fluid region's or wall's shape (Shape3D.hpp) as the two questions the
// generator asks of every lattice point near it:
//
//   depth(p)     > 0 inside the solid: how far p lies behind its surface
//                (the distance to the surface; for an STL, at most 2 reach);
//                <= 0 outside (minus the distance; for an STL just -reach).  Wall particles are the
//                lattice points at 0 < depth <= dx, dummies dx < depth <= (1 + dummyLayers) dx, so
//                a face on a lattice plane gets its layers at (k + 1/2) dx behind it as in 2D, and
//                edges and corners are filled to the same depth (a lattice point within the
//                kernel's support of a fluid particle is nearer the surface than that).
//   contains(p)  a fluid region's points: boxes half-open ([min, max)) so
//                that boxes side by side share no lattice plane, as in 2D.
//
// The tank (an open-top box whose min and max are its inner faces) is the
// shell round its cavity: the points below the top y = max.y that lie
// outside the cavity, at most `reach` from it.
#include "setup/Shape3D.hpp"
#include "setup/TriangleMeshGeometry.hpp"

#include <memory>

namespace isph
{

class Solid3D
{
public:
    // reach: the deepest a question goes, (1 + dummyLayers) dx: the tank's
    // thickness, the STL's distance search.
    Solid3D(const Shape3D& shape, double reach);

    double depth(const Point3& p) const;
    bool contains(const Point3& p) const;

    // A box holding every point of depth > 0 (and every contained point).
    const Point3& lowerCorner() const { return lo_; }
    const Point3& upperCorner() const { return hi_; }

private:
    const Shape3D& shape_;
    double reach_;
    Point3 lo_;
    Point3 hi_;
    std::shared_ptr<const TriangleMeshSolid> mesh_; // stl only
};

} // namespace isph
