#include "setup/Solid3D.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace isph
{

namespace
{
// Distance from p to the box [lo, hi] (0 inside).
double distanceToBox(const Point3& p, const Point3& lo, const Point3& hi)
{
    return (lo - p).cwiseMax(p - hi).cwiseMax(Point3::Zero()).norm();
}

// Inside the box: the distance to its nearest face.
double depthInBox(const Point3& p, const Point3& lo, const Point3& hi)
{
    return std::min((p - lo).minCoeff(), (hi - p).minCoeff());
}

// p's position along the cylinder's axis and its distance from the axis.
std::pair<double, double> axialRadial(const Shape3D& c, const Point3& p)
{
    const Point3 r = p - c.base;
    const double t = r.dot(c.axis);
    return {t, (r - t * c.axis).norm()};
}
} // namespace

Solid3D::Solid3D(const Shape3D& shape, double reach) : shape_(shape), reach_(reach)
{
    switch (shape.kind)
    {
    case Shape3D::Kind::box:
        lo_ = shape.min;
        hi_ = shape.max;
        break;
    case Shape3D::Kind::tank:
        lo_ = shape.min - Point3::Constant(reach);
        hi_ = shape.max + Point3::Constant(reach);
        hi_.y() = shape.max.y();
        break;
    case Shape3D::Kind::cylinder:
    {
        // Each end disc reaches r sqrt(1 - a_d^2) from its centre along axis d.
        const Point3 spread =
            shape.radius * (Point3::Ones() - shape.axis.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
        const Point3 top = shape.base + shape.height * shape.axis;
        lo_ = shape.base.cwiseMin(top) - spread;
        hi_ = shape.base.cwiseMax(top) + spread;
        break;
    }
    case Shape3D::Kind::stl:
        mesh_ = std::make_shared<TriangleMeshSolid>(shape.mesh, 2 * reach);
        lo_ = mesh_->lowerCorner();
        hi_ = mesh_->upperCorner();
        break;
    }
}

double Solid3D::depth(const Point3& p) const
{
    switch (shape_.kind)
    {
    case Shape3D::Kind::box:
    {
        const double inside = depthInBox(p, shape_.min, shape_.max);
        return inside > 0 ? inside : -distanceToBox(p, shape_.min, shape_.max);
    }
    case Shape3D::Kind::tank:
    {
        // The cavity: the inner box, open upwards.
        Point3 cavityTop = shape_.max;
        cavityTop.y() = std::numeric_limits<double>::infinity();
        const double behind = distanceToBox(p, shape_.min, cavityTop);
        if (behind == 0)
        {
            Point3 inner = shape_.max;
            inner.y() = p.y() + 1; // not the open top
            return -depthInBox(p, shape_.min, inner);
        }
        if (p.y() > shape_.max.y())
        {
            return -(p.y() - shape_.max.y());
        }
        return behind <= reach_ ? behind : reach_ - behind;
    }
    case Shape3D::Kind::cylinder:
    {
        const auto [t, r] = axialRadial(shape_, p);
        const double inside = std::min({t, shape_.height - t, shape_.radius - r});
        if (inside > 0)
        {
            return inside;
        }
        const double radial = std::max(r - shape_.radius, 0.0);
        const double axial = std::max({-t, t - shape_.height, 0.0});
        return -std::hypot(radial, axial);
    }
    case Shape3D::Kind::stl:
    {
        // Outside, no distance is measured: the generator asks only whether
        // a point is inside and, if so, how deep.  Searched to twice the
        // reach, so that a point deeper than the reach inside a thick solid
        // comes out deeper than it (not at it).
        return mesh_->contains(p) ? mesh_->distance(p, 2 * reach_) : -reach_;
    }
    }
    return 0;
}

bool Solid3D::contains(const Point3& p) const
{
    switch (shape_.kind)
    {
    case Shape3D::Kind::box:
        return (p.array() >= shape_.min.array()).all() && (p.array() < shape_.max.array()).all();
    case Shape3D::Kind::tank:
        return depth(p) > 0;
    case Shape3D::Kind::cylinder:
    {
        const auto [t, r] = axialRadial(shape_, p);
        return t >= 0 && t < shape_.height && r < shape_.radius;
    }
    case Shape3D::Kind::stl:
        return mesh_->contains(p);
    }
    return false;
}

} // namespace isph
