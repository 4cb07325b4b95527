#pragma once
// What a case asks the particle generator for, as plain data: the lattice
// spacing, the domain, the fluid regions, the walls and the initial state.
// readParticleSetupSpec (ParticleSetupSpecReader.hpp) fills it from the
// case's dictionaries; tests may build one directly.
#include "core/Types.hpp"
#include "setup/Polygon.hpp"
#include "setup/Shape3D.hpp"
#include "setup/WallLayers.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace isph
{

// A named piece of geometry with the place it was defined, for messages:
// origin is e.g. "system/particleSetupDict:14" and name e.g. "fluid region 'column'".
struct GeometrySource
{
    std::string name;
    std::string origin;
    // "system/particleSetupDict:14: fluid region 'column'"
    std::string describe() const;
};

struct FluidRegion
{
    enum class Shape
    {
        box,      // 2D and 3D
        polygon,  // 2D
        cylinder, // 3D
        stl       // 3D
    };
    GeometrySource source;
    Shape shape = Shape::box;
    Point2 min = Point2::Zero(); // box (2D)
    Point2 max = Point2::Zero();
    PointChain points; // polygon, either orientation
    Shape3D shape3D;   // a 3D case's box, cylinder or stl
    // Lattice points on a wall's solid side (behind a polyline, inside a
    // block) are an error unless the region asks for them to be dropped
    // (clipToWalls yes;), e.g. a pool drawn over an obstacle.
    bool clipToWalls = false;
};

// A 3D tank's faces, in the order of its faceNames.
enum TankFace
{
    tankFloor, // y = min.y
    tankXMin,
    tankXMax,
    tankZMin,
    tankZMax,
    tankFaceCount
};

struct WallSpec
{
    enum class Shape
    {
        polyline, // 2D: an open wall line with the fluid on one side
        box,      // 2D and 3D: a solid block, the fluid is outside it
        tank,     // 3D: an open-top box, the fluid inside (Shape3D.hpp)
        cylinder, // 3D: a solid cylinder
        stl       // 3D: the solid inside a closed surface
    };
    GeometrySource source;
    std::string name; // the keyword in walls { ... }, e.g. "tank"
    Shape shape = Shape::polyline;
    PointChain points;                      // polyline
    SolidSide solidSide = SolidSide::right; // polyline: right = fluid on the left
    Point2 min = Point2::Zero();            // box
    Point2 max = Point2::Zero();
    Shape3D shape3D; // a 3D case's box, tank, cylinder or stl
    // polyline, optional: a name for each edge (points[i] to points[i + 1]),
    // by which a function object (forces) picks a part of the wall; a tank's
    // faceNames, the same for its faces in the order TankFace gives.  The
    // particles do not depend on it.  Empty when not given.
    std::vector<std::string> edgeNames;
    std::string edgeNamesOrigin; // "file:line" of 'edgeNames' or 'faceNames'
};

// A solitary wave on still water as the initial condition (SolitaryWave.hpp).
struct SolitaryWaveSpec
{
    GeometrySource source;      // "initialCondition" and where it was defined
    double depth = 0;           // d [m]
    double height = 0;          // H [m]
    double crest = 0;           // x0, the crest at t = 0 [m]
    double stillWaterLevel = 0; // y of still water [m]
    std::string depthOrigin;    // "file:line" of each keyword, for messages
    std::string heightOrigin;
    std::string crestOrigin;
};

// The most particles a setup may make unless its dictionary says otherwise
// (maxParticles): about 3.4 GB in particleSetup and 21 GB in isphFoam
// (ParticleBudget.hpp), beyond a first case and within a workstation.
inline constexpr label defaultMaxParticles = 20000000;

struct ParticleSetupSpec
{
    GeometrySource source; // the setup dictionary itself
    // 2 or 3 (keyword dimension, default 2); the generator makes a case of
    // the build's dimension (isph::dim) only.
    int dimension = 2;
    std::string dimensionOrigin; // "file:line" of 'dimension', empty when the default applies
    double spacing = 0;          // dx [m]
    std::string spacingOrigin;   // "file:line" of 'spacing', for messages
    // The resource guard (ParticleBudget.hpp); maxParticlesOrigin is empty
    // when the default applies.
    label maxParticles = defaultMaxParticles;
    std::string maxParticlesOrigin;
    Point2 domainMin = Point2::Zero();
    Point2 domainMax = Point2::Zero();
    Point3 domainMin3 = Point3::Zero(); // the domain with its z range (3D cases)
    Point3 domainMax3 = Point3::Zero();
    std::string domainOrigin;
    int dummyLayers = 0;
    std::vector<FluidRegion> fluid;
    std::vector<WallSpec> walls;

    double density = 1000;                             // rho [kg/m^3]
    Eigen::Vector3d gravity = Eigen::Vector3d::Zero(); // g [m/s^2], z = 0 in a 2D case
    bool hydrostaticPressure = false;
    // bedFittedLattice: each lattice column is moved up or down (by at most
    // dx/2) so that its points stand (k + 1/2) dx above the wall line beneath
    // them, as they do over a flat bed on the lattice's lines (bedOffset in
    // ParticleGenerator.hpp).
    bool bedFittedLattice = false;
    std::optional<SolitaryWaveSpec> solitaryWave; // initialCondition { type solitaryWave; }
};

// Layers a wall needs behind its wall layer so that a fluid particle at the
// wall sees a full kernel support: ceil(2 h / dx), support radius 2h.
int dummyLayersForKernel(double smoothingLengthRatio);

} // namespace isph
