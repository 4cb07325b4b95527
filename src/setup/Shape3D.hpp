#pragma once
// The geometry of a three-dimensional fluid region or wall, as plain data
// (the keywords of particleSetupDict; ParticleSetupSpecReader.hpp).  y is
// vertical, z the third (spanwise) coordinate, so that a 2D case's
// coordinates are a 3D case's at z = 0.  Solid3D.hpp turns one into the
// depth function the generator classifies lattice points with.
#include "core/TriangleMesh.hpp"

#include <Eigen/Core>

#include <string>

namespace isph
{

using Point3 = Eigen::Vector3d;

struct Shape3D
{
    enum class Kind
    {
        box,      // min, max
        tank,     // an open-top box: min, max are the inner faces (wall only)
        cylinder, // base, axis, radius, height: the solid cylinder from base along axis
        stl       // a closed triangulated surface, the inside is the shape
    };
    Kind kind = Kind::box;
    Point3 min = Point3::Zero(); // box, tank
    Point3 max = Point3::Zero();
    Point3 base = Point3::Zero();  // cylinder
    Point3 axis = Point3::UnitY(); // cylinder, unit length once read
    double radius = 0;
    double height = 0;
    // stl: the file as written in the dictionary (relative to the case
    // directory), where it was named, and its triangles, loaded by the
    // particleSetup program (io/StlFile.hpp) before the particles are made.
    std::string file;
    std::string fileOrigin;
    TriangleMesh mesh;
};

// "box", "tank", "cylinder", "stl"
const char* kindName(Shape3D::Kind kind);

} // namespace isph
