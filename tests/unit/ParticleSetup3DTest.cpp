// The particle generator in three dimensions (issue #22): tanks, boxes,
// cylinders and STL surfaces on the lattice ((i+1/2) dx, (j+1/2) dx,
// (k+1/2) dx), and the dictionary's dimension checks.
#include "TestDirectory.hpp"
#include "ThreeDimensionalScene.hpp"
#include "case/SetupSurfaces.hpp"
#include "core/FatalError.hpp"
#include "dictionary/Dictionary.hpp"
#include "io/ParticleFile.hpp"
#include "io/StlFile.hpp"
#include "setup/ParticleBudget.hpp"
#include "setup/ParticleGenerator.hpp"
#include "setup/ParticleSetupSpecReader.hpp"
#include "setup/PointGrid.hpp"
#include "setup/TriangleMeshGeometry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

using namespace isph;
namespace fs = std::filesystem;

namespace
{
const std::string setupFile = "system/particleSetupDict";

Dictionary sphSchemes()
{
    return Dictionary::readString("smoothingLengthRatio 1.3;", "system/sphSchemes");
}
Dictionary physicalProperties()
{
    return Dictionary::readString("rho [1 -3 0 0 0 0 0] 1000;", "constant/physicalProperties");
}
Dictionary gravity()
{
    return Dictionary::readString("dimensions [0 1 -2 0 0 0 0]; value (0 -9.81 0);", "constant/g");
}

ParticleSetupSpec specFromText(const std::string& text, const fs::path& caseDir = ".")
{
    ParticleSetupSpec spec = readParticleSetupSpec(Dictionary::readString(text, setupFile),
                                                   sphSchemes(), physicalProperties(), gravity());
    readSetupSurfaces(spec, caseDir);
    return spec;
}

std::string errorOf(const std::string& text, const fs::path& caseDir = ".")
{
    try
    {
        generateParticles(specFromText(text, caseDir));
    }
    catch (const FatalError& e)
    {
        return e.what();
    }
    return "(no error)";
}

void expectParts(const std::string& message, const std::vector<std::string>& parts)
{
    for (const std::string& part : parts)
    {
        EXPECT_NE(message.find(part), std::string::npos) << "expected '" << part << "' in:\n"
                                                         << message;
    }
}

// A tank 10 x 6 x 4 spacings inside (dx = 0.1), water 5 spacings deep, one
// entry a line: dimension on line 1, the fluid region on line 6, the tank
// on line 10.
std::string
tankCase(const std::string& fluid = "    water { type box; min (0 0 0); max (1 0.5 0.4); }\n")
{
    return std::string("dimension 3;\n") +                             // 1
           "spacing 0.1;\n" +                                          // 2
           "hydrostaticPressure yes;\n" +                              // 3
           "domain { min (-1 -1 -1); max (2 2 2); }\n" +               // 4
           "fluid\n{\n" +                                              // 5, 6
           fluid +                                                     // 7
           "}\n" +                                                     // 8
           "walls\n{\n" +                                              // 9, 10
           "    tank { type tank; min (0 0 0); max (1 0.6 0.4); }\n" + // 11
           "}\n";
}

// Twelve triangles of the box [lo, hi] as an ascii STL, leaving out the
// faces listed (0..5: -x, +x, -y, +y, -z, +z).
std::string boxStl(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                   const std::vector<int>& missingFaces = {})
{
    const auto corner = [&](int bits)
    {
        return Eigen::Vector3d(bits & 1 ? hi.x() : lo.x(), bits & 2 ? hi.y() : lo.y(),
                               bits & 4 ? hi.z() : lo.z());
    };
    // Each face's four corners in order round it.
    const int faces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                             {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
    std::ostringstream s;
    s << "solid box\n";
    const auto triangle = [&](int a, int b, int c)
    {
        s << " facet normal 0 0 0\n  outer loop\n";
        for (const int v : {a, b, c})
        {
            const Eigen::Vector3d p = corner(v);
            s << "   vertex " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
        }
        s << "  endloop\n endfacet\n";
    };
    for (int f = 0; f < 6; ++f)
    {
        if (std::find(missingFaces.begin(), missingFaces.end(), f) != missingFaces.end())
        {
            continue;
        }
        triangle(faces[f][0], faces[f][1], faces[f][2]);
        triangle(faces[f][0], faces[f][2], faces[f][3]);
    }
    s << "endsolid box\n";
    return s.str();
}

// A sphere as an ascii STL: an icosahedron whose triangles are split in
// four `levels` times, the corners pushed out onto the sphere.
std::string sphereStl(const Eigen::Vector3d& centre, double radius, int levels)
{
    const double t = (1 + std::sqrt(5.0)) / 2;
    std::vector<Eigen::Vector3d> v{{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                   {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                   {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    std::vector<std::array<Eigen::Vector3d, 3>> triangles;
    const int faces[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                              {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                              {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                              {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (const auto& f : faces)
    {
        triangles.push_back({v[f[0]].normalized(), v[f[1]].normalized(), v[f[2]].normalized()});
    }
    for (int level = 0; level < levels; ++level)
    {
        std::vector<std::array<Eigen::Vector3d, 3>> finer;
        for (const auto& [a, b, c] : triangles)
        {
            const Eigen::Vector3d ab = (a + b).normalized();
            const Eigen::Vector3d bc = (b + c).normalized();
            const Eigen::Vector3d ca = (c + a).normalized();
            finer.push_back({a, ab, ca});
            finer.push_back({ab, b, bc});
            finer.push_back({ca, bc, c});
            finer.push_back({ab, bc, ca});
        }
        triangles = finer;
    }
    std::ostringstream s;
    s.precision(17);
    s << "solid sphere\n";
    for (const auto& triangle : triangles)
    {
        s << " facet normal 0 0 0\n  outer loop\n";
        for (const Eigen::Vector3d& corner : triangle)
        {
            const Eigen::Vector3d p = centre + radius * corner;
            s << "   vertex " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
        }
        s << "  endloop\n endfacet\n";
    }
    s << "endsolid sphere\n";
    return s.str();
}

Eigen::Vector3d at(const ParticleSet& p, std::size_t i)
{
    return Eigen::Vector3d(p.position[i][0], p.position[i][1], p.position[i][dim - 1]);
}

std::size_t count(const ParticleSet& p, ParticleType t)
{
    return p.count(t);
}

std::vector<std::size_t> ofType(const ParticleSet& p, ParticleType t)
{
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.type[i] == static_cast<std::uint8_t>(t))
        {
            out.push_back(i);
        }
    }
    return out;
}
} // namespace

TEST(ParticleSetup3D, TankWithWaterHasTheLatticeCounts)
{
    ISPH_THREE_DIMENSIONAL_SCENE("a 3D tank");
    const ParticleSet p = generateParticles(specFromText(tankCase()));
    EXPECT_EQ(count(p, ParticleType::fluid), 10u * 5u * 4u);
    // Wall particles: the lattice points one spacing round the cavity below
    // its top, (10 + 2)(4 + 2)(6 + 1) - 10 * 4 * 6; dummies: those deeper
    // than dx and at most 4 dx from the cavity (counted by hand once).
    EXPECT_EQ(count(p, ParticleType::wall), 264u);
    EXPECT_EQ(count(p, ParticleType::dummy), 1384u);
    // ids: fluid, then wall, then dummy.
    const auto rank = [&](std::size_t i)
    {
        return p.type[i] == static_cast<std::uint8_t>(ParticleType::fluid)  ? 0
               : p.type[i] == static_cast<std::uint8_t>(ParticleType::wall) ? 1
                                                                            : 2;
    };
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        EXPECT_EQ(p.id[i], static_cast<label>(i));
        if (i > 0)
        {
            EXPECT_LE(rank(i - 1), rank(i));
        }
    }
    // The floor's wall layer dx/2 below it, the dummies (k + 1/2) dx.
    for (const std::size_t i : ofType(p, ParticleType::wall))
    {
        const Eigen::Vector3d r = at(p, i);
        if (r.x() > 0 && r.x() < 1 && r.z() > 0 && r.z() < 0.4)
        {
            EXPECT_NEAR(r.y(), -0.05, 1e-12);
        }
    }
}

TEST(ParticleSetup3D, FluidKeepsClearOfTheSolid)
{
    ISPH_THREE_DIMENSIONAL_SCENE("a 3D tank");
    const double dx = 0.1;
    const ParticleSet p = generateParticles(specFromText(tankCase()));
    PointGrid3 solid(dx);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.type[i] != static_cast<std::uint8_t>(ParticleType::fluid))
        {
            solid.add(at(p, i));
        }
    }
    for (const std::size_t i : ofType(p, ParticleType::fluid))
    {
        const Eigen::Vector3d r = at(p, i);
        EXPECT_GE((solid.point(solid.nearest(r)) - r).norm(), 0.99 * dx) << r.transpose();
    }
}

TEST(ParticleSetup3D, BottomCornerHasAFullKernelSupport)
{
    ISPH_THREE_DIMENSIONAL_SCENE("a 3D tank");
    const double dx = 0.1;
    const double support = 2 * 1.3 * dx;
    const ParticleSet p = generateParticles(specFromText(tankCase()));
    // An interior particle of an infinite lattice: the lattice vectors
    // shorter than 2h (h = 1.3 dx, 3 dummy layers).
    std::size_t full = 0;
    for (int i = -3; i <= 3; ++i)
    {
        for (int j = -3; j <= 3; ++j)
        {
            for (int k = -3; k <= 3; ++k)
            {
                full += (i || j || k) && std::sqrt(i * i + j * j + k * k) * dx < support;
            }
        }
    }
    for (const Eigen::Vector3d corner :
         {Eigen::Vector3d(0.05, 0.05, 0.05), Eigen::Vector3d(0.95, 0.05, 0.35)})
    {
        std::size_t self = p.size();
        std::size_t neighbours = 0;
        for (std::size_t j = 0; j < p.size(); ++j)
        {
            const double d = (at(p, j) - corner).norm();
            if (d < 1e-9)
            {
                self = j;
            }
            else if (d < support)
            {
                ++neighbours;
            }
        }
        ASSERT_LT(self, p.size());
        EXPECT_EQ(p.type[self], static_cast<std::uint8_t>(ParticleType::fluid));
        EXPECT_EQ(neighbours, full) << "round " << corner.transpose();
    }
}

TEST(ParticleSetup3D, EachDummyBelongsToItsNearestWallParticle)
{
    ISPH_THREE_DIMENSIONAL_SCENE("a 3D tank");
    const ParticleSet p = generateParticles(specFromText(tankCase()));
    const std::vector<std::size_t> walls = ofType(p, ParticleType::wall);
    for (const std::size_t i : ofType(p, ParticleType::dummy))
    {
        ASSERT_GE(p.wallId[i], 0);
        const auto wall = static_cast<std::size_t>(p.wallId[i]);
        ASSERT_EQ(p.type[wall], static_cast<std::uint8_t>(ParticleType::wall));
        double nearest = 1e300;
        for (const std::size_t w : walls) // brute force, independent of the generator's grid
        {
            nearest = std::min(nearest, (at(p, w) - at(p, i)).norm());
        }
        EXPECT_NEAR((at(p, wall) - at(p, i)).norm(), nearest, 1e-12);
    }
}

TEST(ParticleSetup3D, HydrostaticPressureIsRhoGDepth)
{
    ISPH_THREE_DIMENSIONAL_SCENE("a 3D tank");
    const ParticleSet p = generateParticles(specFromText(tankCase()));
    for (const std::size_t i : ofType(p, ParticleType::fluid))
    {
        EXPECT_NEAR(p.pressure[i], 1000 * 9.81 * (0.5 - at(p, i).y()), 1e-9);
    }
    // A dummy under the floor carries the column above it.
    for (const std::size_t i : ofType(p, ParticleType::dummy))
    {
        const Eigen::Vector3d r = at(p, i);
        if (r.x() > 0 && r.x() < 1 && r.z() > 0 && r.z() < 0.4)
        {
            EXPECT_NEAR(p.pressure[i], 1000 * 9.81 * (0.5 - r.y()), 1e-9);
        }
    }
}

TEST(ParticleSetup3D, CylinderHoldsItsVolumeOfParticles)
{
    ISPH_THREE_DIMENSIONAL_SCENE("a 3D cylinder");
    const std::string text = "dimension 3; spacing 0.02;\n"
                             "domain { min (-1 -1 -1); max (2 2 2); }\n"
                             "fluid { column { type cylinder; base (0.5 0 0.5); axis (0 2 0);\n"
                             "                 radius 0.3; height 0.5; } }\n";
    const ParticleSet p = generateParticles(specFromText(text));
    const double expected = M_PI * 0.3 * 0.3 * 0.5 / std::pow(0.02, 3);
    EXPECT_NEAR(static_cast<double>(count(p, ParticleType::fluid)), expected, 0.03 * expected);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const Eigen::Vector3d r = at(p, i);
        EXPECT_LT(std::hypot(r.x() - 0.5, r.z() - 0.5), 0.3);
        EXPECT_GE(r.y(), 0);
        EXPECT_LT(r.y(), 0.5);
    }
}

TEST(ParticleSetup3D, StlCubeGivesTheParticlesOfTheBox)
{
    ISPH_THREE_DIMENSIONAL_SCENE("a 3D STL surface");
    test::TestDirectory dir;
    dir.write("constant/geometry/water.stl",
              boxStl(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0.5, 0.4)));
    dir.write("constant/geometry/block.stl",
              boxStl(Eigen::Vector3d(0.4, 0, 0.1), Eigen::Vector3d(0.6, 0.3, 0.3)));
    const std::string block = "    block { type box; min (0.4 0 0.1); max (0.6 0.3 0.3); }\n";
    const std::string blockStl = "    block { type stl; file \"constant/geometry/block.stl\"; }\n";
    const std::string boxWater =
        "    water { type box; min (0 0 0); max (1 0.5 0.4); clipToWalls yes; }\n";
    const std::string stlWater = "    water { type stl; file \"constant/geometry/water.stl\"; "
                                 "clipToWalls yes; }\n";
    const auto withBlock = [](std::string text, const std::string& wall)
    { return text.insert(text.rfind("}\n"), wall); };

    const ParticleSet fromBox =
        generateParticles(specFromText(withBlock(tankCase(boxWater), block)));
    const ParticleSet fromStl =
        generateParticles(specFromText(withBlock(tankCase(stlWater), blockStl), dir.path()));
    EXPECT_LT(count(fromBox, ParticleType::fluid), 200u); // the block took some
    ASSERT_EQ(fromBox.size(), fromStl.size());
    for (std::size_t i = 0; i < fromBox.size(); ++i)
    {
        EXPECT_EQ(fromBox.type[i], fromStl.type[i]);
        EXPECT_EQ(fromBox.wallId[i], fromStl.wallId[i]);
        EXPECT_NEAR((at(fromBox, i) - at(fromStl, i)).norm(), 0, 1e-12) << i;
    }
}

// A sphere (a curved, slanted surface: the inside by the crossings of a ray)
// holds its volume of particles, and as a wall keeps the fluid 0.99 dx off.
TEST(ParticleSetup3D, StlSphereHoldsItsVolume)
{
    ISPH_THREE_DIMENSIONAL_SCENE("a 3D STL surface");
    test::TestDirectory dir;
    const fs::path file =
        dir.write("sphere.stl", sphereStl(Eigen::Vector3d(0.5, 0.5, 0.5), 0.3, 3));
    const TriangleMesh mesh = readStlFile(file);
    EXPECT_EQ(mesh.triangles.size(), 1280u);
    EXPECT_EQ(countEdgeDefects(mesh).open, 0u);
    const std::string region = "dimension 3; spacing 0.02;\n"
                               "domain { min (-1 -1 -1); max (2 2 2); }\n"
                               "fluid { ball { type stl; file \"sphere.stl\"; } }\n";
    const ParticleSet ball = generateParticles(specFromText(region, dir.path()));
    const double dx3 = std::pow(0.02, 3);
    const double fluid = static_cast<double>(count(ball, ParticleType::fluid));
    EXPECT_NEAR(fluid, enclosedVolume(mesh) / dx3, 0.02 * enclosedVolume(mesh) / dx3);
    EXPECT_NEAR(fluid, 4.0 / 3 * M_PI * std::pow(0.3, 3) / dx3, 0.03 * fluid);
    for (std::size_t i = 0; i < ball.size(); ++i)
    {
        EXPECT_LT((at(ball, i) - Eigen::Vector3d(0.5, 0.5, 0.5)).norm(), 0.3);
    }

    const std::string wall = "dimension 3; spacing 0.05;\n"
                             "domain { min (-1 -1 -1); max (2 2 2); }\n"
                             "fluid { water { type box; min (0 0 0); max (1 1 1); "
                             "clipToWalls yes; } }\n"
                             "walls { ball { type stl; file \"sphere.stl\"; } }\n";
    const ParticleSet p = generateParticles(specFromText(wall, dir.path()));
    PointGrid3 solid(0.05);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.type[i] != static_cast<std::uint8_t>(ParticleType::fluid))
        {
            solid.add(at(p, i));
        }
    }
    ASSERT_GT(solid.size(), 0u);
    for (const std::size_t i : ofType(p, ParticleType::fluid))
    {
        const Eigen::Vector3d r = at(p, i);
        EXPECT_GE((solid.point(solid.nearest(r)) - r).norm(), 0.99 * 0.05);
        EXPECT_GT((r - Eigen::Vector3d(0.5, 0.5, 0.5)).norm(), 0.3);
    }
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.type[i] != static_cast<std::uint8_t>(ParticleType::fluid))
        {
            EXPECT_LT((at(p, i) - Eigen::Vector3d(0.5, 0.5, 0.5)).norm(), 0.3);
        }
    }
}

// A solid thicker than the layers: its core, deeper than (1 + dummyLayers)
// dx, stays empty whether it is a box or an STL surface.
TEST(ParticleSetup3D, ThickStlSolidIsTheBoxSolid)
{
    ISPH_THREE_DIMENSIONAL_SCENE("a 3D STL surface");
    test::TestDirectory dir;
    dir.write("block.stl", boxStl(Eigen::Vector3d(0.3, 0, 0), Eigen::Vector3d(1.3, 1, 1)));
    const auto scene = [](const std::string& block)
    {
        return "dimension 3; spacing 0.1;\n"
               "domain { min (-1 -1 -1); max (2 2 2); }\n"
               "fluid { water { type box; min (0 0 0); max (0.3 0.3 0.3); } }\n"
               "walls { block { " +
               block + " } }\n";
    };
    const ParticleSet box =
        generateParticles(specFromText(scene("type box; min (0.3 0 0); max (1.3 1 1);")));
    const ParticleSet stl =
        generateParticles(specFromText(scene("type stl; file \"block.stl\";"), dir.path()));
    // The block's lattice points at most 4 dx deep: 10^3 less the 2^3 core.
    EXPECT_EQ(box.size() - count(box, ParticleType::fluid), 1000u - 8u);
    ASSERT_EQ(box.size(), stl.size());
    for (std::size_t i = 0; i < box.size(); ++i)
    {
        EXPECT_EQ(box.type[i], stl.type[i]);
        EXPECT_NEAR((at(box, i) - at(stl, i)).norm(), 0, 1e-12) << i;
    }
}

// The same cube as a binary STL: 12 triangles on 8 merged corners, enclosing 0.2 m^3.
TEST(ParticleSetup3D, BinaryStlIsReadAsTheAsciiOne)
{
    test::TestDirectory dir;
    std::string bytes(80, ' ');
    bytes.replace(0, 10, "binary box");
    const auto put = [&](const void* data, std::size_t size)
    { bytes.append(static_cast<const char*>(data), size); };
    const std::uint32_t count = 12;
    put(&count, 4);
    const Eigen::Vector3d lo(0, 0, 0);
    const Eigen::Vector3d hi(1, 0.5, 0.4);
    const TriangleMesh ascii = readStlFile(dir.write("ascii.stl", boxStl(lo, hi)));
    for (const auto& t : ascii.triangles)
    {
        const float normal[3] = {0, 0, 0};
        put(normal, sizeof(normal));
        for (const int v : t)
        {
            const float corner[3] = {static_cast<float>(ascii.vertices[v].x()),
                                     static_cast<float>(ascii.vertices[v].y()),
                                     static_cast<float>(ascii.vertices[v].z())};
            put(corner, sizeof(corner));
        }
        const std::uint16_t attributes = 0;
        put(&attributes, 2);
    }
    const TriangleMesh binary = readStlFile(dir.write("binary.stl", bytes));
    EXPECT_EQ(binary.triangles.size(), 12u);
    EXPECT_EQ(binary.vertices.size(), 8u);
    EXPECT_EQ(countEdgeDefects(binary).open, 0u);
    EXPECT_EQ(countEdgeDefects(binary).overShared, 0u);
    EXPECT_NEAR(enclosedVolume(binary), 0.2, 1e-7);
    EXPECT_NEAR(surfaceArea(binary), 2 * (0.5 + 0.2 + 0.4), 1e-6);
}

TEST(ParticleSetup3D, BudgetIsCheckedIn3D)
{
    ISPH_THREE_DIMENSIONAL_SCENE("a 3D tank");
    std::string text = tankCase();
    text.replace(text.find("spacing 0.1;"), 12, "spacing 1e-4;");
    expectParts(errorOf(text), {"system/particleSetupDict:2: keyword 'spacing': 0.0001 m",
                                "would make about 2.0e11", "maxParticles"});
    // The estimate: 10 x 5 x 4 fluid; the tank's floor and sides times 4 layers.
    const ParticleEstimate estimate = estimateParticles(specFromText(tankCase()));
    EXPECT_NEAR(estimate.fluid, 200, 1e-9);
    EXPECT_NEAR(estimate.solid, (10 * 4 + 2 * 6 * (10 + 4)) * 4, 1e-9);
}

TEST(ParticleSetup3D, RegionOutsideTheDomainIsAnError)
{
    ISPH_THREE_DIMENSIONAL_SCENE("a 3D tank");
    std::string text = tankCase("    water { type box; min (0 0 0); max (1 0.5 2.5); }\n");
    expectParts(errorOf(text), {"system/particleSetupDict:7", "fluid region 'water'", "(1 0.5 2.5)",
                                "outside the domain (-1 -1 -1) - (2 2 2)"});
    text = tankCase();
    text.replace(text.find("max (2 2 2)"), 11, "max (2 2 0.5)");
    expectParts(errorOf(text),
                {"wall 'tank'", "particle at", "outside the domain", "enlarge the domain"});
}

TEST(ParticleSetup3D, OpenStlIsAnErrorNamingItsOpenEdges)
{
    ISPH_THREE_DIMENSIONAL_SCENE("a 3D STL surface");
    test::TestDirectory dir;
    // The cube without its top: two triangles missing, a rim of 4 open edges.
    dir.write("open.stl", boxStl(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0.5, 0.4), {3}));
    const std::string message =
        errorOf(tankCase("    water { type stl; file \"open.stl\"; }\n"), dir.path());
    expectParts(message, {"fluid region 'water'", "system/particleSetupDict:7", "open.stl",
                          "not closed", "4 open edges"});
    TriangleMesh mesh;
    EXPECT_EQ(countEdgeDefects(mesh).open, 0u);
}

TEST(ParticleSetup3D, MissingStlNamesTheFileAndTheLine)
{
    ISPH_THREE_DIMENSIONAL_SCENE("a 3D STL surface");
    test::TestDirectory dir;
    const std::string message = errorOf(
        tankCase("    water { type stl; file \"constant/geometry/none.stl\"; }\n"), dir.path());
    expectParts(message, {"system/particleSetupDict:7", "none.stl", "no such file"});
    dir.write("garbage.stl", "this is not an STL file\n");
    const std::string garbage =
        errorOf(tankCase("    water { type stl; file \"garbage.stl\"; }\n"), dir.path());
    expectParts(garbage, {"system/particleSetupDict:7", "garbage.stl"});
}

TEST(ParticleSetup3D, FluidInsideASolidNamesBoth)
{
    ISPH_THREE_DIMENSIONAL_SCENE("a 3D tank");
    std::string text = tankCase("    water { type box; min (0.4 0 0.1); max (0.6 0.2 0.3); }\n");
    text.insert(text.rfind("}\n"), "    block { type box; min (0.3 0 0); max (0.7 0.3 0.4); }\n");
    expectParts(errorOf(text),
                {"fluid region 'water'", "wall 'block'", "inside the solid", "clipToWalls"});
    std::string clipped =
        tankCase("    water { type box; min (0.4 0 0.1); max (0.6 0.2 0.3); clipToWalls yes; }\n");
    clipped.insert(clipped.rfind("}\n"),
                   "    block { type box; min (0.3 0 0); max (0.7 0.3 0.4); }\n");
    expectParts(errorOf(clipped), {"fluid region 'water'", "wall 'block'", "no particles"});
}

// The reader knows both dimensions' types in either build.
// A misspelt keyword of a 3D shape is warned about; clipToWalls says what it dropped.
TEST(ParticleSetup3D, UnknownKeywordsAndClippingAreWarnedAbout)
{
    ISPH_THREE_DIMENSIONAL_SCENE("a 3D tank");
    std::string text = tankCase("    water { type box; min (0 0 0); max (1 0.5 0.4); "
                                "clipToWalls yes; }\n");
    text.insert(text.rfind("}\n"), "    post { type cylinder; base (0.5 0 0.2); axis (0 1 0); "
                                   "radius 0.1; height 0.6; hieght 0.6; }\n");
    std::ostringstream warnings;
    const ParticleSetupSpec spec =
        readParticleSetupSpec(Dictionary::readString(text, setupFile), sphSchemes(),
                              physicalProperties(), gravity(), &warnings);
    expectParts(warnings.str(), {"unknown keyword 'hieght'", "'height'"});
    std::ostringstream clipped;
    const ParticleSet p = generateParticles(spec, &clipped);
    expectParts(clipped.str(), {"fluid region 'water'", "clipToWalls: dropped",
                                "inside the solid of wall 'post'"});
    EXPECT_LT(count(p, ParticleType::fluid), 200u);
}

TEST(ParticleSetup3D, TypesOfTheOtherDimensionAreErrors)
{
    expectParts(errorOf(tankCase("    water { type polygon; points ((0 0) (1 0) (1 1)); }\n")),
                {"system/particleSetupDict:7", "fluid region 'water'", "'polygon'",
                 "two-dimensional", "box cylinder stl"});
    std::string text = tankCase();
    text.insert(text.rfind("}\n"), "    line { type polyline; points ((0 0) (1 0)); }\n");
    expectParts(errorOf(text), {"system/particleSetupDict:12", "wall 'line'", "'polyline'",
                                "tank box cylinder stl"});
    const std::string base = "spacing 0.1;\n"
                             "domain { min (-1 -1 0); max (2 2 0); }\n"
                             "fluid { water { type box; min (0 0 0); max (1 0.5 0); } }\n";
    expectParts(errorOf(base + "walls\n{\n    tank { type tank; min (0 0 0); max (1 1 1); }\n}\n"),
                {"system/particleSetupDict:6", "wall 'tank'", "'tank'", "three-dimensional",
                 "polyline box"});
    expectParts(errorOf(base + "walls\n{\n    post { type cylinder; base (0 0 0); }\n}\n"),
                {"system/particleSetupDict:6", "wall 'post'", "'cylinder'", "polyline box"});
}

TEST(ParticleSetup3D, CaseOfTheOtherDimensionIsAnError)
{
    const std::string twoD = "spacing 0.1;\n"
                             "domain { min (-1 -1 0); max (2 2 0); }\n"
                             "fluid { water { type box; min (0 0 0); max (1 0.5 0); } }\n";
    if constexpr (dim == 3)
    {
        expectParts(errorOf("dimension 2;\n" + twoD),
                    {"system/particleSetupDict:1", "keyword 'dimension'", "2-dimensional",
                     "built for dim = 3"});
        expectParts(errorOf(twoD), {"system/particleSetupDict", "no keyword 'dimension'",
                                    "2-dimensional", "built for dim = 3"});
        EXPECT_EQ(errorOf(tankCase()), "(no error)");
    }
    else
    {
        expectParts(errorOf(tankCase()), {"system/particleSetupDict:1", "keyword 'dimension'",
                                          "3-dimensional", "built for dim = 2"});
        // The keyword is accepted where it agrees.
        EXPECT_EQ(errorOf("dimension 2;\n" + twoD), "(no error)");
    }
}

TEST(ParticleSetup3D, DimensionMustBeTwoOrThree)
{
    expectParts(errorOf("spacing 0.1;\ndimension 4;\n"),
                {"system/particleSetupDict:2", "'dimension'", "expected 2 or 3", "'4'"});
    expectParts(errorOf("spacing 0.1;\ndimension three;\n"),
                {"system/particleSetupDict:2", "'dimension'", "expected 2 or 3", "'three'"});
}

// The program on a 3D case with an STL wall: it reads the surface, writes
// the particles the library makes, prints 3 components, and stops on a
// missing surface naming the file and the line.
TEST(ParticleSetup3D, ProgramBuildsA3DCaseWithAnStlWall)
{
    ISPH_THREE_DIMENSIONAL_SCENE("a 3D case");
    const fs::path program = fs::path(ISPH_BIN_DIR) / "particleSetup";
    if (!fs::exists(program))
    {
        GTEST_SKIP() << program << " is not built";
    }
    test::TestDirectory dir;
    dir.write("constant/geometry/rock.stl",
              boxStl(Eigen::Vector3d(0.3, 0, 0.1), Eigen::Vector3d(0.5, 0.2, 0.3)));
    std::string text = tankCase("    water { type box; min (0 0 0); max (1 0.5 0.4); "
                                "clipToWalls yes; }\n");
    text.insert(text.rfind("}\n"), "    rock { type stl; file \"constant/geometry/rock.stl\"; }\n");
    dir.write(setupFile, text);
    dir.write("system/sphSchemes", "smoothingLengthRatio 1.3;\n");
    dir.write("constant/physicalProperties", "rho [1 -3 0 0 0 0 0] 1000;\n");
    dir.write("constant/g", "dimensions [0 1 -2 0 0 0 0]; value (0 -9.81 0);\n");
    const auto run = [&](const std::string& logName)
    {
        const fs::path log = dir.path() / logName;
        const int status = std::system(
            (program.string() + " -case " + dir.path().string() + " > " + log.string() + " 2>&1")
                .c_str());
        std::ifstream in(log);
        std::stringstream text;
        text << in.rdbuf();
        return std::make_pair(WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str());
    };
    const auto [status, log] = run("log.particleSetup");
    ASSERT_EQ(status, 0) << log;
    expectParts(log, {"Bounding box     (-0.35 -0.35 -0.35) - (1.35 0.55 0.75)"});
    const ParticleFile written = readParticleFile(dir.path() / "0/particles.vtp");
    const ParticleSet expected = generateParticles(specFromText(text, dir.path()));
    ASSERT_EQ(written.particles.size(), expected.size());
    EXPECT_LT(count(expected, ParticleType::fluid), 200u); // the rock took some
    for (std::size_t i = 0; i < expected.size(); ++i)
    {
        EXPECT_EQ(written.particles.type[i], expected.type[i]);
        EXPECT_NEAR((written.particles.position[i] - expected.position[i]).norm(), 0, 1e-12);
    }

    fs::remove(dir.path() / "constant/geometry/rock.stl");
    const auto [brokenStatus, message] = run("log.broken");
    EXPECT_NE(brokenStatus, 0);
    expectParts(message, {"FOAM FATAL ERROR", "particleSetupDict:12", "wall 'rock'", "rock.stl",
                          "no such file"});
}
