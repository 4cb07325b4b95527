#pragma once
// A triangulated surface as plain data: the vertices and, for each triangle,
// the indices of its three corners.  io/StlFile.hpp fills one from an STL
// file; setup/TriangleMeshGeometry.hpp answers inside and distance
// questions about it.  No file format and no library behind it, so that the
// geometry modules may use it without touching files.
#include <Eigen/Core>

#include <array>
#include <vector>

namespace isph
{

struct TriangleMesh
{
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<int, 3>> triangles; // indices into vertices

    bool empty() const { return triangles.empty(); }
};

} // namespace isph
