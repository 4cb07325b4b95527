#pragma once
// Geometry of a closed triangulated surface (an STL solid or fluid region of
// a 3D case): whether it is closed, what it encloses, and for a point
// whether it lies inside and how far it is from the surface.  Triangles are
// bucketed in cells so that a question looks at the triangles near the point
// (distance) or in its column (inside), never at all of them.
#include "core/TriangleMesh.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <unordered_map>
#include <vector>

namespace isph
{

// Edges (by their two vertices) used by exactly one triangle (open: a hole's
// rim) and by more than two (a surface meeting itself).  A closed surface
// has neither.
struct MeshEdgeDefects
{
    std::size_t open = 0;
    std::size_t overShared = 0;
};
MeshEdgeDefects countEdgeDefects(const TriangleMesh& mesh);

// The volume enclosed by a closed surface, either orientation.
double enclosedVolume(const TriangleMesh& mesh);
double surfaceArea(const TriangleMesh& mesh);

class TriangleMeshSolid
{
public:
    // cellSize: the buckets' edge, about the largest distance asked for.
    TriangleMeshSolid(const TriangleMesh& mesh, double cellSize);

    const Eigen::Vector3d& lowerCorner() const { return lo_; }
    const Eigen::Vector3d& upperCorner() const { return hi_; }

    // Inside the surface: the parity of the crossings of a ray from p along
    // +x.  The ray is moved off p's (y, z) by a few 1e-9 of the surface's
    // size in directions no lattice or edge follows, so that a point on a
    // lattice line does not pass exactly through an edge or a vertex (where
    // a crossing would count twice or not at all).
    bool contains(const Eigen::Vector3d& p) const;

    // The distance from p to the surface, or maxDistance when it is further.
    double distance(const Eigen::Vector3d& p, double maxDistance) const;

private:
    struct KeyHash
    {
        std::size_t operator()(const Eigen::Vector3i& key) const;
    };
    Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const;

    std::vector<Eigen::Vector3d> a_, b_, c_; // each triangle's corners
    Eigen::Vector3d lo_, hi_;
    double cellSize_;
    Eigen::Vector2d rayOffset_;
    // Triangles by the 3D cells they pass through (distance) and by the
    // (y, z) columns their projection covers (key x = 0; inside).
    std::unordered_map<Eigen::Vector3i, std::vector<int>, KeyHash> cells_;
    std::unordered_map<Eigen::Vector3i, std::vector<int>, KeyHash> columns_;
};

} // namespace isph
