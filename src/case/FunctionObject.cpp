#include "case/FunctionObject.hpp"

#include "case/Forces.hpp"
#include "case/MomentumBudget.hpp"
#include "case/Probes.hpp"
#include "case/SetupSurfaces.hpp"
#include "core/FatalError.hpp"
#include "dictionary/Dictionary.hpp"
#include "dictionary/EditDistance.hpp"
#include "setup/ParticleSetupSpecReader.hpp"
#include "setup/Solid3D.hpp"
#include "setup/WallSide.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>

namespace isph
{

std::function<std::string(const Vector&)> wallBehindTest(const std::filesystem::path& caseDir)
{
    const auto setupFile = caseDir / "system/particleSetupDict";
    if (!std::filesystem::exists(setupFile))
        return {};
    ParticleSetupSpec spec = readParticleSetupSpec(
        Dictionary::readFile(setupFile), Dictionary::readFile(caseDir / "system/sphSchemes"),
        Dictionary::readFile(caseDir / "constant/physicalProperties"),
        Dictionary::readFile(caseDir / "constant/g"));
    const double tolerance = 0.25 * spec.spacing;
    if (dim == 3 && spec.dimension == 3)
    {
        // 3D: a point more than dx/4 inside one of the solids.
        readSetupSurfaces(spec, caseDir);
        auto walls = std::make_shared<std::vector<WallSpec>>(spec.walls);
        auto solids = std::make_shared<std::vector<Solid3D>>();
        const double reach = (spec.dummyLayers + 2) * spec.spacing;
        for (const WallSpec& w : *walls)
            solids->emplace_back(w.shape3D, reach);
        return [walls, solids, tolerance](const Vector& r) -> std::string
        {
            const Point3 p(r[0], r[1], r[dim - 1]);
            for (std::size_t w = 0; w < solids->size(); ++w)
                if ((*solids)[w].depth(p) > tolerance)
                    return (*walls)[w].source.name + " (" + (*walls)[w].source.origin + ")";
            return "";
        };
    }
    return [walls = spec.walls, tolerance](const Vector& r) -> std::string
    {
        const Point2 p(r[0], r[1]);
        for (const WallSpec& w : walls)
        {
            const bool behind = w.shape == WallSpec::Shape::box
                                    ? (p.array() > w.min.array() + tolerance).all() &&
                                          (p.array() < w.max.array() - tolerance).all()
                                    : depthBehindWall(w.points, false, w.solidSide, p) > tolerance;
            if (behind)
                return w.source.name + " (" + w.source.origin + ")";
        }
        return "";
    };
}

std::string keptRowsBefore(const std::filesystem::path& file, double startTime)
{
    std::ifstream in(file);
    std::string kept, line;
    while (std::getline(in, line))
    {
        if (!line.empty() && line[0] != '#')
        {
            std::istringstream s(line);
            double t = 0;
            if (!(s >> t) || t >= startTime - 1e-12 * std::max(1.0, std::abs(startTime)))
                break;
        }
        kept += line + "\n";
    }
    return kept;
}

std::vector<std::unique_ptr<FunctionObject>> readFunctionObjects(const Dictionary& controlDict,
                                                                 const FunctionObjectContext& c)
{
    std::vector<std::unique_ptr<FunctionObject>> list;
    if (!controlDict.found("functions"))
        return list;
    if (!controlDict.isDict("functions"))
        throw FatalError(controlDict.location("functions") +
                         ": keyword 'functions': expected a sub-dictionary of function objects, "
                         "e.g. functions { wallProbes { type probes; ... } }");
    const Dictionary& functions = controlDict.subDict("functions");
    const std::vector<std::string> types{"probes", "forces", "momentumBudget"};
    for (const std::string& name : functions.keywords())
    {
        if (!functions.isDict(name))
            throw FatalError(functions.location(name) + ": function object '" + name +
                             "': expected a sub-dictionary { type probes; ... }");
        const Dictionary& dict = functions.subDict(name);
        if (!dict.found("type"))
            throw FatalError(
                functions.location(name) + ": function object '" + name +
                "': keyword 'type' missing: expected one of (probes forces momentumBudget)");
        const std::string type = dict.getWord("type", types);
        if (type == "probes")
            list.push_back(std::make_unique<Probes>(name, dict, c));
        else if (type == "forces")
            list.push_back(std::make_unique<Forces>(name, dict, c));
        else if (type == "momentumBudget")
            list.push_back(std::make_unique<MomentumBudget>(name, dict, c));
    }
    return list;
}

} // namespace isph
