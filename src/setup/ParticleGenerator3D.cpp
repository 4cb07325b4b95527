#include "setup/ParticleGenerator3D.hpp"

#include "core/FatalError.hpp"
#include "setup/HydrostaticInitialiser.hpp"
#include "setup/ParticleBudget.hpp"
#include "setup/PointGrid.hpp"
#include "setup/Solid3D.hpp"
#include "setup/TriangleMeshGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <ostream>
#include <sstream>
#include <tuple>
#include <vector>

namespace isph
{

namespace
{
std::string str(const Point3& p)
{
    std::ostringstream s;
    s << '(' << p.x() << ' ' << p.y() << ' ' << p.z() << ')';
    return s.str();
}

std::string number(double value)
{
    std::ostringstream s;
    s << value;
    return s.str();
}

[[noreturn]] void fail(const GeometrySource& source, const std::string& what)
{
    throw FatalError(source.describe() + ": " + what);
}

// "wall 'tank' (system/particleSetupDict:85)"
std::string named(const GeometrySource& source)
{
    return source.origin.empty() ? source.name : source.name + " (" + source.origin + ")";
}

bool insideDomain(const ParticleSetupSpec& spec, const Point3& p)
{
    return (p.array() >= spec.domainMin3.array()).all() &&
           (p.array() <= spec.domainMax3.array()).all();
}

std::string domainText(const ParticleSetupSpec& spec)
{
    return "the domain " + str(spec.domainMin3) + " - " + str(spec.domainMax3) + " (" +
           spec.domainOrigin + ")";
}

void checkShape(const ParticleSetupSpec& spec, const GeometrySource& source, const Shape3D& shape)
{
    switch (shape.kind)
    {
    case Shape3D::Kind::box:
    case Shape3D::Kind::tank:
        if (!(shape.min.array() < shape.max.array()).all())
        {
            fail(source, std::string(kindName(shape.kind)) + " min " + str(shape.min) +
                             " must be below max " + str(shape.max) + " in every direction");
        }
        break;
    case Shape3D::Kind::cylinder:
        if (!(shape.radius > 0) || !(shape.height > 0) || !std::isfinite(shape.radius) ||
            !std::isfinite(shape.height))
        {
            fail(source, "a cylinder needs a positive radius and height, found radius " +
                             number(shape.radius) + ", height " + number(shape.height));
        }
        if (!(std::abs(shape.axis.norm() - 1) < 1e-9))
        {
            fail(source, "the cylinder's axis " + str(shape.axis) + " is not a direction");
        }
        break;
    case Shape3D::Kind::stl:
    {
        const std::string file = "'" + shape.file + "' (" + shape.fileOrigin + ")";
        if (shape.mesh.empty())
        {
            fail(source, "the STL surface " + file + " has not been read (no triangles)");
        }
        const MeshEdgeDefects defects = countEdgeDefects(shape.mesh);
        if (defects.open > 0 || defects.overShared > 0)
        {
            fail(source, "the STL surface " + file +
                             " is not closed: " + std::to_string(defects.open) +
                             " open edges (used by one triangle only) and " +
                             std::to_string(defects.overShared) +
                             " edges used by more than two triangles; the fluid or solid is "
                             "what a closed surface encloses");
        }
        break;
    }
    }
    // Solid3D's bounding box of the shape (a tank's inner faces).
    Shape3D inner = shape;
    if (inner.kind == Shape3D::Kind::tank)
    {
        inner.kind = Shape3D::Kind::box;
    }
    const Solid3D solid(inner, spec.spacing);
    for (const Point3& corner : {solid.lowerCorner(), solid.upperCorner()})
    {
        if (!insideDomain(spec, corner))
        {
            fail(source,
                 "its bounding box corner " + str(corner) + " is outside " + domainText(spec));
        }
    }
}

struct SolidParticle
{
    Point3 position;
    ParticleType type;
    std::size_t wall; // index in spec.walls
};

// A wall's lattice points with 0 < depth <= reach, and their depth.
struct DepthPoint
{
    Point3 position;
    double depth;
};

long lower(double x, double dx)
{
    return static_cast<long>(std::floor(x / dx)) - 1;
}
long upper(double x, double dx)
{
    return static_cast<long>(std::ceil(x / dx)) + 1;
}

// Calls visit(k, j, i, p) for every lattice point of the box [lo, hi] (one
// spacing of margin), by k, then j, then i.
template <class Visit>
void forEachLatticePoint(const Point3& lo, const Point3& hi, double dx, Visit visit)
{
    for (long k = lower(lo.z(), dx); k <= upper(hi.z(), dx); ++k)
    {
        for (long j = lower(lo.y(), dx); j <= upper(hi.y(), dx); ++j)
        {
            for (long i = lower(lo.x(), dx); i <= upper(hi.x(), dx); ++i)
            {
                visit(k, j, i, Point3((i + 0.5) * dx, (j + 0.5) * dx, (k + 0.5) * dx));
            }
        }
    }
}

Vector toVector(const Point3& p)
{
    Vector r = Vector::Zero();
    for (int d = 0; d < dim; ++d)
    {
        r[d] = p[d];
    }
    return r;
}

// The walls named, with counts when several: "wall 'a' (..:3)" or
// "3 on wall 'a' (..:3); 5 on wall 'b' (..:9)".
std::string wallsText(const ParticleSetupSpec& spec, const std::vector<std::size_t>& counts)
{
    const auto concerned =
        std::count_if(counts.begin(), counts.end(), [](std::size_t c) { return c > 0; });
    std::string text;
    for (std::size_t w = 0; w < counts.size(); ++w)
    {
        if (counts[w] == 0)
        {
            continue;
        }
        text += text.empty() ? "" : "; ";
        text += concerned > 1 ? std::to_string(counts[w]) + " on " : "";
        text += named(spec.walls[w].source);
    }
    return text;
}
} // namespace

void checkParticleSetupSpec3D(const ParticleSetupSpec& spec)
{
    if (!(spec.spacing > 0) || !std::isfinite(spec.spacing))
    {
        fail(spec.source, "spacing must be positive, found " + std::to_string(spec.spacing));
    }
    if (!(spec.domainMin3.array() < spec.domainMax3.array()).all())
    {
        throw FatalError(spec.domainOrigin + ": domain min " + str(spec.domainMin3) +
                         " must be below max " + str(spec.domainMax3) +
                         " in every direction (a three-dimensional case: x, y and z)");
    }
    if (spec.dummyLayers < 0)
    {
        fail(spec.source,
             "dummyLayers must be 0 or more, found " + std::to_string(spec.dummyLayers));
    }
    if (!(spec.density > 0))
    {
        fail(spec.source, "the density rho must be positive");
    }
    if (spec.fluid.empty())
    {
        fail(spec.source, "no fluid regions are defined");
    }
    if (spec.solitaryWave)
    {
        fail(spec.solitaryWave->source,
             "the solitary wave initial condition is for two-dimensional cases only");
    }
    if (spec.bedFittedLattice)
    {
        fail(spec.source, "bedFittedLattice is for two-dimensional cases only");
    }
    for (const FluidRegion& region : spec.fluid)
    {
        if (region.shape3D.kind == Shape3D::Kind::tank)
        {
            fail(region.source, "a tank is a wall, not a fluid region");
        }
        checkShape(spec, region.source, region.shape3D);
    }
    for (const WallSpec& wall : spec.walls)
    {
        checkShape(spec, wall.source, wall.shape3D);
    }
    checkParticleBudget(spec);
}

ParticleSet generateParticles3D(const ParticleSetupSpec& spec, std::ostream* warnings)
{
    checkParticleSetupSpec3D(spec);
    const double dx = spec.spacing;
    const double reach = (1 + spec.dummyLayers) * dx;

    std::vector<Solid3D> walls;
    walls.reserve(spec.walls.size());
    for (const WallSpec& wall : spec.walls)
    {
        walls.emplace_back(wall.shape3D, reach);
    }

    // --- Wall and dummy particles: each wall's lattice points by depth, the
    // wall layer of every wall first, then the dummies one spacing deeper at a time.
    std::vector<std::vector<DepthPoint>> candidates(walls.size());
    for (std::size_t w = 0; w < walls.size(); ++w)
    {
        forEachLatticePoint(walls[w].lowerCorner(), walls[w].upperCorner(), dx,
                            [&](long, long, long, const Point3& p)
                            {
                                const double depth = walls[w].depth(p);
                                if (depth > 0 && depth <= reach * (1 + 1e-12))
                                {
                                    candidates[w].push_back({p, depth});
                                }
                            });
    }
    PointGrid3 solidGrid(dx);
    std::vector<SolidParticle> solids;
    for (int layer = 0; layer <= spec.dummyLayers; ++layer)
    {
        for (std::size_t w = 0; w < walls.size(); ++w)
        {
            for (const DepthPoint& c : candidates[w])
            {
                // (layer dx, (layer + 1) dx], a hair of round-off either way.
                const int pointLayer =
                    std::max(0, static_cast<int>(std::ceil(c.depth / dx - 1e-9)) - 1);
                if (pointLayer != layer || solidGrid.anyWithin(c.position, 0.5 * dx))
                {
                    continue;
                }
                if (!insideDomain(spec, c.position))
                {
                    fail(spec.walls[w].source, "its " + std::string(layer == 0 ? "wall" : "dummy") +
                                                   " particle at " + str(c.position) + " (" +
                                                   number(c.depth) +
                                                   " m behind the wall surface) is outside " +
                                                   domainText(spec) + "; enlarge the domain");
                }
                solidGrid.add(c.position);
                solids.push_back(
                    {c.position, layer == 0 ? ParticleType::wall : ParticleType::dummy, w});
            }
        }
    }

    // --- Fluid: lattice points inside the regions, clear of the solid.
    const double behindTolerance = 0.25 * dx;
    std::map<std::tuple<long, long, long>, Point3> fluidLattice;
    for (const FluidRegion& region : spec.fluid)
    {
        const Solid3D shape(region.shape3D, reach);
        std::size_t kept = 0;
        std::size_t inside = 0;
        std::size_t behindAny = 0;
        std::vector<std::size_t> behind(walls.size(), 0);  // more than dx/4 inside each solid
        std::vector<std::size_t> removed(walls.size(), 0); // inside or too near each solid
        forEachLatticePoint(shape.lowerCorner(), shape.upperCorner(), dx,
                            [&](long k, long j, long i, const Point3& p)
                            {
                                if (!shape.contains(p))
                                {
                                    return;
                                }
                                ++inside;
                                for (std::size_t w = 0; w < walls.size(); ++w)
                                {
                                    const double depth = walls[w].depth(p);
                                    if (depth > behindTolerance)
                                    {
                                        ++behind[w];
                                        ++removed[w];
                                        ++behindAny;
                                        return;
                                    }
                                    if (depth > 0)
                                    {
                                        ++removed[w];
                                        return;
                                    }
                                }
                                if (const auto near = solidGrid.nearestWithin(p, 0.99 * dx))
                                {
                                    ++removed[solids[*near].wall];
                                    return;
                                }
                                ++kept;
                                fluidLattice.emplace(std::make_tuple(k, j, i), p);
                            });
        if (behindAny > 0)
        {
            const std::string counts =
                std::to_string(behindAny) + " of its " + std::to_string(inside) + " lattice points";
            if (!region.clipToWalls)
            {
                fail(region.source, counts + " lie inside the solid of " + wallsText(spec, behind) +
                                        "; move the region out of the solid, or add "
                                        "'clipToWalls yes;' to it to drop those points");
            }
            if (warnings)
            {
                *warnings << "--> Warning: " << region.source.describe()
                          << ": clipToWalls: dropped " << counts << " inside the solid of "
                          << wallsText(spec, behind) << '\n';
            }
        }
        if (kept == 0)
        {
            fail(region.source,
                 inside == 0
                     ? "no lattice point ((i+1/2) dx, (j+1/2) dx, (k+1/2) dx) falls inside it at "
                       "spacing " +
                           number(dx) + " m: it ends up with no particles"
                     : "all its " + std::to_string(inside) +
                           " lattice points lie inside or within 0.99 dx of the solid of " +
                           wallsText(spec, removed) + ": it ends up with no particles");
        }
    }

    // --- The particle set.
    ParticleSet particles;
    particles.spacing = dx;
    label nextId = 0;
    for (const auto& [cell, p] : fluidLattice)
    {
        particles.add(toVector(p), ParticleType::fluid, nextId++, Vector::Zero(), 0, spec.density);
    }
    PointGrid3 wallGrid(dx);
    std::vector<label> wallIds;
    for (const SolidParticle& s : solids)
    {
        if (s.type == ParticleType::wall)
        {
            wallGrid.add(s.position);
            wallIds.push_back(nextId);
            particles.add(toVector(s.position), ParticleType::wall, nextId++, Vector::Zero(), 0,
                          spec.density);
        }
    }
    for (const SolidParticle& s : solids)
    {
        if (s.type == ParticleType::dummy)
        {
            const label wall = wallIds[wallGrid.nearest(s.position)];
            particles.add(toVector(s.position), ParticleType::dummy, nextId++, Vector::Zero(), 0,
                          spec.density, wall);
        }
    }

    if (spec.hydrostaticPressure)
    {
        initialiseHydrostaticPressure(particles, toVector(spec.gravity), spec.density,
                                      (spec.dummyLayers + 2) * dx);
    }
    particles.checkConsistent();
    return particles;
}

} // namespace isph
