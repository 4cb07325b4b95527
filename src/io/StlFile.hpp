#pragma once
// STL files (ascii or binary) as a TriangleMesh: the surfaces a 3D case's
// particleSetupDict names (type stl).  Coincident corners are merged into
// one vertex, so that triangles sharing an edge share its two vertices (the
// closedness check in setup/ counts edges by their vertices).
#include "core/TriangleMesh.hpp"

#include <filesystem>

namespace isph
{

// FatalError naming the file when it is missing, unreadable or holds no triangle.
TriangleMesh readStlFile(const std::filesystem::path& file);

} // namespace isph
