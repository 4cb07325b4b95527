#include "setup/ParticleSetupSpecReader.hpp"

#include "core/FatalError.hpp"
#include "kernels/KernelModel.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <set>
#include <sstream>
#include <utility>

namespace isph
{

namespace
{
Point2 point2(const Eigen::Vector3d& v)
{
    return Point2(v.x(), v.y());
}

PointChain readPoints(const Dictionary& dict, const std::string& keyword)
{
    PointChain points;
    for (const Eigen::Vector3d& v : dict.get<std::vector<Eigen::Vector3d>>(keyword))
    {
        points.push_back(point2(v));
    }
    return points;
}

std::string joined(const std::vector<std::string>& words)
{
    std::string out;
    for (const std::string& w : words)
    {
        out += (out.empty() ? "" : " ") + w;
    }
    return out;
}

// The types of fluid regions and walls each dimension takes.
const std::vector<std::string>& fluidTypes(int dimension)
{
    static const std::vector<std::string> two{"box", "polygon"};
    static const std::vector<std::string> three{"box", "cylinder", "stl"};
    return dimension == 3 ? three : two;
}
const std::vector<std::string>& wallTypes(int dimension)
{
    static const std::vector<std::string> two{"polyline", "box"};
    static const std::vector<std::string> three{"tank", "box", "cylinder", "stl"};
    return dimension == 3 ? three : two;
}

bool listed(const std::vector<std::string>& words, const std::string& word)
{
    return std::find(words.begin(), words.end(), word) != words.end();
}

int otherDimension(int dimension)
{
    return dimension == 3 ? 2 : 3;
}

std::string dimensional(int dimension)
{
    return dimension == 3 ? "three-dimensional" : "two-dimensional";
}

// The region's type, one of allowed; the message lists them.
std::string readType(const Dictionary& region, const GeometrySource& source,
                     const std::vector<std::string>& allowed)
{
    if (!region.found("type"))
    {
        throw FatalError(source.describe() +
                         ": keyword 'type' is missing; allowed types: " + joined(allowed));
    }
    const std::string type = region.get<std::string>("type");
    for (const std::string& a : allowed)
    {
        if (type == a)
        {
            return type;
        }
    }
    throw FatalError(region.location("type") + ": " + source.name + ": unknown type '" + type +
                     "'; allowed types: " + joined(allowed));
}

// The region's type, one of allowed (those of the case's dimension; the
// message lists them, and says so when the type belongs to the other dimension).
std::string readType(const Dictionary& region, const GeometrySource& source,
                     const std::vector<std::string>& allowed,
                     const std::vector<std::string>& otherDimensionsTypes, int dimension)
{
    if (region.found("type"))
    {
        const std::string type = region.get<std::string>("type");
        if (!listed(allowed, type) && listed(otherDimensionsTypes, type))
        {
            throw FatalError(region.location("type") + ": " + source.name + ": type '" + type +
                             "' is for " + dimensional(otherDimension(dimension)) +
                             " cases; this case is " + dimensional(dimension) + " (dimension " +
                             std::to_string(dimension) + ") and its types are: " + joined(allowed));
        }
    }
    return readType(region, source, allowed);
}

// Runs read(); a FatalError from a look-up gets the region's name added.
template <class Read> void withinRegion(const GeometrySource& source, Read read)
{
    try
    {
        read();
    }
    catch (const FatalError& e)
    {
        const std::string message = e.what();
        if (message.find(source.name) != std::string::npos)
        {
            throw;
        }
        throw FatalError(message + " (in " + source.name + ")");
    }
}

// A 3D shape's keywords (Shape3D.hpp); the keywords it knows, for the warnings.
Shape3D readShape3D(const Dictionary& dict, const std::string& type, std::set<std::string>& known)
{
    Shape3D shape;
    if (type == "box" || type == "tank")
    {
        shape.kind = type == "box" ? Shape3D::Kind::box : Shape3D::Kind::tank;
        shape.min = dict.get<Eigen::Vector3d>("min");
        shape.max = dict.get<Eigen::Vector3d>("max");
        known.insert({"min", "max"});
    }
    else if (type == "cylinder")
    {
        shape.kind = Shape3D::Kind::cylinder;
        shape.base = dict.get<Eigen::Vector3d>("base");
        const Eigen::Vector3d axis = dict.get<Eigen::Vector3d>("axis");
        if (!(axis.norm() > 0) || !axis.allFinite())
        {
            std::ostringstream s;
            s << dict.location("axis") << ": keyword 'axis': expected a direction, found ("
              << axis.x() << ' ' << axis.y() << ' ' << axis.z() << ")";
            throw FatalError(s.str());
        }
        shape.axis = axis.normalized();
        shape.radius = dict.get<double>("radius");
        shape.height = dict.get<double>("height");
        known.insert({"base", "axis", "radius", "height"});
    }
    else
    {
        shape.kind = Shape3D::Kind::stl;
        shape.file = dict.get<std::string>("file");
        shape.fileOrigin = dict.location("file");
        known.insert("file");
    }
    return shape;
}

FluidRegion readFluidRegion(const Dictionary& fluid, const std::string& name, int dimension,
                            std::ostream* warnings)
{
    FluidRegion region;
    region.source = {"fluid region '" + name + "'", fluid.location(name)};
    withinRegion(
        region.source,
        [&]
        {
            if (!fluid.isDict(name))
            {
                throw FatalError(region.source.describe() +
                                 ": expected a sub-dictionary { type ...; ... }");
            }
            const Dictionary& dict = fluid.subDict(name);
            const std::string type = readType(dict, region.source, fluidTypes(dimension),
                                              fluidTypes(otherDimension(dimension)), dimension);
            if (dimension == 3)
            {
                std::set<std::string> known{"type", "clipToWalls"};
                region.shape3D = readShape3D(dict, type, known);
                region.shape = type == "box"        ? FluidRegion::Shape::box
                               : type == "cylinder" ? FluidRegion::Shape::cylinder
                                                    : FluidRegion::Shape::stl;
                region.min = point2(region.shape3D.min);
                region.max = point2(region.shape3D.max);
                if (warnings)
                {
                    dict.warnUnknownKeywords(known, *warnings);
                }
            }
            else if (type == "box")
            {
                region.shape = FluidRegion::Shape::box;
                region.min = point2(dict.get<Eigen::Vector3d>("min"));
                region.max = point2(dict.get<Eigen::Vector3d>("max"));
                if (warnings)
                {
                    dict.warnUnknownKeywords({"type", "min", "max", "clipToWalls"}, *warnings);
                }
            }
            else
            {
                region.shape = FluidRegion::Shape::polygon;
                region.points = readPoints(dict, "points");
                // A polygon written closed (last point = first) is the same polygon.
                if (region.points.size() > 3 && region.points.front() == region.points.back())
                {
                    region.points.pop_back();
                }
                if (warnings)
                {
                    dict.warnUnknownKeywords({"type", "points", "clipToWalls"}, *warnings);
                }
            }
            region.clipToWalls = dict.getOrDefault<bool>("clipToWalls", false);
        });
    return region;
}

// A polyline's edgeNames (one word per edge) or a tank's faceNames (one
// word per face), no two alike.
std::vector<std::string> readPartNames(const Dictionary& dict, const WallSpec& wall,
                                       const std::string& keyword, std::size_t count,
                                       const std::string& parts)
{
    const std::string where =
        dict.location(keyword) + ": keyword '" + keyword + "' of " + wall.source.name;
    const std::vector<std::string> names = dict.get<std::vector<std::string>>(keyword);
    if (names.size() != count)
    {
        throw FatalError(where + ": expected one name for each of its " + std::to_string(count) +
                         " " + parts + ", found " + std::to_string(names.size()));
    }
    for (std::size_t i = 0; i < names.size(); ++i)
    {
        for (std::size_t j = 0; j < i; ++j)
        {
            if (names[i] == names[j])
            {
                throw FatalError(where + ": the name '" + names[i] + "' is given to " +
                                 keyword.substr(0, keyword.size() - 5) + "s " + std::to_string(j) +
                                 " and " + std::to_string(i));
            }
        }
    }
    return names;
}

// A name may stand for one wall or one edge only (forces picks walls by it).
void checkWallNamesUnique(const std::vector<WallSpec>& walls)
{
    std::vector<std::pair<std::string, std::string>> seen; // name, what it names
    const auto add = [&](const std::string& name, const std::string& what)
    {
        for (const auto& [other, otherWhat] : seen)
        {
            if (other == name)
            {
                throw FatalError(what + ": the name '" + name + "' is already " + otherWhat);
            }
        }
        seen.emplace_back(name, what);
    };
    for (const WallSpec& w : walls)
    {
        add(w.name, w.source.describe());
        for (std::size_t e = 0; e < w.edgeNames.size(); ++e)
        {
            add(w.edgeNames[e], w.edgeNamesOrigin + ": " +
                                    (w.shape == WallSpec::Shape::tank ? "face " : "edge ") +
                                    std::to_string(e) + " of " + w.source.name);
        }
    }
}

WallSpec readWall(const Dictionary& walls, const std::string& name, int dimension,
                  std::ostream* warnings)
{
    WallSpec wall;
    wall.source = {"wall '" + name + "'", walls.location(name)};
    wall.name = name;
    withinRegion(
        wall.source,
        [&]
        {
            if (!walls.isDict(name))
            {
                throw FatalError(wall.source.describe() +
                                 ": expected a sub-dictionary { type ...; ... }");
            }
            const Dictionary& dict = walls.subDict(name);
            const std::string type = readType(dict, wall.source, wallTypes(dimension),
                                              wallTypes(otherDimension(dimension)), dimension);
            if (dimension == 3)
            {
                std::set<std::string> known{"type"};
                wall.shape3D = readShape3D(dict, type, known);
                wall.shape = type == "box"        ? WallSpec::Shape::box
                             : type == "tank"     ? WallSpec::Shape::tank
                             : type == "cylinder" ? WallSpec::Shape::cylinder
                                                  : WallSpec::Shape::stl;
                wall.min = point2(wall.shape3D.min);
                wall.max = point2(wall.shape3D.max);
                if (dict.found("edgeNames"))
                {
                    throw FatalError(dict.location("edgeNames") + ": keyword 'edgeNames' of " +
                                     wall.source.name +
                                     ": edges are a 2D polyline's; in 3D a tank "
                                     "names its faces (faceNames)");
                }
                if (dict.found("faceNames"))
                {
                    if (wall.shape != WallSpec::Shape::tank)
                    {
                        throw FatalError(dict.location("faceNames") + ": keyword 'faceNames' of " +
                                         wall.source.name + ": only a tank names its faces (a " +
                                         type + " is one wall, named by its keyword)");
                    }
                    wall.edgeNames =
                        readPartNames(dict, wall, "faceNames", tankFaceCount,
                                      "faces (floor, x = min, x = max, z = min, z = max)");
                    wall.edgeNamesOrigin = dict.location("faceNames");
                    known.insert("faceNames");
                }
                if (warnings)
                {
                    dict.warnUnknownKeywords(known, *warnings);
                }
            }
            else if (type == "polyline")
            {
                wall.shape = WallSpec::Shape::polyline;
                wall.points = readPoints(dict, "points");
                const std::string fluidSide =
                    dict.getWordOrDefault("fluidSide", {"left", "right"}, "left");
                wall.solidSide = fluidSide == "left" ? SolidSide::right : SolidSide::left;
                if (dict.found("edgeNames"))
                {
                    wall.edgeNames = readPartNames(dict, wall, "edgeNames",
                                                   wall.points.empty() ? 0 : wall.points.size() - 1,
                                                   "edges (points 0-1, 1-2, ...)");
                    wall.edgeNamesOrigin = dict.location("edgeNames");
                }
                if (warnings)
                {
                    dict.warnUnknownKeywords({"type", "points", "fluidSide", "edgeNames"},
                                             *warnings);
                }
            }
            else
            {
                wall.shape = WallSpec::Shape::box;
                wall.min = point2(dict.get<Eigen::Vector3d>("min"));
                wall.max = point2(dict.get<Eigen::Vector3d>("max"));
                if (warnings)
                {
                    dict.warnUnknownKeywords({"type", "min", "max"}, *warnings);
                }
            }
        });
    return wall;
}

SolitaryWaveSpec readInitialCondition(const Dictionary& setupDict, std::ostream* warnings)
{
    SolitaryWaveSpec wave;
    wave.source = {"initialCondition", setupDict.location("initialCondition")};
    const Dictionary& dict = setupDict.subDict("initialCondition");
    readType(dict, wave.source, {"solitaryWave"});
    wave.depth = dict.get<double>("depth");
    wave.height = dict.get<double>("height");
    wave.crest = dict.get<double>("crest");
    wave.stillWaterLevel = dict.getOrDefault<double>("stillWaterLevel", 0);
    wave.depthOrigin = dict.location("depth");
    wave.heightOrigin = dict.location("height");
    wave.crestOrigin = dict.location("crest");
    if (warnings)
    {
        dict.warnUnknownKeywords({"type", "depth", "height", "crest", "stillWaterLevel"},
                                 *warnings);
    }
    return wave;
}

int readDummyLayers(const Dictionary& setupDict, double smoothingLengthRatio)
{
    if (!setupDict.found("dummyLayers"))
    {
        return dummyLayersForKernel(smoothingLengthRatio);
    }
    const DictEntry& entry = setupDict.entry("dummyLayers");
    if (entry.values.size() == 1)
    {
        const DictValue& value = entry.values[0];
        if (value.kind == DictValue::Kind::word && value.text == "auto")
        {
            return dummyLayersForKernel(smoothingLengthRatio);
        }
        if (value.kind == DictValue::Kind::number && value.number >= 0 &&
            value.number == std::floor(value.number) && value.number < 1000)
        {
            return static_cast<int>(value.number);
        }
    }
    const std::string found = entry.values.empty() ? "nothing" : entry.values[0].describe();
    throw FatalError(setupDict.location("dummyLayers") +
                     ": keyword 'dummyLayers': expected 'auto' or a whole number >= 0, found '" +
                     found + "'");
}

// dimension: 2 or 3.  Read in either build (function objects read a case's
// wall names whatever the build); generateParticles refuses a case of the
// other dimension than the build's.
void readDimension(const Dictionary& setupDict, ParticleSetupSpec& spec)
{
    if (!setupDict.found("dimension"))
    {
        return; // 2, the spec's default
    }
    spec.dimensionOrigin = setupDict.location("dimension");
    const DictEntry& entry = setupDict.entry("dimension");
    const bool valid = entry.values.size() == 1 &&
                       entry.values[0].kind == DictValue::Kind::number &&
                       (entry.values[0].number == 2 || entry.values[0].number == 3);
    if (!valid)
    {
        const std::string found = entry.values.empty() ? "nothing" : entry.values[0].describe();
        throw FatalError(spec.dimensionOrigin + ": keyword 'dimension': expected 2 or 3, found '" +
                         found + "'");
    }
    spec.dimension = static_cast<int>(entry.values[0].number);
}

// maxParticles: a whole number >= 1 (2e7 is one), below 2^53 so that it is
// exact as a double and as a label.
void readMaxParticles(const Dictionary& setupDict, ParticleSetupSpec& spec)
{
    if (!setupDict.found("maxParticles"))
    {
        return;
    }
    spec.maxParticlesOrigin = setupDict.location("maxParticles");
    const DictEntry& entry = setupDict.entry("maxParticles");
    if (entry.values.size() == 1)
    {
        const DictValue& value = entry.values[0];
        if (value.kind == DictValue::Kind::number && value.number >= 1 &&
            value.number == std::floor(value.number) && value.number < 9007199254740992.0)
        {
            spec.maxParticles = static_cast<label>(value.number);
            return;
        }
    }
    const std::string found = entry.values.empty() ? "nothing" : entry.values[0].describe();
    throw FatalError(spec.maxParticlesOrigin +
                     ": keyword 'maxParticles': expected a whole number >= 1 (the most "
                     "particles particleSetup may make), found '" +
                     found + "'");
}
} // namespace

ParticleSetupSpec readParticleSetupSpec(const Dictionary& setupDict, const Dictionary& sphSchemes,
                                        const Dictionary& physicalProperties,
                                        const Dictionary& gravity, std::ostream* warnings)
{
    ParticleSetupSpec spec;
    spec.source = {setupDict.fileName(), ""};
    if (warnings)
    {
        setupDict.warnUnknownKeywords({"spacing", "domain", "hydrostaticPressure", "dummyLayers",
                                       "bedFittedLattice", "fluid", "walls", "initialCondition",
                                       "maxParticles", "dimension"},
                                      *warnings);
    }

    readDimension(setupDict, spec);
    spec.spacing = setupDict.get<double>("spacing");
    spec.spacingOrigin = setupDict.location("spacing");
    if (!(spec.spacing > 0) || !std::isfinite(spec.spacing))
    {
        std::ostringstream s;
        s << setupDict.location("spacing") << ": keyword 'spacing': the particle spacing must be "
          << "positive, found " << spec.spacing;
        throw FatalError(s.str());
    }
    readMaxParticles(setupDict, spec);

    const Dictionary& domain = setupDict.subDict("domain");
    spec.domainOrigin = setupDict.location("domain");
    spec.domainMin3 = domain.get<Eigen::Vector3d>("min");
    spec.domainMax3 = domain.get<Eigen::Vector3d>("max");
    spec.domainMin = point2(spec.domainMin3);
    spec.domainMax = point2(spec.domainMax3);

    spec.hydrostaticPressure = setupDict.getOrDefault<bool>("hydrostaticPressure", false);
    spec.bedFittedLattice = setupDict.getOrDefault<bool>("bedFittedLattice", false);

    const double ratio = readKernelModel(sphSchemes).smoothingLengthRatio;
    spec.dummyLayers = readDummyLayers(setupDict, ratio);

    const Dictionary& fluid = setupDict.subDict("fluid");
    for (const std::string& name : fluid.keywords())
    {
        spec.fluid.push_back(readFluidRegion(fluid, name, spec.dimension, warnings));
    }
    if (spec.fluid.empty())
    {
        throw FatalError(setupDict.location("fluid") + ": 'fluid' defines no fluid regions");
    }
    if (setupDict.found("walls"))
    {
        const Dictionary& walls = setupDict.subDict("walls");
        for (const std::string& name : walls.keywords())
        {
            spec.walls.push_back(readWall(walls, name, spec.dimension, warnings));
        }
        checkWallNamesUnique(spec.walls);
    }

    spec.density = physicalProperties.get<double>("rho");
    if (!(spec.density > 0))
    {
        throw FatalError(physicalProperties.location("rho") +
                         ": keyword 'rho': the density must be positive");
    }
    spec.gravity = gravity.get<Eigen::Vector3d>("value");
    if (spec.dimension == 2)
    {
        spec.gravity.z() = 0; // a 2D case lives in the plane z = 0
    }
    if (setupDict.found("initialCondition"))
    {
        spec.solitaryWave = readInitialCondition(setupDict, warnings);
    }
    return spec;
}

} // namespace isph
