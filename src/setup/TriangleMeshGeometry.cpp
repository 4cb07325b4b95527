#include "setup/TriangleMeshGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <utility>

namespace isph
{

MeshEdgeDefects countEdgeDefects(const TriangleMesh& mesh)
{
    std::map<std::pair<int, int>, int> uses;
    for (const auto& t : mesh.triangles)
    {
        for (int e = 0; e < 3; ++e)
        {
            const int u = t[e];
            const int v = t[(e + 1) % 3];
            ++uses[{std::min(u, v), std::max(u, v)}];
        }
    }
    MeshEdgeDefects defects;
    for (const auto& [edge, count] : uses)
    {
        defects.open += count == 1;
        defects.overShared += count > 2;
    }
    return defects;
}

double enclosedVolume(const TriangleMesh& mesh)
{
    // The divergence theorem: the signed volumes of the tetrahedra from the
    // origin to each triangle add up to the enclosed volume.
    double sixVolume = 0;
    for (const auto& t : mesh.triangles)
    {
        const Eigen::Vector3d& a = mesh.vertices[t[0]];
        sixVolume += a.dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
    }
    return std::abs(sixVolume) / 6;
}

double surfaceArea(const TriangleMesh& mesh)
{
    double area = 0;
    for (const auto& t : mesh.triangles)
    {
        const Eigen::Vector3d& a = mesh.vertices[t[0]];
        area += (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).norm() / 2;
    }
    return area;
}

namespace
{
// The point of triangle abc nearest p (by the region of the plane p falls in:
// a vertex, an edge or the face).
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
    const Eigen::Vector3d ab = b - a;
    const Eigen::Vector3d ac = c - a;
    const Eigen::Vector3d ap = p - a;
    const double d1 = ab.dot(ap);
    const double d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0)
    {
        return a;
    }
    const Eigen::Vector3d bp = p - b;
    const double d3 = ab.dot(bp);
    const double d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3)
    {
        return b;
    }
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0)
    {
        return a + ab * (d1 / (d1 - d3));
    }
    const Eigen::Vector3d cp = p - c;
    const double d5 = ab.dot(cp);
    const double d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6)
    {
        return c;
    }
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0)
    {
        return a + ac * (d2 / (d2 - d6));
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    {
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    }
    const double denominator = 1 / (va + vb + vc);
    return a + ab * (vb * denominator) + ac * (vc * denominator);
}

// Cells per axis a bucket grid may span: beyond, the cells grow instead.
constexpr double maxCellsPerAxis = 512;
} // namespace

std::size_t TriangleMeshSolid::KeyHash::operator()(const Eigen::Vector3i& key) const
{
    std::uint64_t h = 0x632BE59BD9B4E019ULL;
    for (int d = 0; d < 3; ++d)
    {
        h = (h ^ static_cast<std::uint64_t>(static_cast<std::int64_t>(key[d]))) *
            0x9E3779B97F4A7C15ULL;
        h ^= h >> 29;
    }
    return static_cast<std::size_t>(h);
}

Eigen::Vector3i TriangleMeshSolid::cellOf(const Eigen::Vector3d& p) const
{
    return ((p - lo_) / cellSize_).array().floor().cast<int>();
}

TriangleMeshSolid::TriangleMeshSolid(const TriangleMesh& mesh, double cellSize)
{
    lo_ = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    hi_ = -lo_;
    for (const auto& t : mesh.triangles)
    {
        a_.push_back(mesh.vertices[t[0]]);
        b_.push_back(mesh.vertices[t[1]]);
        c_.push_back(mesh.vertices[t[2]]);
        for (const int v : t)
        {
            lo_ = lo_.cwiseMin(mesh.vertices[v]);
            hi_ = hi_.cwiseMax(mesh.vertices[v]);
        }
    }
    const double size = (hi_ - lo_).maxCoeff();
    cellSize_ = std::max(cellSize, size / maxCellsPerAxis);
    // Irrational-looking fractions of the size: no lattice spacing divides them.
    rayOffset_ = Eigen::Vector2d(3.7139e-9, 5.2918e-9) * size;

    const double halfDiagonal = 0.5 * std::sqrt(3.0) * cellSize_;
    for (int k = 0; k < static_cast<int>(a_.size()); ++k)
    {
        const Eigen::Vector3d& a = a_[k];
        const Eigen::Vector3d& b = b_[k];
        const Eigen::Vector3d& c = c_[k];
        const Eigen::Vector3d normal = (b - a).cross(c - a);
        const double area2 = normal.norm();
        const Eigen::Vector3i first = cellOf(a.cwiseMin(b).cwiseMin(c));
        const Eigen::Vector3i last = cellOf(a.cwiseMax(b).cwiseMax(c));
        for (int i = first.x(); i <= last.x(); ++i)
        {
            for (int j = first.y(); j <= last.y(); ++j)
            {
                for (int l = first.z(); l <= last.z(); ++l)
                {
                    const Eigen::Vector3d centre =
                        lo_ + (Eigen::Vector3d(i, j, l).array() + 0.5).matrix() * cellSize_;
                    // Only the cells the triangle's plane passes through.
                    if (area2 > 0 && std::abs(normal.dot(centre - a)) / area2 > halfDiagonal)
                    {
                        continue;
                    }
                    cells_[Eigen::Vector3i(i, j, l)].push_back(k);
                }
            }
        }
        // A triangle seen edge-on from the x-axis is never crossed by an x ray.
        if (std::abs(normal.x()) <= 1e-14 * area2)
        {
            continue;
        }
        for (int j = first.y(); j <= last.y(); ++j)
        {
            for (int l = first.z(); l <= last.z(); ++l)
            {
                columns_[Eigen::Vector3i(0, j, l)].push_back(k);
            }
        }
    }
}

bool TriangleMeshSolid::contains(const Eigen::Vector3d& p) const
{
    const double y = p.y() + rayOffset_.x();
    const double z = p.z() + rayOffset_.y();
    const Eigen::Vector3i cell = cellOf(Eigen::Vector3d(p.x(), y, z));
    const auto column = columns_.find(Eigen::Vector3i(0, cell.y(), cell.z()));
    if (column == columns_.end())
    {
        return false;
    }
    bool inside = false;
    for (const int k : column->second)
    {
        const Eigen::Vector3d& a = a_[k];
        const Eigen::Vector3d& b = b_[k];
        const Eigen::Vector3d& c = c_[k];
        // Barycentric weights of (y, z) in the triangle's projection.
        const double area = (b.y() - a.y()) * (c.z() - a.z()) - (c.y() - a.y()) * (b.z() - a.z());
        const double wa = ((b.y() - y) * (c.z() - z) - (c.y() - y) * (b.z() - z)) / area;
        const double wb = ((c.y() - y) * (a.z() - z) - (a.y() - y) * (c.z() - z)) / area;
        const double wc = 1 - wa - wb;
        if (wa < 0 || wb < 0 || wc < 0)
        {
            continue;
        }
        if (wa * a.x() + wb * b.x() + wc * c.x() > p.x())
        {
            inside = !inside;
        }
    }
    return inside;
}

double TriangleMeshSolid::distance(const Eigen::Vector3d& p, double maxDistance) const
{
    const Eigen::Vector3d reach = Eigen::Vector3d::Constant(maxDistance);
    const Eigen::Vector3i first = cellOf(p - reach);
    const Eigen::Vector3i last = cellOf(p + reach);
    double best = maxDistance;
    for (int i = first.x(); i <= last.x(); ++i)
    {
        for (int j = first.y(); j <= last.y(); ++j)
        {
            for (int l = first.z(); l <= last.z(); ++l)
            {
                const auto cell = cells_.find(Eigen::Vector3i(i, j, l));
                if (cell == cells_.end())
                {
                    continue;
                }
                for (const int k : cell->second)
                {
                    best =
                        std::min(best, (closestPointOnTriangle(p, a_[k], b_[k], c_[k]) - p).norm());
                }
            }
        }
    }
    return best;
}

} // namespace isph
