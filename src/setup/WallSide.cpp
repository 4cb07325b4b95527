#include "setup/WallSide.hpp"

#include <cmath>
#include <limits>

namespace isph
{

namespace
{
double cross(const Point2& a, const Point2& b)
{
    return a.x() * b.y() - a.y() * b.x();
}

// The unit normal of an edge pointing to the solid side.
Point2 solidNormal(const Point2& a, const Point2& b, SolidSide solidSide)
{
    const Point2 t = (b - a).normalized();
    const Point2 right(t.y(), -t.x());
    return solidSide == SolidSide::right ? right : Point2(-right);
}
} // namespace

double depthBehindWall(const PointChain& chain, bool closed, SolidSide solidSide, const Point2& p)
{
    const std::size_t n = chain.size();
    if (n < 2)
    {
        return 0;
    }
    const std::size_t edges = closed ? n : n - 1;
    // The nearest feature: the interior of edge `index`, or vertex `index`.
    double nearest = std::numeric_limits<double>::infinity();
    bool atVertex = false;
    std::size_t index = 0;
    for (std::size_t e = 0; e < edges; ++e)
    {
        const Point2& a = chain[e];
        const Point2& b = chain[(e + 1) % n];
        const Point2 ab = b - a;
        const double t = (p - a).dot(ab) / ab.squaredNorm();
        double distance = 0;
        bool vertex = true;
        std::size_t k = e;
        if (t <= 0)
        {
            distance = (p - a).norm();
        }
        else if (t >= 1)
        {
            distance = (p - b).norm();
            k = (e + 1) % n;
        }
        else
        {
            distance = std::abs(cross(ab, p - a)) / ab.norm();
            vertex = false;
        }
        if (distance < nearest)
        {
            nearest = distance;
            atVertex = vertex;
            index = k;
        }
    }
    if (!(nearest > 0))
    {
        return 0;
    }
    if (!atVertex)
    {
        const Point2& a = chain[index];
        const Point2& b = chain[(index + 1) % n];
        return (p - a).dot(solidNormal(a, b, solidSide)) > 0 ? nearest : 0.0;
    }
    if (!closed && (index == 0 || index == n - 1))
    {
        return 0; // past an open end
    }
    const Point2& before = chain[(index + n - 1) % n];
    const Point2& corner = chain[index];
    const Point2& after = chain[(index + 1) % n];
    const Point2 pseudoNormal =
        solidNormal(before, corner, solidSide) + solidNormal(corner, after, solidSide);
    return (p - corner).dot(pseudoNormal) > 0 ? nearest : 0.0;
}

} // namespace isph
