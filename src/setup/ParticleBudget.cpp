#include "setup/ParticleBudget.hpp"

#include "core/FatalError.hpp"
#include "setup/Solid3D.hpp"
#include "setup/SolitaryWave.hpp"
#include "setup/TriangleMeshGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace isph
{

namespace
{
// Beyond this many spacings from the origin (i + 1/2) dx is no longer exact
// in a double (2^52 = 4.5e15) and the lattice's long indices lose their meaning.
constexpr double maxLatticeIndex = 1e15;

// A region's bounding box may hold this many times maxParticles lattice
// points; the tutorials' regions fill half or more of their boxes.
constexpr double scanFactor = 4;

// "5000" below a million, "2.0e18" above.
std::string approximately(double value)
{
    if (value < 1e6)
    {
        return std::to_string(std::llround(value));
    }
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%.1e", value);
    std::string text = buffer; // "2.0e+18"
    const auto e = text.find('e');
    std::string exponent = text.substr(e + 1);
    if (!exponent.empty() && exponent[0] == '+')
    {
        exponent.erase(0, 1);
    }
    while (exponent.size() > 1 && exponent[0] == '0')
    {
        exponent.erase(0, 1);
    }
    return text.substr(0, e + 1) + exponent;
}

std::string number(double value)
{
    std::ostringstream s;
    s << value;
    return s.str();
}

std::string spacingKeyword(const ParticleSetupSpec& spec)
{
    const std::string origin =
        spec.spacingOrigin.empty() ? spec.source.describe() : spec.spacingOrigin;
    return origin + ": keyword 'spacing': " + number(spec.spacing) + " m";
}

std::string limitText(const ParticleSetupSpec& spec, double factor)
{
    const std::string where = spec.maxParticlesOrigin.empty()
                                  ? "the default; set maxParticles in " + spec.source.describe()
                                  : spec.maxParticlesOrigin;
    return (factor == 1 ? std::string() : approximately(factor) + " x ") + "maxParticles " +
           std::to_string(spec.maxParticles) + " (" + where + ")";
}

PointChain outlineOf(const FluidRegion& region)
{
    if (region.shape == FluidRegion::Shape::box)
    {
        return {region.min, Point2(region.max.x(), region.min.y()), region.max,
                Point2(region.min.x(), region.max.y())};
    }
    return region.points;
}

double regionMeasure(const FluidRegion& region)
{
    return std::abs(signedArea(outlineOf(region)));
}

double wallMeasure(const WallSpec& wall)
{
    if (wall.shape == WallSpec::Shape::box)
    {
        return 2 * ((wall.max.x() - wall.min.x()) + (wall.max.y() - wall.min.y()));
    }
    double length = 0;
    for (std::size_t i = 0; i + 1 < wall.points.size(); ++i)
    {
        length += (wall.points[i + 1] - wall.points[i]).norm();
    }
    return length;
}

// A 3D shape's volume (fluid) and surface area (walls; a tank's floor and
// four sides).
double volume3D(const Shape3D& shape)
{
    constexpr double pi = 3.14159265358979323846;
    switch (shape.kind)
    {
    case Shape3D::Kind::box:
    case Shape3D::Kind::tank:
        return (shape.max - shape.min).prod();
    case Shape3D::Kind::cylinder:
        return pi * shape.radius * shape.radius * shape.height;
    case Shape3D::Kind::stl:
        return enclosedVolume(shape.mesh);
    }
    return 0;
}

double area3D(const Shape3D& shape)
{
    constexpr double pi = 3.14159265358979323846;
    const Point3 size = shape.max - shape.min;
    switch (shape.kind)
    {
    case Shape3D::Kind::box:
        return 2 * (size.x() * size.y() + size.y() * size.z() + size.z() * size.x());
    case Shape3D::Kind::tank:
        return size.x() * size.z() + 2 * size.y() * (size.x() + size.z());
    case Shape3D::Kind::cylinder:
        return 2 * pi * shape.radius * (shape.height + shape.radius);
    case Shape3D::Kind::stl:
        return surfaceArea(shape.mesh);
    }
    return 0;
}

// The solitary wave's crest above still water over the fluid's x-range, if
// its parameters make sense (checkSolitaryWave reports them otherwise).
double waveMeasure(const ParticleSetupSpec& spec)
{
    if (!spec.solitaryWave)
    {
        return 0;
    }
    const SolitaryWaveSpec& wave = *spec.solitaryWave;
    const double g = spec.gravity.norm();
    if (!(wave.depth > 0 && wave.height > 0 && g > 0) || !std::isfinite(wave.depth) ||
        !std::isfinite(wave.height))
    {
        return 0;
    }
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (const FluidRegion& region : spec.fluid)
    {
        for (const Point2& p : outlineOf(region))
        {
            lo = std::min(lo, p.x());
            hi = std::max(hi, p.x());
        }
    }
    return lo < hi ? SolitaryWave(wave, g).volume(lo, hi) : 0.0;
}
} // namespace

ParticleEstimate estimateParticles(const ParticleSetupSpec& spec)
{
    const double dx = spec.spacing;
    const bool solid3D = spec.dimension == 3;
    // The volume a fluid particle stands for, the wall surface a solid particle stands for.
    const double cell = std::pow(dx, spec.dimension);
    const double face = std::pow(dx, spec.dimension - 1);
    ParticleEstimate estimate;
    for (const FluidRegion& region : spec.fluid)
    {
        estimate.fluid += (solid3D ? volume3D(region.shape3D) : regionMeasure(region)) / cell;
    }
    estimate.fluid += waveMeasure(spec) / cell;
    const double layers = 1.0 + std::max(0, spec.dummyLayers);
    for (const WallSpec& wall : spec.walls)
    {
        estimate.solid += (solid3D ? area3D(wall.shape3D) : wallMeasure(wall)) / face * layers;
    }
    return estimate;
}

void checkParticleBudget(const ParticleSetupSpec& spec)
{
    const double dx = spec.spacing;
    const double limit = static_cast<double>(spec.maxParticles);
    if (!(limit >= 1))
    {
        throw FatalError(spec.source.describe() + ": maxParticles must be at least 1, found " +
                         std::to_string(spec.maxParticles));
    }
    // Every region and wall lies inside the domain (checked before), so its
    // corners bound every lattice index.
    const bool solid3D = spec.dimension == 3;
    const Point3 lowCorner =
        solid3D ? spec.domainMin3 : Point3(spec.domainMin.x(), spec.domainMin.y(), 0);
    const Point3 highCorner =
        solid3D ? spec.domainMax3 : Point3(spec.domainMax.x(), spec.domainMax.y(), 0);
    for (const Point3& corner : {lowCorner, highCorner})
    {
        const double far = corner.cwiseAbs().maxCoeff() / dx;
        if (!(far <= maxLatticeIndex))
        {
            std::ostringstream s;
            s << spacingKeyword(spec) << ": the domain corner (" << corner.x() << ' ' << corner.y()
              << (solid3D ? " " + number(corner.z()) : std::string()) << ") (" << spec.domainOrigin
              << ") is " << approximately(far) << " spacings from the origin, more than the "
              << approximately(maxLatticeIndex)
              << " the lattice's indices allow; move the case nearer the origin or coarsen "
                 "the spacing";
            throw FatalError(s.str());
        }
    }

    const ParticleEstimate estimate = estimateParticles(spec);
    if (!(estimate.total() <= limit))
    {
        throw FatalError(
            spacingKeyword(spec) + " would make about " + approximately(estimate.total()) +
            " particles (" + approximately(estimate.fluid) + " fluid, " +
            approximately(estimate.solid) + " wall and dummy; about " +
            approximately(estimate.total() * setupBytesPerParticle) + " bytes in particleSetup, " +
            approximately(estimate.total() * solverBytesPerParticle) + " in isphFoam), more than " +
            limitText(spec, 1) + "; raise maxParticles or coarsen the spacing");
    }

    // The generator visits every lattice point of a region's bounding box
    // (one spacing of margin each way).
    for (const FluidRegion& region : spec.fluid)
    {
        double scanned = 0;
        if (solid3D)
        {
            const Solid3D shape(region.shape3D, dx);
            scanned = (((shape.upperCorner() - shape.lowerCorner()) / dx).array() + 3).prod();
        }
        else
        {
            const PointChain outline = outlineOf(region);
            Point2 lo = outline[0];
            Point2 hi = outline[0];
            for (const Point2& p : outline)
            {
                lo = lo.cwiseMin(p);
                hi = hi.cwiseMax(p);
            }
            scanned = ((hi.x() - lo.x()) / dx + 3) * ((hi.y() - lo.y()) / dx + 3);
        }
        if (!(scanned <= scanFactor * limit))
        {
            throw FatalError(region.source.describe() + ": its bounding box holds about " +
                             approximately(scanned) + " lattice points (" + spacingKeyword(spec) +
                             "), which the generator visits one by one, more than " +
                             limitText(spec, scanFactor) +
                             "; raise maxParticles, coarsen the spacing or split the region");
        }
    }
}

} // namespace isph
