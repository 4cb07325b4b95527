#include "setup/ParticleGenerator.hpp"

#include "core/FatalError.hpp"
#include "setup/HydrostaticInitialiser.hpp"
#include "setup/ParticleBudget.hpp"
#include "setup/ParticleGenerator3D.hpp"
#include "setup/PointGrid.hpp"
#include "setup/SolitaryWave.hpp"
#include "setup/WallSide.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <ostream>
#include <sstream>
#include <utility>

namespace isph
{

namespace
{
std::string str(const Point2& p)
{
    std::ostringstream s;
    s << '(' << p.x() << ' ' << p.y() << ')';
    return s.str();
}

[[noreturn]] void fail(const GeometrySource& source, const std::string& what)
{
    throw FatalError(source.describe() + ": " + what);
}

bool insideBox(const Point2& p, const Point2& min, const Point2& max)
{
    return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
}

PointChain boxCorners(const Point2& min, const Point2& max)
{
    // Counter-clockwise.
    return {min, Point2(max.x(), min.y()), max, Point2(min.x(), max.y())};
}

void checkBox(const GeometrySource& source, const Point2& min, const Point2& max)
{
    if (!(min.x() < max.x() && min.y() < max.y()))
    {
        fail(source,
             "box min " + str(min) + " must be below max " + str(max) + " in every direction");
    }
}

void checkChain(const GeometrySource& source, const PointChain& points, bool closed)
{
    const std::size_t needed = closed ? 3 : 2;
    if (points.size() < needed)
    {
        fail(source, std::string(closed ? "a polygon" : "a polyline") + " needs at least " +
                         std::to_string(needed) + " points, found " +
                         std::to_string(points.size()));
    }
    if (const auto edge = findZeroLengthEdge(points, closed))
    {
        fail(source, "point " + std::to_string(*edge) + " " + str(points[*edge]) +
                         " is repeated (zero-length edge)");
    }
    if (const auto crossing = findSelfIntersection(points, closed))
    {
        const std::size_t n = points.size();
        const auto edge = [&](std::size_t i)
        { return str(points[i]) + "-" + str(points[(i + 1) % n]); };
        fail(source, std::string(closed ? "polygon" : "polyline") + " intersects itself: edge " +
                         edge(crossing->first) + " meets edge " + edge(crossing->second));
    }
    if (closed && std::abs(signedArea(points)) == 0)
    {
        fail(source, "polygon has zero area");
    }
}

void checkInsideDomain(const ParticleSetupSpec& spec, const GeometrySource& source,
                       const PointChain& points)
{
    for (const Point2& p : points)
    {
        if (!insideBox(p, spec.domainMin, spec.domainMax))
        {
            fail(source, "point " + str(p) + " is outside the domain " + str(spec.domainMin) +
                             " - " + str(spec.domainMax) + " (" + spec.domainOrigin + ")");
        }
    }
}

// A wall as a chain with its solid side.
struct WallChain
{
    PointChain points;
    bool closed = false;
    SolidSide solidSide = SolidSide::right;
    bool solidInside = false; // a block: solid particles and no fluid inside it
};

WallChain wallChain(const WallSpec& wall)
{
    WallChain chain;
    if (wall.shape == WallSpec::Shape::box)
    {
        chain.points = boxCorners(wall.min, wall.max);
        chain.closed = true;
        chain.solidSide = SolidSide::left; // inside a counter-clockwise loop
        chain.solidInside = true;
    }
    else
    {
        chain.points = wall.points;
        chain.solidSide = wall.solidSide;
    }
    return chain;
}

PointChain regionOutline(const FluidRegion& region)
{
    return region.shape == FluidRegion::Shape::box ? boxCorners(region.min, region.max)
                                                   : region.points;
}

bool regionContains(const FluidRegion& region, const Point2& p)
{
    if (region.shape == FluidRegion::Shape::box)
    {
        // Half-open, so that boxes side by side do not share a lattice line.
        return p.x() >= region.min.x() && p.x() < region.max.x() && p.y() >= region.min.y() &&
               p.y() < region.max.y();
    }
    return polygonContains(region.points, p);
}

// "wall 'tank' (system/particleSetupDict:85)"
std::string named(const GeometrySource& source)
{
    return source.origin.empty() ? source.name : source.name + " (" + source.origin + ")";
}

// Where the region's lattice points lie on the solid side of the walls:
// "wall 'tank' (...:85), behind its line (...)", with the count of each
// wall when several are concerned.
std::string solidSideText(const ParticleSetupSpec& spec, const std::vector<std::size_t>& behind)
{
    std::size_t walls = 0;
    for (const std::size_t count : behind)
    {
        walls += count > 0;
    }
    std::string text;
    for (std::size_t w = 0; w < behind.size(); ++w)
    {
        if (behind[w] == 0)
        {
            continue;
        }
        const WallSpec& wall = spec.walls[w];
        text += text.empty() ? "" : "; ";
        if (walls > 1)
        {
            text += std::to_string(behind[w]) + " on ";
        }
        text += named(wall.source);
        if (wall.shape == WallSpec::Shape::box)
        {
            text += ", inside the solid block";
        }
        else
        {
            const bool solidRight = wall.solidSide == SolidSide::right;
            text +=
                std::string(", behind its line (walking along its points the solid is on the ") +
                (solidRight ? "right" : "left") + ": fluidSide " + (solidRight ? "left" : "right") +
                ")";
        }
    }
    return text;
}

struct SolidParticle
{
    Point2 position;
    ParticleType type;
};

Vector toVector(const Point2& p)
{
    Vector r = Vector::Zero();
    r[0] = p.x();
    r[1] = p.y();
    return r;
}
} // namespace

double latticeShift(const ParticleSetupSpec& spec, const Point2& p)
{
    if (!spec.bedFittedLattice)
    {
        return 0;
    }
    const double dx = spec.spacing;
    double bed = -std::numeric_limits<double>::infinity();
    for (const WallSpec& wall : spec.walls)
    {
        const WallChain chain = wallChain(wall);
        const std::size_t n = chain.points.size();
        const std::size_t edges = chain.closed ? n : n - 1;
        for (std::size_t e = 0; e < edges; ++e)
        {
            const Point2& a = chain.points[e];
            const Point2& b = chain.points[(e + 1) % n];
            // A floor: walking from a to b the solid is below, i.e. with the
            // solid on the right the edge runs towards +x, on the left towards -x.
            const double run = b.x() - a.x();
            const bool floor = chain.solidSide == SolidSide::right ? run > 0 : run < 0;
            // Half-open in x, so that a column through a shared vertex meets one edge.
            const double x0 = std::min(a.x(), b.x());
            const double x1 = std::max(a.x(), b.x());
            if (!floor || p.x() < x0 || p.x() >= x1)
            {
                continue;
            }
            const double y = a.y() + (p.x() - a.x()) * (b.y() - a.y()) / run;
            if (y < p.y())
            {
                bed = std::max(bed, y);
            }
        }
    }
    return std::isfinite(bed) ? bed - dx * std::round(bed / dx) : 0.0;
}

void checkCaseDimension(const ParticleSetupSpec& spec)
{
    if (spec.dimension == dim)
    {
        return;
    }
    const std::string where =
        spec.dimensionOrigin.empty()
            ? spec.source.describe() + ": (no keyword 'dimension': 2 by default)"
            : spec.dimensionOrigin + ": keyword 'dimension':";
    throw FatalError(where + " the case is " + std::to_string(spec.dimension) +
                     "-dimensional, but this program was built for dim = " + std::to_string(dim) +
                     " (ISPH_DIM=" + std::to_string(dim) + "); run its " +
                     std::to_string(spec.dimension) + "D build");
}

void checkParticleSetupSpec(const ParticleSetupSpec& spec)
{
    checkCaseDimension(spec);
    if (spec.dimension == 3)
    {
        checkParticleSetupSpec3D(spec);
        return;
    }
    if (!(spec.spacing > 0) || !std::isfinite(spec.spacing))
    {
        fail(spec.source, "spacing must be positive, found " + std::to_string(spec.spacing));
    }
    if (!(spec.domainMin.x() < spec.domainMax.x() && spec.domainMin.y() < spec.domainMax.y()))
    {
        throw FatalError(spec.domainOrigin + ": domain min " + str(spec.domainMin) +
                         " must be below max " + str(spec.domainMax) + " in every direction");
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
    for (const FluidRegion& region : spec.fluid)
    {
        if (region.shape == FluidRegion::Shape::box)
        {
            checkBox(region.source, region.min, region.max);
        }
        else
        {
            checkChain(region.source, region.points, true);
        }
        checkInsideDomain(spec, region.source, regionOutline(region));
    }
    for (const WallSpec& wall : spec.walls)
    {
        if (wall.shape == WallSpec::Shape::box)
        {
            checkBox(wall.source, wall.min, wall.max);
            checkInsideDomain(spec, wall.source, boxCorners(wall.min, wall.max));
        }
        else
        {
            checkChain(wall.source, wall.points, false);
            checkInsideDomain(spec, wall.source, wall.points);
        }
    }
    // Before the solitary wave's checks, whose search for the beach toe
    // steps a quarter spacing at a time.
    checkParticleBudget(spec);
    if (spec.solitaryWave)
    {
        checkSolitaryWave(spec);
    }
}

ParticleSet generateParticles(const ParticleSetupSpec& spec, std::ostream* warnings)
{
    checkCaseDimension(spec);
    if (spec.dimension == 3)
    {
        return generateParticles3D(spec, warnings);
    }
    checkParticleSetupSpec(spec);
    const double dx = spec.spacing;

    // --- Wall and dummy particles, layer by layer, nearest layer first.
    std::vector<WallChain> chains;
    for (const WallSpec& wall : spec.walls)
    {
        chains.push_back(wallChain(wall));
    }
    PointGrid solidGrid(dx);
    std::vector<SolidParticle> solids;
    for (int layer = 0; layer <= spec.dummyLayers; ++layer)
    {
        const double depth = (layer + 0.5) * dx;
        for (std::size_t w = 0; w < chains.size(); ++w)
        {
            const WallChain& chain = chains[w];
            const OffsetPath path =
                offsetChain(chain.points, chain.closed, chain.solidSide, depth, dx);
            for (const Point2& p : pointsAlongPath(path, dx))
            {
                // Where the offset copy of a short edge has folded over (an
                // inner corner deeper than the edge is long) or a block is too
                // thin for this layer, the point comes out too near the wall line.
                if (distanceToChain(chain.points, chain.closed, p) < depth - 0.3 * dx)
                {
                    continue;
                }
                if (chain.solidInside && !polygonContains(chain.points, p))
                {
                    continue;
                }
                if (solidGrid.anyWithin(p, 0.5 * dx))
                {
                    continue;
                }
                if (!insideBox(p, spec.domainMin, spec.domainMax))
                {
                    fail(spec.walls[w].source,
                         "its " + std::string(layer == 0 ? "wall" : "dummy") + " particle at " +
                             str(p) + " (layer " + std::to_string(layer) + ", " +
                             std::to_string(depth) +
                             " m behind the wall line) is outside the domain " +
                             str(spec.domainMin) + " - " + str(spec.domainMax) + " (" +
                             spec.domainOrigin + "); enlarge the domain");
                }
                solidGrid.add(p);
                solids.push_back({p, layer == 0 ? ParticleType::wall : ParticleType::dummy});
            }
        }
    }

    // --- Fluid: lattice points inside the regions, clear of the solid.
    const auto insideSolidBlock = [&](const Point2& p)
    {
        for (const WallChain& chain : chains)
        {
            if (chain.solidInside && polygonContains(chain.points, p))
            {
                return true;
            }
        }
        return false;
    };
    // (j, i), row by row, and the point's position (the lattice point moved by
    // latticeShift).
    std::map<std::pair<long, long>, Point2> fluidLattice;
    const auto latticePoint = [&](long j, long i)
    {
        Point2 p((i + 0.5) * dx, (j + 0.5) * dx);
        p.y() += latticeShift(spec, p);
        return p;
    };
    // A lattice point more than this behind a wall line is on the wall's
    // solid side.  Nearer ones come from rounding (a region drawn up to the
    // wall line, a polygon edge a hair off a sloping wall) and lie within
    // 0.99 dx of the wall layer, so they are dropped with the points in front.
    const double behindTolerance = 0.25 * dx;
    const auto wallBehind = [&](const Point2& p) -> std::optional<std::size_t>
    {
        for (std::size_t w = 0; w < chains.size(); ++w)
        {
            const WallChain& chain = chains[w];
            if (depthBehindWall(chain.points, chain.closed, chain.solidSide, p) > behindTolerance)
            {
                return w;
            }
        }
        return std::nullopt;
    };
    for (const FluidRegion& region : spec.fluid)
    {
        const PointChain outline = regionOutline(region);
        Point2 lo = outline[0];
        Point2 hi = outline[0];
        for (const Point2& p : outline)
        {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
        const long i0 = static_cast<long>(std::floor(lo.x() / dx)) - 1;
        const long i1 = static_cast<long>(std::ceil(hi.x() / dx)) + 1;
        const long j0 = static_cast<long>(std::floor(lo.y() / dx)) - 1;
        const long j1 = static_cast<long>(std::ceil(hi.y() / dx)) + 1;
        std::size_t kept = 0;
        std::size_t inside = 0;
        std::vector<std::size_t> behind(chains.size(), 0); // points on each wall's solid side
        std::size_t behindAny = 0;
        for (long j = j0; j <= j1; ++j)
        {
            for (long i = i0; i <= i1; ++i)
            {
                const Point2 p = latticePoint(j, i);
                if (!regionContains(region, p))
                {
                    continue;
                }
                ++inside;
                if (const auto w = wallBehind(p))
                {
                    ++behind[*w];
                    ++behindAny;
                    continue;
                }
                if (insideSolidBlock(p) || solidGrid.anyWithin(p, 0.99 * dx))
                {
                    continue;
                }
                ++kept;
                fluidLattice.emplace(std::make_pair(j, i), p);
            }
        }
        if (behindAny > 0)
        {
            const std::string counts =
                std::to_string(behindAny) + " of its " + std::to_string(inside) + " lattice points";
            if (!region.clipToWalls)
            {
                fail(region.source, counts + " lie on the solid side of " +
                                        solidSideText(spec, behind) +
                                        "; move the region to the fluid side, or add "
                                        "'clipToWalls yes;' to it to drop those points");
            }
            if (warnings)
            {
                *warnings << "--> Warning: " << region.source.describe()
                          << ": clipToWalls: dropped " << counts << " on the solid side of "
                          << solidSideText(spec, behind) << '\n';
            }
        }
        if (kept == 0)
        {
            fail(region.source,
                 inside == 0
                     ? "no lattice point ((i+1/2) dx, (j+1/2) dx) falls inside it at spacing " +
                           std::to_string(dx) + " m: it ends up with no particles"
                     : "all its " + std::to_string(inside) +
                           " lattice points lie inside a solid, behind a wall or within 0.99 dx "
                           "of a wall: it ends up with no particles");
        }
    }

    // The solitary wave's crest above the still water, clear of the solid alike.
    if (spec.solitaryWave)
    {
        for (const auto& [j, i] : solitaryWaveLattice(spec))
        {
            const Point2 p = latticePoint(j, i);
            if (!insideSolidBlock(p) && !solidGrid.anyWithin(p, 0.99 * dx))
            {
                fluidLattice.emplace(std::make_pair(j, i), p);
            }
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
    PointGrid wallGrid(dx);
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
        Vector g = Vector::Zero();
        g[0] = spec.gravity.x();
        g[1] = spec.gravity.y();
        initialiseHydrostaticPressure(particles, g, spec.density, (spec.dummyLayers + 2) * dx);
    }
    if (spec.solitaryWave)
    {
        initialiseSolitaryWave(particles, spec);
    }
    particles.checkConsistent();
    return particles;
}

} // namespace isph
