#include "setup/WallLayers.hpp"

#include <algorithm>
#include <cmath>

namespace isph
{

namespace
{
double cross(const Point2& a, const Point2& b)
{
    return a.x() * b.y() - a.y() * b.x();
}

Point2 rightNormal(const Point2& tangent)
{
    return Point2(tangent.y(), -tangent.x());
}

Point2 rotate(const Point2& v, double angle)
{
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    return Point2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

// Mitres are used up to this turn angle (a little over a right angle, so that
// rectangular tanks get square corners); sharper outer corners get an arc.
const double maxMitreTurn = 100.0 * M_PI / 180.0;

// Appends the offset points for the corner at `corner` between an edge of
// tangent tIn and one of tangent tOut.
void appendCorner(PointChain& out, const Point2& corner, const Point2& tIn, const Point2& tOut,
                  double side, double distance, double arcSpacing)
{
    const Point2 nIn = side * rightNormal(tIn);
    const Point2 nOut = side * rightNormal(tOut);
    const double turnCross = cross(tIn, tOut);
    const double cosTurn = std::clamp(tIn.dot(tOut), -1.0, 1.0);
    const double turn = std::acos(cosTurn);
    // The solid side is the outside of the turn when the chain turns away
    // from it: a left turn with the solid on the right, or vice versa.
    const bool outer = turnCross * side > 0;
    if (turn < 1e-9)
    {
        out.push_back(corner + distance * nIn);
        return;
    }
    if (outer && turn > maxMitreTurn)
    {
        const int steps = std::max(1, static_cast<int>(std::ceil(turn * distance / arcSpacing)));
        const double direction = turnCross > 0 ? 1.0 : -1.0;
        for (int k = 0; k <= steps; ++k)
        {
            out.push_back(corner + distance * rotate(nIn, direction * turn * k / steps));
        }
        return;
    }
    if (1 + cosTurn < 1e-9)
    {
        // The chain doubles back (rejected by the input checks); keep going.
        out.push_back(corner + distance * nIn);
        out.push_back(corner + distance * nOut);
        return;
    }
    // The intersection of the two offset lines.
    out.push_back(corner + distance * (nIn + nOut) / (1 + cosTurn));
}
} // namespace

OffsetPath offsetChain(const PointChain& chain, bool closed, SolidSide solidSide, double distance,
                       double arcSpacing)
{
    const double side = solidSide == SolidSide::right ? 1.0 : -1.0;
    const std::size_t n = chain.size();
    OffsetPath path;
    path.closed = closed;
    if (n < 2)
    {
        return path;
    }
    const std::size_t edges = closed ? n : n - 1;
    std::vector<Point2> tangent(edges);
    for (std::size_t i = 0; i < edges; ++i)
    {
        tangent[i] = (chain[(i + 1) % n] - chain[i]).normalized();
    }
    if (!closed)
    {
        path.points.push_back(chain[0] + distance * side * rightNormal(tangent[0]));
        for (std::size_t i = 1; i + 1 < n; ++i)
        {
            appendCorner(path.points, chain[i], tangent[i - 1], tangent[i], side, distance,
                         arcSpacing);
        }
        path.points.push_back(chain[n - 1] + distance * side * rightNormal(tangent[edges - 1]));
    }
    else
    {
        for (std::size_t i = 0; i < n; ++i)
        {
            appendCorner(path.points, chain[i], tangent[(i + edges - 1) % edges], tangent[i], side,
                         distance, arcSpacing);
        }
    }
    return path;
}

PointChain pointsAlongPath(const OffsetPath& path, double spacing)
{
    PointChain out;
    const PointChain& p = path.points;
    const std::size_t n = p.size();
    if (n == 0)
    {
        return out;
    }
    if (n == 1)
    {
        out.push_back(p[0]);
        return out;
    }
    if (path.closed)
    {
        for (std::size_t i = 0; i < n; ++i)
        {
            const Point2& a = p[i];
            const Point2& b = p[(i + 1) % n];
            const double length = (b - a).norm();
            const long pieces = std::max(1L, std::lround(length / spacing));
            for (long k = 0; k < pieces; ++k)
            {
                out.push_back(a + (b - a) * (double(k) / pieces));
            }
        }
        return out;
    }
    if (n == 2)
    {
        // A single straight edge with two open ends: centred in equal pieces.
        const double length = (p[1] - p[0]).norm();
        const long pieces = std::max(1L, std::lround(length / spacing));
        for (long k = 0; k < pieces; ++k)
        {
            out.push_back(p[0] + (p[1] - p[0]) * ((k + 0.5) / pieces));
        }
        return out;
    }
    // First edge: open start, corner at its end.  length = (pieces + 1/2) step.
    {
        const Point2& a = p[0];
        const Point2& b = p[1];
        const double length = (b - a).norm();
        const long pieces = std::max(0L, std::lround(length / spacing - 0.5));
        const double step = length / (pieces + 0.5);
        for (long k = 0; k < pieces; ++k)
        {
            out.push_back(a + (b - a).normalized() * ((k + 0.5) * step));
        }
    }
    // Edges between corners.
    for (std::size_t i = 1; i + 2 < n; ++i)
    {
        const Point2& a = p[i];
        const Point2& b = p[i + 1];
        const double length = (b - a).norm();
        const long pieces = std::max(1L, std::lround(length / spacing));
        for (long k = 0; k < pieces; ++k)
        {
            out.push_back(a + (b - a) * (double(k) / pieces));
        }
    }
    // Last edge: corner at its start, open end.
    {
        const Point2& a = p[n - 2];
        const Point2& b = p[n - 1];
        const double length = (b - a).norm();
        const long pieces = std::max(0L, std::lround(length / spacing - 0.5));
        const double step = length / (pieces + 0.5);
        out.push_back(a);
        for (long k = 1; k <= pieces; ++k)
        {
            out.push_back(a + (b - a).normalized() * (k * step));
        }
    }
    return out;
}

} // namespace isph
