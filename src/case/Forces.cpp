#include "case/Forces.hpp"

#include "case/SetupSurfaces.hpp"
#include "core/FatalError.hpp"
#include "dictionary/Dictionary.hpp"
#include "dictionary/ModelCoefficients.hpp"
#include "dynamics/SphModel.hpp"
#include "particles/ParticleSet.hpp"
#include "setup/ParticleSetupSpecReader.hpp"
#include "setup/Polygon.hpp"
#include "setup/Solid3D.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <optional>

namespace isph
{

namespace fs = std::filesystem;

namespace
{
// Digits of a row's time, as the probes' (consecutive steps stay distinct).
constexpr int timeDigits = 12;

// A part of a wall: the whole wall (edge -1) or one edge of a polyline.
struct WallPart
{
    std::size_t wall = 0;
    long edge = -1;
};

// The case's walls as an error message lists them:
//   "tank (0, system/particleSetupDict:55; edges leftWall bed rightWall)"
std::string wallList(const std::vector<WallSpec>& walls)
{
    if (walls.empty())
        return "none (system/particleSetupDict has no walls)";
    std::string text;
    for (std::size_t w = 0; w < walls.size(); ++w)
    {
        text += (w ? ", " : "") + walls[w].name + " (" + std::to_string(w) + ", " +
                walls[w].source.origin;
        if (!walls[w].edgeNames.empty())
        {
            text += walls[w].shape == WallSpec::Shape::tank ? "; faces" : "; edges";
            for (const std::string& e : walls[w].edgeNames)
                text += " " + e;
        }
        text += ")";
    }
    return text;
}

// The parts the `walls` entry names, in its order.
std::vector<WallPart> readWallParts(const Dictionary& dict, const std::string& name,
                                    const std::vector<WallSpec>& walls)
{
    const std::string where = dict.location("walls") + ": keyword 'walls' of " + name;
    const DictEntry& entry = dict.entry("walls");
    if (entry.dict || entry.values.size() != 1 || entry.values[0].kind != DictValue::Kind::list ||
        entry.values[0].items.empty())
        throw FatalError(where +
                         ": expected a list of wall names, e.g. (downstreamWall); the "
                         "case's walls: " +
                         wallList(walls));
    std::vector<WallPart> parts;
    for (const DictValue& item : entry.values[0].items)
    {
        if (item.kind == DictValue::Kind::number)
        {
            const double k = item.number;
            if (!(k >= 0 && k < static_cast<double>(walls.size()) && k == std::floor(k)))
                throw FatalError(
                    where + ": no wall number " + item.describe() +
                    " (numbers count walls { } from 0); the case's walls: " + wallList(walls));
            parts.push_back({static_cast<std::size_t>(k), -1});
            continue;
        }
        if (item.kind != DictValue::Kind::word && item.kind != DictValue::Kind::string)
            throw FatalError(where + ": expected a wall name or number, found '" + item.describe() +
                             "'; the case's walls: " + wallList(walls));
        bool found = false;
        for (std::size_t w = 0; w < walls.size() && !found; ++w)
        {
            if (walls[w].name == item.text)
            {
                parts.push_back({w, -1});
                found = true;
            }
            for (std::size_t e = 0; e < walls[w].edgeNames.size() && !found; ++e)
            {
                if (walls[w].edgeNames[e] == item.text)
                {
                    parts.push_back({w, static_cast<long>(e)});
                    found = true;
                }
            }
        }
        if (!found)
            throw FatalError(where + ": unknown wall '" + item.text +
                             "'; the case's walls (system/particleSetupDict): " + wallList(walls));
    }
    return parts;
}

// Where a solid particle lies: the wall edge nearest to it, and, behind a
// corner where two edges of a polyline meet with the solid outside the turn
// (particleSetup's square patch, past the end of both edges), the other
// edge, which shares it.
struct Placement
{
    WallPart part;
    long sharedWith = -1; // the other edge of a corner patch
};

// The fraction along edge a-b of p's projection on its line.
double along(const Point2& p, const Point2& a, const Point2& b)
{
    return (p - a).dot(b - a) / (b - a).squaredNorm();
}

// The nearest edge of every wall; equally near two (behind a corner, where
// the nearest point of both is the corner), the one whose line is nearer.
Placement placeSolid(const std::vector<WallSpec>& walls, const Point2& p, double tolerance)
{
    WallPart best;
    double bestDistance = std::numeric_limits<double>::infinity();
    double bestLine = bestDistance;
    const auto consider = [&](std::size_t w, long e, double distance, double line)
    {
        if (distance < bestDistance - tolerance ||
            (distance <= bestDistance + tolerance && line < bestLine))
        {
            best = {w, e};
            bestDistance = std::min(distance, bestDistance);
            bestLine = line;
        }
    };
    for (std::size_t w = 0; w < walls.size(); ++w)
    {
        const WallSpec& wall = walls[w];
        if (wall.shape == WallSpec::Shape::box)
        {
            const PointChain corners{wall.min, Point2(wall.max.x(), wall.min.y()), wall.max,
                                     Point2(wall.min.x(), wall.max.y())};
            const double d = distanceToChain(corners, true, p);
            consider(w, -1, d, d);
            continue;
        }
        for (std::size_t e = 0; e + 1 < wall.points.size(); ++e)
        {
            const Point2& a = wall.points[e];
            const Point2& b = wall.points[e + 1];
            const Point2 t = (b - a).normalized();
            const Point2 ap = p - a;
            const double line = std::abs(t.x() * ap.y() - t.y() * ap.x());
            consider(w, static_cast<long>(e), distanceToSegment(p, a, b), line);
        }
    }
    Placement place{best, -1};
    if (best.edge < 0)
        return place;
    const PointChain& q = walls[best.wall].points;
    const auto e = static_cast<std::size_t>(best.edge);
    const double t = along(p, q[e], q[e + 1]);
    if (t < 0 && e > 0 && along(p, q[e - 1], q[e]) > 1)
        place.sharedWith = best.edge - 1;
    else if (t > 1 && e + 2 < q.size() && along(p, q[e + 1], q[e + 2]) < 0)
        place.sharedWith = best.edge + 1;
    return place;
}

// The unit normal of a polyline's edge, in the particles' space.
Vector edgeNormal(const WallSpec& wall, long edge)
{
    const Point2 t = (wall.points[edge + 1] - wall.points[edge]).normalized();
    Vector n = Vector::Zero();
    n[0] = -t.y();
    n[1] = t.x();
    return n;
}

// The share of a corner patch's force that goes to `edge`, the nearest,
// when it is shared with `other`: the force f splits along the two normals,
// f = alpha n_edge + beta n_other (+ the out-of-plane part in 3D, to
// `edge`), and `edge` takes alpha n_edge; the other edge takes the rest.
// At a right angle that is each wall's normal component, and then each
// wall receives from the fluid what the half-space behind its line gives:
// for a hydrostatic pressure exactly the integral of p over its line.  An
// edge turning by less than 30 degrees has normals too close to split by;
// its patch goes to the nearest edge whole.
WallForceWeight cornerShare(const WallSpec& wall, long edge, long other)
{
    const Vector n1 = edgeNormal(wall, edge);
    const Vector n2 = edgeNormal(wall, other);
    const double c = n1.dot(n2);
    if (1 - c * c < 0.25)
        return WallForceWeight::Identity();
    const Vector dual = (n1 - c * n2) / (1 - c * c); // dual.n1 = 1, dual.n2 = 0
    WallForceWeight share = n1 * dual.transpose();
    for (int d = 2; d < dim; ++d)
        share(d, d) = 1;
    return share;
}

// 3D: the wall a solid particle belongs to is the solid it lies deepest in
// (Solid3D.hpp).  A tank's particle lies behind one face, or behind two or
// three past an edge or a corner of the cavity (the shell particleSetup
// fills there).  Each face it lies behind takes the part of its force
// along that face's normal, n n^T f, and the face it lies deepest behind
// takes the rest as well, so that the faces' shares add up to the whole
// force and each face receives what the half-space behind its plane gives
// it (the 2D corner patches' rule, cornerShare, for faces at right angles).
class SolidPlacement3D
{
public:
    SolidPlacement3D(const ParticleSetupSpec& spec) : walls_(spec.walls)
    {
        const double reach = (spec.dummyLayers + 2) * spec.spacing;
        for (const WallSpec& w : walls_)
            solids_.emplace_back(w.shape3D, reach);
        tolerance_ = 1e-6 * spec.spacing;
    }

    // The particle's share of its force that the selected parts take.
    template <class Selected>
    WallForceWeight weight(const Vector& r, const Selected& selected) const
    {
        const Point3 p(r[0], r[1], r[dim - 1]);
        std::size_t wall = 0;
        double deepest = -std::numeric_limits<double>::infinity();
        for (std::size_t w = 0; w < solids_.size(); ++w)
        {
            const double d = solids_[w].depth(p);
            if (d > deepest)
            {
                deepest = d;
                wall = w;
            }
        }
        const WallSpec& spec = walls_[wall];
        if (spec.shape != WallSpec::Shape::tank)
            return selected(wall, -1) ? WallForceWeight(WallForceWeight::Identity())
                                      : WallForceWeight(WallForceWeight::Zero());
        const Point3& lo = spec.shape3D.min;
        const Point3& hi = spec.shape3D.max;
        const double behind[tankFaceCount] = {lo.y() - p.y(), lo.x() - p.x(), p.x() - hi.x(),
                                              lo.z() - p.z(), p.z() - hi.z()};
        const int axis[tankFaceCount] = {1, 0, 0, 2, 2};
        int primary = 0;
        for (int f = 1; f < tankFaceCount; ++f)
            if (behind[f] > behind[primary])
                primary = f;
        WallForceWeight share = WallForceWeight::Zero();
        WallForceWeight rest = WallForceWeight::Identity();
        for (int f = 0; f < tankFaceCount; ++f)
        {
            if (f != primary && !(behind[f] > tolerance_))
                continue;
            WallForceWeight normalPart = WallForceWeight::Zero();
            normalPart(axis[f], axis[f]) = 1;
            rest -= normalPart;
            if (selected(wall, f))
                share += normalPart;
        }
        if (selected(wall, primary))
            share += rest;
        return share;
    }

private:
    const std::vector<WallSpec>& walls_;
    std::vector<Solid3D> solids_;
    double tolerance_ = 0;
};

struct Selection
{
    std::vector<WallForceWeight> weight; // per particle of the start set
    std::string names;                   // "(downstreamWall)", as written
};

Selection selectWalls(const std::string& name, const Dictionary& dict,
                      const FunctionObjectContext& c)
{
    if (!dict.found("walls"))
        throw FatalError(dict.name() + ": function object '" + name +
                         "' (type forces): keyword 'walls' missing: the walls, by their names in "
                         "system/particleSetupDict, e.g. walls (downstreamWall);");
    const fs::path setupFile = c.caseDir / "system/particleSetupDict";
    if (!fs::exists(setupFile))
        throw FatalError(dict.location("walls") + ": keyword 'walls' of " + name +
                         ": the walls are named in system/particleSetupDict, which this case "
                         "does not have");
    ParticleSetupSpec spec = readParticleSetupSpec(
        Dictionary::readFile(setupFile), Dictionary::readFile(c.caseDir / "system/sphSchemes"),
        Dictionary::readFile(c.caseDir / "constant/physicalProperties"),
        Dictionary::readFile(c.caseDir / "constant/g"));
    // A 3D case's walls are solids; a 2D case's polylines in a 3D build (a
    // section extruded in z, as the unit tests build) are placed as in 2D.
    const bool solids3D = dim == 3 && spec.dimension == 3;
    if (solids3D)
        readSetupSurfaces(spec, c.caseDir);
    const std::vector<WallPart> parts = readWallParts(dict, name, spec.walls);
    const auto selected = [&](std::size_t wall, long edge)
    {
        for (const WallPart& part : parts)
        {
            if (part.wall == wall && (part.edge < 0 || part.edge == edge))
                return true;
        }
        return false;
    };

    Selection s;
    s.names = "(";
    for (const DictValue& item : dict.entry("walls").values[0].items)
        s.names += (s.names.size() > 1 ? " " : "") + item.describe();
    s.names += ")";

    const ParticleSet& p = c.startParticles;
    s.weight.assign(p.size(), WallForceWeight::Zero());
    const double tolerance = 1e-6 * spec.spacing;
    bool any = false;
    std::optional<SolidPlacement3D> placement3D;
    if (solids3D)
        placement3D.emplace(spec);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (isFluid(p.type[i]))
            continue;
        if (placement3D)
        {
            s.weight[i] = placement3D->weight(p.position[i], selected);
            any = any || s.weight[i] != WallForceWeight::Zero();
            continue;
        }
        const Placement at =
            placeSolid(spec.walls, Point2(p.position[i][0], p.position[i][1]), tolerance);
        const bool mine = selected(at.part.wall, at.part.edge);
        if (at.sharedWith < 0 || mine == selected(at.part.wall, at.sharedWith))
        {
            if (mine)
                s.weight[i].setIdentity();
        }
        else
        {
            const WallForceWeight share =
                cornerShare(spec.walls[at.part.wall], at.part.edge, at.sharedWith);
            s.weight[i] = mine ? share : WallForceWeight(WallForceWeight::Identity() - share);
        }
        any = any || s.weight[i] != WallForceWeight::Zero();
    }
    if (!any)
        throw FatalError(dict.location("walls") + ": keyword 'walls' of " + name + ": no wall " +
                         "or dummy particle of the start time belongs to " + s.names +
                         "; the case's walls (system/particleSetupDict): " + wallList(spec.walls));
    return s;
}

WallViscousTerm viscousTerm(WallShear shear)
{
    switch (shear)
    {
    case WallShear::slip:
        return WallViscousTerm::slip;
    case WallShear::friction:
        return WallViscousTerm::friction;
    case WallShear::wallFunction:
        return WallViscousTerm::wallFunction;
    case WallShear::noSlip:
        break;
    }
    return WallViscousTerm::noSlip;
}
} // namespace

Forces::Forces(const std::string& name, const Dictionary& dict, const FunctionObjectContext& c)
    : name_(name), viscosity_(c.viscosity)
{
    rejectUnknownCoefficients(dict, "function object forces", {"walls"});
    const Selection selection = selectWalls(name, dict, c);
    sampler_ =
        std::make_unique<WallForceSampler>(c.startParticles, selection.weight, c.model.kernel);
    terms_.mass = c.model.mass;
    terms_.rho0 = c.model.rho0;
    terms_.corrected = c.correctedGradient;
    terms_.eta2 = c.model.eta2();
    terms_.wall = viscousTerm(c.wallShear.kind);
    terms_.frictionCoefficient = c.wallShear.frictionCoefficient;
    terms_.law = c.wallShear.law;
    terms_.spacing = c.model.spacing;

    const fs::path dir = c.caseDir / "postProcessing" / name_ / c.startTimeName;
    fs::create_directories(dir);
    const fs::path file = dir / "force.dat";
    const std::string kept = keptRowsBefore(file, c.startTime);
    out_.open(file, std::ios::trunc);
    if (!out_)
        throw FatalError("cannot write " + file.string());
    if (!kept.empty())
        out_ << kept;
    else
    {
        out_ << "# Force\n"
             << "# Walls : " << selection.names << ", " << sampler_->selectedCount()
             << " wall and dummy particles\n"
             << "# Units : " << (dim == 2 ? "N/m (per unit width)" : "N") << "\n"
             << "#\n"
             << "#" << std::setw(timeDigits + 7) << "Time";
        const char* axes = "xyz";
        for (const char* part : {"total", "pressure", "viscous"})
            for (int d = 0; d < dim; ++d)
                out_ << std::setw(16) << (std::string(part) + "_" + axes[d]);
        out_ << "\n";
    }
    out_.flush();
}

void Forces::execute(double t, const ParticleSet& particles)
{
    terms_.nu = viscosity_.at(t);
    const WallForce f = sampler_->sample(particles, terms_);
    out_ << std::setprecision(timeDigits) << std::setw(timeDigits + 8) << t << std::setprecision(8);
    for (const Vector& v : {f.total(), f.pressure, f.viscous})
        for (int d = 0; d < dim; ++d)
            out_ << std::setw(16) << v[d];
    out_ << "\n";
    out_.flush();
}

} // namespace isph
