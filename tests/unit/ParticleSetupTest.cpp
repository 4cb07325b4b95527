// The particle generator (src/setup) and the particleSetup program.
#include "TwoDimensionalScene.hpp"
#include "core/FatalError.hpp"
#include "dictionary/Dictionary.hpp"
#include "setup/ParticleGenerator.hpp"
#include "setup/ParticleSetupSpecReader.hpp"
#include "setup/Polygon.hpp"

#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

using namespace isph;
namespace fs = std::filesystem;

namespace
{
const fs::path sourceDir = ISPH_SOURCE_DIR;
const fs::path damBreakDir = sourceDir / "tutorials/damBreak";

Dictionary sphSchemes(double ratio = 1.3)
{
    return Dictionary::readString("smoothingLengthRatio " + std::to_string(ratio) + ";",
                                  "system/sphSchemes");
}
Dictionary physicalProperties()
{
    return Dictionary::readString("rho [1 -3 0 0 0 0 0] 1000;", "constant/physicalProperties");
}
Dictionary gravity()
{
    return Dictionary::readString("dimensions [0 1 -2 0 0 0 0]; value (0 -9.81 0);", "constant/g");
}

ParticleSetupSpec specFromText(const std::string& setupText)
{
    return readParticleSetupSpec(Dictionary::readString(setupText, "system/particleSetupDict"),
                                 sphSchemes(), physicalProperties(), gravity());
}

ParticleSet damBreakParticles()
{
    const ParticleSetupSpec spec =
        readParticleSetupSpec(Dictionary::readFile(damBreakDir / "system/particleSetupDict"),
                              Dictionary::readFile(damBreakDir / "system/sphSchemes"),
                              Dictionary::readFile(damBreakDir / "constant/physicalProperties"),
                              Dictionary::readFile(damBreakDir / "constant/g"));
    return generateParticles(spec);
}

// Smallest distance from any particle of type a to any of type b (brute
// force: an independent check of the generator's grid).
double smallestDistance(const ParticleSet& p, ParticleType a, ParticleType b)
{
    double smallest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.type[i] != static_cast<std::uint8_t>(a))
        {
            continue;
        }
        for (std::size_t j = 0; j < p.size(); ++j)
        {
            if (p.type[j] == static_cast<std::uint8_t>(b))
            {
                smallest = std::min(smallest, (p.position[i] - p.position[j]).norm());
            }
        }
    }
    return smallest;
}

std::size_t nearestParticle(const ParticleSet& p, double x, double y)
{
    std::size_t best = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (std::hypot(p.position[i][0] - x, p.position[i][1] - y) <
            std::hypot(p.position[best][0] - x, p.position[best][1] - y))
        {
            best = i;
        }
    }
    return best;
}

std::size_t neighboursWithin(const ParticleSet& p, std::size_t i, double radius)
{
    std::size_t n = 0;
    for (std::size_t j = 0; j < p.size(); ++j)
    {
        if (j != i && (p.position[j] - p.position[i]).norm() < radius)
        {
            ++n;
        }
    }
    return n;
}

std::string errorOf(const std::string& setupText)
{
    try
    {
        generateParticles(specFromText(setupText));
    }
    catch (const FatalError& e)
    {
        return e.what();
    }
    return "(no error)";
}

const std::string domainText = "spacing 0.02;\ndomain { min (-0.5 -0.5 0); max (3 3 0); }\n";
} // namespace

TEST(ParticleSetup, DamBreakColumnIsTheLattice)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    const ParticleSet p = damBreakParticles();
    const double dx = 0.02;
    EXPECT_DOUBLE_EQ(p.spacing, dx);
    ASSERT_EQ(p.count(ParticleType::fluid), 5000u);
    // Wall layer: 150 down the left wall, the corner, 425 along the bed;
    // dummy layer k: 576 + 2k (the mitred corner grows with the depth).
    EXPECT_EQ(p.count(ParticleType::wall), 576u);
    EXPECT_EQ(p.count(ParticleType::dummy), 578u + 580u + 582u);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        EXPECT_EQ(p.id[i], static_cast<label>(i));
        EXPECT_DOUBLE_EQ(p.density[i], 1000.0);
        EXPECT_EQ(p.velocity[i].norm(), 0.0);
        if (isFluid(p.type[i]))
        {
            // ((i + 1/2) dx, (j + 1/2) dx) inside [0,1] x [0,2]
            const double fx = p.position[i][0] / dx - 0.5;
            const double fy = p.position[i][1] / dx - 0.5;
            EXPECT_NEAR(fx, std::round(fx), 1e-9);
            EXPECT_NEAR(fy, std::round(fy), 1e-9);
            EXPECT_GT(p.position[i][0], 0.0);
            EXPECT_LT(p.position[i][0], 1.0);
            EXPECT_GT(p.position[i][1], 0.0);
            EXPECT_LT(p.position[i][1], 2.0);
        }
    }
}

TEST(ParticleSetup, DamBreakWallsKeepTheirDistanceAndBelongToWallParticles)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    const ParticleSet p = damBreakParticles();
    const double dx = p.spacing;
    EXPECT_GE(smallestDistance(p, ParticleType::fluid, ParticleType::wall), 0.99 * dx);
    EXPECT_GE(smallestDistance(p, ParticleType::fluid, ParticleType::dummy), 0.99 * dx);
    // No two solid particles closer than dx/2.
    EXPECT_GE(smallestDistance(p, ParticleType::wall, ParticleType::dummy), 0.5 * dx);
    // Each dummy's wallId is a wall particle, the nearest one.
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.type[i] != static_cast<std::uint8_t>(ParticleType::dummy))
        {
            EXPECT_EQ(p.wallId[i], -1);
            continue;
        }
        const label w = p.wallId[i];
        ASSERT_GE(w, 0);
        ASSERT_LT(w, static_cast<label>(p.size()));
        EXPECT_EQ(p.type[w], static_cast<std::uint8_t>(ParticleType::wall));
        // Nothing in the solid reaches deeper than the last dummy layer.
        EXPECT_LE((p.position[i] - p.position[w]).norm(), 3 * std::sqrt(2.0) * dx + 1e-9);
    }
    // The outermost layer is 3.5 dx behind the wall lines.
    double lowest = 0;
    for (const Vector& r : p.position)
    {
        lowest = std::min(lowest, r[1]);
    }
    EXPECT_NEAR(lowest, -3.5 * dx, 1e-12);
}

TEST(ParticleSetup, DummyLayersCompleteTheKernelSupportAtTheCorner)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    EXPECT_EQ(dummyLayersForKernel(1.3), 3);
    EXPECT_EQ(dummyLayersForKernel(1.5), 3);
    EXPECT_EQ(dummyLayersForKernel(1.0), 2);

    const ParticleSet p = damBreakParticles();
    const double dx = p.spacing;
    const double support = 2 * 1.3 * dx;
    const std::size_t interior = nearestParticle(p, 0.51, 1.01);
    const std::size_t corner = nearestParticle(p, 0.01, 0.01);
    const std::size_t bed = nearestParticle(p, 0.51, 0.01);
    const std::size_t side = nearestParticle(p, 0.01, 1.01);
    ASSERT_TRUE(isFluid(p.type[corner]));
    const double full = static_cast<double>(neighboursWithin(p, interior, support));
    EXPECT_GT(full, 15.0);
    for (const std::size_t i : {corner, bed, side})
    {
        EXPECT_NEAR(neighboursWithin(p, i, support) / full, 1.0, 0.05)
            << "at (" << p.position[i][0] << ", " << p.position[i][1] << ")";
    }
}

TEST(ParticleSetup, DamBreakStartsHydrostatic)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    const ParticleSet p = damBreakParticles();
    const double rhoG = 1000 * 9.81;
    const std::size_t bottom = nearestParticle(p, 0.51, 0.01);
    const std::size_t top = nearestParticle(p, 0.51, 1.99);
    EXPECT_NEAR(p.pressure[bottom], rhoG * (2 - 0.01), 1e-6);
    EXPECT_NEAR(p.pressure[top], rhoG * 0.01, 1e-6);
    // Wall under the column: the water column above it; dummy likewise.
    const std::size_t wallUnder = nearestParticle(p, 0.51, -0.01);
    EXPECT_EQ(p.type[wallUnder], static_cast<std::uint8_t>(ParticleType::wall));
    EXPECT_NEAR(p.pressure[wallUnder], rhoG * 2.01, 1e-6);
    const std::size_t dummyUnder = nearestParticle(p, 0.51, -0.05);
    EXPECT_NEAR(p.pressure[dummyUnder], rhoG * 2.05, 1e-6);
    // The side wall beside the water, and the dry bed and wall above the water.
    const std::size_t sideWall = nearestParticle(p, -0.01, 1.01);
    EXPECT_NEAR(p.pressure[sideWall], rhoG * 0.99, 1e-6);
    EXPECT_EQ(p.pressure[nearestParticle(p, 5.01, -0.01)], 0.0);
    EXPECT_EQ(p.pressure[nearestParticle(p, -0.01, 2.51)], 0.0);
}

TEST(ParticleSetup, WedgeOverAGentleSlope)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    // A beach of slope 1:20 from a vertical wall at x = 0, water up to
    // y = 0.1 over it: the triangle (0,0) (2,0.1) (0,0.1), area 0.1 m^2.
    const double dx = 0.01;
    const ParticleSet p = generateParticles(specFromText(R"(
        spacing 0.01;
        domain { min (-0.1 -0.1 0); max (4.1 0.5 0); }
        fluid { wedge { type polygon; points ((0 0) (2 0.1) (0 0.1)); } }
        walls { beach { type polyline; points ((0 0.3) (0 0) (4 0.2)); } }
    )"));
    // Independently: the lattice points inside the triangle, by their height
    // delta above the slope line.  Wall particles sit dx/2 below the line at
    // spacing ~dx, so a point is certainly kept when delta >= 0.49 dx and
    // certainly dropped when (delta + dx/2)^2 + (dx/2)^2 < (0.99 dx)^2.
    const double lineNorm = std::sqrt(1 + 1.0 / 400);
    std::size_t certainlyKept = 0;
    std::size_t possiblyKept = 0;
    for (int j = 0; j < 10; ++j)
    {
        for (int i = 0; i < 200; ++i)
        {
            const double x = (i + 0.5) * dx;
            const double y = (j + 0.5) * dx;
            const double delta = (y - x / 20) / lineNorm;
            if (delta <= 0)
            {
                continue;
            }
            certainlyKept += delta >= 0.49 * dx;
            possiblyKept += std::pow(delta + 0.5 * dx, 2) + std::pow(0.5 * dx, 2) >=
                            std::pow(0.99 * dx, 2) - 1e-15;
        }
    }
    const std::size_t fluid = p.count(ParticleType::fluid);
    EXPECT_GE(fluid, certainlyKept);
    EXPECT_LE(fluid, possiblyKept);
    // ... and near area / dx^2 less about half a row along the slope.
    EXPECT_NEAR(static_cast<double>(fluid), 1000.0 - 0.5 * 200, 60.0);
    EXPECT_GE(smallestDistance(p, ParticleType::fluid, ParticleType::wall), 0.99 * dx);
    // Each layer at depth d: about one particle per dx of its path, the
    // wall's length plus the two legs d tan(turn/2) of the mitred corner.
    const double wallLength = 0.3 + 4 * lineNorm;
    const double turn = M_PI / 2 + std::atan(1.0 / 20);
    const auto layerParticles = [&](int k)
    { return (wallLength + 2 * (k + 0.5) * dx * std::tan(turn / 2)) / dx; };
    EXPECT_NEAR(static_cast<double>(p.count(ParticleType::wall)), layerParticles(0), 2.0);
    EXPECT_NEAR(static_cast<double>(p.count(ParticleType::dummy)),
                layerParticles(1) + layerParticles(2) + layerParticles(3), 6.0);
    // A fluid particle at the slope sees a full kernel support below it.
    const std::size_t interior = nearestParticle(p, 0.205, 0.075);
    const std::size_t slope = nearestParticle(p, 1.005, 0.065);
    ASSERT_TRUE(isFluid(p.type[slope]));
    EXPECT_NEAR(static_cast<double>(neighboursWithin(p, slope, 2.6 * dx)) /
                    neighboursWithin(p, interior, 2.6 * dx),
                1.0, 0.1);
}

TEST(ParticleSetup, SolidBlockIsHollowAndKeepsTheFluidOut)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    // The pool is drawn over the block, so it asks for the points inside the
    // block to be dropped (without clipToWalls they are an error).
    const ParticleSet p = generateParticles(specFromText(domainText + R"(
        fluid { pool { type box; min (0 0 0); max (2 1 0); clipToWalls yes; } }
        walls { block { type box; min (0.8 0 0); max (1.2 0.4 0); } }
    )"));
    const double dx = 0.02;
    // The block [0.8,1.2] x [0,0.4] removes 20 x 20 lattice points, and the
    // ones within 0.99 dx of its wall layer (dx/2 inside it) are none more.
    EXPECT_EQ(p.count(ParticleType::fluid), 100u * 50u - 20u * 20u);
    // Layers at 0.5, 1.5, 2.5, 3.5 dx inside: rings of 4 (20 - 2k - 1) points.
    EXPECT_EQ(p.count(ParticleType::wall), 4u * 19u);
    EXPECT_EQ(p.count(ParticleType::dummy), 4u * (17u + 15u + 13u));
    EXPECT_GE(smallestDistance(p, ParticleType::fluid, ParticleType::wall), 0.99 * dx);
}

// Every point of the solid band behind a wall (from the wall layer to the
// depth of the last layer) must have a solid particle within 0.8 dx (a square lattice has every
// point within dx/sqrt(2) of one), and no two solid particles may be closer than dx/2.
void expectSolidBandFilled(const ParticleSet& p, const PointChain& wall, bool solidBelow)
{
    const double dx = p.spacing;
    double closest = std::numeric_limits<double>::infinity();
    std::vector<Point2> solid;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (!isFluid(p.type[i]))
        {
            solid.emplace_back(p.position[i][0], p.position[i][1]);
        }
    }
    for (std::size_t i = 0; i < solid.size(); ++i)
    {
        for (std::size_t j = i + 1; j < solid.size(); ++j)
        {
            closest = std::min(closest, (solid[i] - solid[j]).norm());
        }
    }
    EXPECT_GE(closest, 0.5 * dx);
    std::size_t sampled = 0;
    for (double x = -0.2; x <= 1.2; x += dx / 4)
    {
        for (double y = -0.2; y <= 0.9; y += dx / 4)
        {
            const Point2 q(x, y);
            const double vee = 2 * std::abs(x - 0.5); // the wall line y = 2 |x - 1/2|
            const double depth = distanceToChain(wall, false, q);
            if ((y < vee) != solidBelow || depth < 0.5 * dx || depth > 3.9 * dx ||
                std::abs(x - 0.5) > 0.4)
            {
                continue;
            }
            ++sampled;
            double nearest = std::numeric_limits<double>::infinity();
            for (const Point2& r : solid)
            {
                nearest = std::min(nearest, (r - q).norm());
            }
            EXPECT_LE(nearest, 0.8 * dx) << "gap at (" << x << ", " << y << ")";
        }
    }
    EXPECT_GT(sampled, 1000u);
}

TEST(ParticleSetup, SharpCornersHaveNoGapsAndNoOverlaps)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    const PointChain vee = {{0, 1}, {0.5, 0}, {1, 1}};
    const std::string walls = "walls { vee { type polyline; points ((0 1) (0.5 0) (1 1)); ";
    // Water in the V: the solid's corner is convex (127 degrees): an arc.
    const ParticleSet valley = generateParticles(
        specFromText(domainText + "fluid { w { type box; min (0.3 0.5 0); max (0.7 0.8 0); } }\n" +
                     walls + "} }"));
    expectSolidBandFilled(valley, vee, true);
    // Water below a V-shaped roof: the solid's corner is concave: cut.
    const ParticleSet roof = generateParticles(specFromText(
        domainText + "fluid { w { type box; min (0.3 -0.4 0); max (0.7 -0.1 0); } }\n" + walls +
        "fluidSide right; } }"));
    expectSolidBandFilled(roof, vee, false);
}

TEST(ParticleSetup, BadGeometryNamesTheFileAndTheRegion)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    const auto expectError = [](const std::string& text, const std::vector<std::string>& parts)
    {
        const std::string message = errorOf(text);
        for (const std::string& part : parts)
        {
            EXPECT_NE(message.find(part), std::string::npos) << "expected '" << part << "' in:\n"
                                                             << message;
        }
    };
    const std::string file = "system/particleSetupDict";
    expectError(domainText + "fluid { column { type box; min (0 0 0); max (4 1 0); } }",
                {file, "fluid region 'column'", "outside the domain"});
    expectError(domainText + "fluid { c { type box; min (0 0 0); max (1 1 0); } }\n"
                             "walls { tank { type polyline; points ((0 1) (0 -1)); } }",
                {file, "wall 'tank'", "outside the domain"});
    expectError(domainText + "fluid { c { type box; min (0 0 0); max (1 1 0); } }\n"
                             "walls { tank { type polyline; points ((-0.45 1) (-0.45 0)); } }",
                {file, "wall 'tank'", "outside the domain", "enlarge"});
    expectError(domainText + "fluid { bow { type polygon; points ((0 0) (1 1) (1 0) (0 1)); } }",
                {file, "fluid region 'bow'", "intersects itself"});
    expectError(domainText + "fluid { thin { type polygon; points ((0 0) (1 1)); } }",
                {file, "fluid region 'thin'", "at least 3 points"});
    expectError("spacing 0;\ndomain { min (0 0 0); max (1 1 0); }\n"
                "fluid { c { type box; min (0 0 0); max (1 1 0); } }",
                {file, "spacing", "positive"});
    expectError("spacing -0.02;\ndomain { min (0 0 0); max (1 1 0); }\n"
                "fluid { c { type box; min (0 0 0); max (1 1 0); } }",
                {file, "spacing", "positive"});
    expectError(domainText +
                    "fluid { tiny { type box; min (0.001 0.001 0); max (0.005 0.005 0); } }",
                {file, "fluid region 'tiny'", "no particles"});
    expectError(domainText + "fluid { hidden { type box; min (0.5 0.5 0); max (1 1 0); } }\n"
                             "walls { b { type box; min (0.4 0.4 0); max (1.1 1.1 0); } }\n",
                {file, "fluid region 'hidden'", "625 of its 625", "wall 'b'", "inside the solid"});
    expectError(
        domainText +
            "fluid { hidden { type box; min (0.5 0.5 0); max (1 1 0); clipToWalls yes; } }\n"
            "walls { b { type box; min (0.4 0.4 0); max (1.1 1.1 0); } }\n",
        {file, "fluid region 'hidden'", "no particles", "inside a solid"});
    expectError(domainText + "fluid { flat { type box; min (0 1 0); max (1 1 0); } }",
                {file, "fluid region 'flat'", "min"});
    expectError(domainText + "fluid { c { type box; min (0 0 0); max (1 1 0); } }\n"
                             "walls { w { type box; min (1 0 0); max (0.5 1 0); } }",
                {file, "wall 'w'", "min"});
    expectError(domainText + "fluid { round { type circle; } }",
                {file, "fluid region 'round'", "circle", "box polygon"});
    expectError(domainText + "fluid { c { type box; min (0 0 0); max (1 1 0); } }\n"
                             "walls { w { type spline; } }",
                {file, "wall 'w'", "spline", "polyline box"});
}

TEST(ParticleSetup, PolygonGeometry)
{
    const PointChain square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    EXPECT_DOUBLE_EQ(signedArea(square), 1.0);
    EXPECT_TRUE(polygonContains(square, Point2(0.5, 0.5)));
    EXPECT_FALSE(polygonContains(square, Point2(1.5, 0.5)));
    EXPECT_FALSE(findSelfIntersection(square, true).has_value());
    EXPECT_TRUE(findSelfIntersection({{0, 0}, {1, 1}, {1, 0}, {0, 1}}, true).has_value());
    // A polyline doubling back on itself overlaps.
    EXPECT_TRUE(findSelfIntersection({{0, 0}, {2, 0}, {1, 0}}, false).has_value());
    EXPECT_NEAR(distanceToChain(square, true, Point2(0.5, 0.2)), 0.2, 1e-15);
}

namespace
{
struct TemporaryCase
{
    fs::path dir;
    explicit TemporaryCase(const fs::path& tutorial)
    {
        dir = fs::temp_directory_path() / ("isphParticleSetupTest." + std::to_string(::getpid()) +
                                           "." + tutorial.filename().string());
        fs::remove_all(dir);
        fs::copy(tutorial, dir, fs::copy_options::recursive);
    }
    ~TemporaryCase() { fs::remove_all(dir); }
};

int runProgram(const std::string& command)
{
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string readText(const fs::path& file)
{
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
} // namespace

TEST(ParticleSetup, ProgramWritesTheDamBreakParticles)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    const fs::path program = fs::path(ISPH_BIN_DIR) / "particleSetup";
    if (!fs::exists(program))
    {
        GTEST_SKIP() << program << " is not built";
    }
    TemporaryCase tmp(damBreakDir);
    const fs::path log = tmp.dir / "log.particleSetup";
    ASSERT_EQ(runProgram(program.string() + " -case " + tmp.dir.string() + " > " + log.string() +
                         " 2>&1"),
              0)
        << readText(log);
    EXPECT_NE(readText(log).find("5000"), std::string::npos);
    ASSERT_TRUE(fs::exists(tmp.dir / "0/particles.vtp"));
    EXPECT_TRUE(fs::exists(tmp.dir / "particles.vtp.series"));

    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName((tmp.dir / "0/particles.vtp").c_str());
    reader->Update();
    vtkPolyData* data = reader->GetOutput();
    ASSERT_NE(data, nullptr);
    EXPECT_EQ(data->GetNumberOfPoints(), 5000 + 576 + 1740);
    vtkDataArray* type = data->GetPointData()->GetArray("type");
    ASSERT_NE(type, nullptr);
    int fluid = 0;
    for (vtkIdType i = 0; i < type->GetNumberOfTuples(); ++i)
    {
        fluid += type->GetTuple1(i) == 0;
    }
    EXPECT_EQ(fluid, 5000);

    // A broken dictionary (a region outside the domain): non-zero exit and a
    // message naming the file and the region.
    std::ofstream(tmp.dir / "system/particleSetupDict")
        << "spacing 0.02;\ndomain { min (-1 -1 0); max (2 2 0); }\n"
           "fluid { column { type box; min (0 0 0); max (3 1 0); } }\n";
    const fs::path errorLog = tmp.dir / "log.broken";
    EXPECT_NE(runProgram(program.string() + " -case " + tmp.dir.string() + " > " +
                         errorLog.string() + " 2>&1"),
              0);
    const std::string message = readText(errorLog);
    EXPECT_NE(message.find("FOAM FATAL ERROR"), std::string::npos) << message;
    EXPECT_NE(message.find("particleSetupDict"), std::string::npos) << message;
    EXPECT_NE(message.find("column"), std::string::npos) << message;
}
