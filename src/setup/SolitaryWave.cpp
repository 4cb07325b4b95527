#include "setup/SolitaryWave.hpp"

#include "core/FatalError.hpp"
#include "particles/ParticleSet.hpp"
#include "setup/HydrostaticInitialiser.hpp"
#include "setup/ParticleGenerator.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_roots.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace isph
{

namespace
{
// sech^2(a), without overflow for large |a|.
double sech2(double a)
{
    const double e = std::exp(-2 * std::abs(a));
    return 4 * e / ((1 + e) * (1 + e));
}

std::string num(double v)
{
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

[[noreturn]] void fail(const std::string& origin, const std::string& keyword,
                       const std::string& what)
{
    throw FatalError(origin + ": initialCondition: keyword '" + keyword + "': " + what);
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

bool contains(const FluidRegion& region, const Point2& p)
{
    if (region.shape == FluidRegion::Shape::box)
    {
        return p.x() >= region.min.x() && p.x() < region.max.x() && p.y() >= region.min.y() &&
               p.y() < region.max.y();
    }
    return polygonContains(region.points, p);
}

// The x-range of all fluid regions.
std::pair<double, double> fluidXRange(const ParticleSetupSpec& spec)
{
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
    return {lo, hi};
}

struct DepthRoot
{
    const ParticleSetupSpec* spec;
    double target;
};

double depthMinusTarget(double x, void* params)
{
    const auto* r = static_cast<const DepthRoot*>(params);
    return stillWaterDepth(*r->spec, x) - r->target;
}

const SolitaryWaveSpec& waveOf(const ParticleSetupSpec& spec)
{
    if (!spec.solitaryWave)
    {
        throw FatalError("solitary wave: the setup has no solitaryWave initial condition");
    }
    return *spec.solitaryWave;
}
} // namespace

SolitaryWave::SolitaryWave(const SolitaryWaveSpec& spec, double gravity)
    : spec_(spec), g_(gravity), k_(std::sqrt(3 * spec.height / (4 * std::pow(spec.depth, 3)))),
      c_(std::sqrt(gravity * (spec.depth + spec.height)))
{
}

double SolitaryWave::wavelength() const
{
    return 2 * gsl_acosh(std::sqrt(20.0)) / k_;
}

double SolitaryWave::halfWidthAt(double fraction) const
{
    return gsl_acosh(1 / std::sqrt(fraction)) / k_;
}

double SolitaryWave::eta(double x) const
{
    return spec_.height * sech2(k_ * (x - spec_.crest));
}

double SolitaryWave::detadx(double x) const
{
    return -2 * k_ * eta(x) * std::tanh(k_ * (x - spec_.crest));
}

double SolitaryWave::u(double x) const
{
    const double e = eta(x);
    return c_ * e / (spec_.depth + e);
}

double SolitaryWave::dudx(double x) const
{
    const double e = eta(x);
    return c_ * spec_.depth / ((spec_.depth + e) * (spec_.depth + e)) * detadx(x);
}

double SolitaryWave::w(double x, double y, double yBed, double bedSlope) const
{
    return u(x) * bedSlope - (y - yBed) * dudx(x);
}

double SolitaryWave::pressure(double x, double y, double rho) const
{
    return rho * g_ * std::max(0.0, spec_.stillWaterLevel + eta(x) - y);
}

double SolitaryWave::volume(double a, double b) const
{
    return spec_.height / k_ *
           (std::tanh(k_ * (b - spec_.crest)) - std::tanh(k_ * (a - spec_.crest)));
}

double stillWaterDepth(const ParticleSetupSpec& spec, double x)
{
    const double level = waveOf(spec).stillWaterLevel;
    const double eps = 1e-9 * std::max(1.0, waveOf(spec).depth);
    double lowest = std::numeric_limits<double>::infinity();
    for (const FluidRegion& region : spec.fluid)
    {
        if (!contains(region, Point2(x, level - eps)))
        {
            continue;
        }
        const PointChain outline = outlineOf(region);
        for (std::size_t e = 0; e < outline.size(); ++e)
        {
            const Point2& a = outline[e];
            const Point2& b = outline[(e + 1) % outline.size()];
            if (a.x() == b.x() || x < std::min(a.x(), b.x()) || x > std::max(a.x(), b.x()))
            {
                continue;
            }
            const double y = a.y() + (x - a.x()) * (b.y() - a.y()) / (b.x() - a.x());
            if (y < level)
            {
                lowest = std::min(lowest, y);
            }
        }
    }
    return std::isfinite(lowest) ? level - lowest : 0.0;
}

std::pair<double, double> bedAt(const ParticleSetupSpec& spec, double x)
{
    const SolitaryWaveSpec& wave = waveOf(spec);
    const double delta = 1e-3 * wave.depth;
    const double level = wave.stillWaterLevel;
    const double slope =
        -(stillWaterDepth(spec, x + delta) - stillWaterDepth(spec, x - delta)) / (2 * delta);
    return {level - stillWaterDepth(spec, x), slope};
}

double beachToe(const ParticleSetupSpec& spec)
{
    const SolitaryWaveSpec& wave = waveOf(spec);
    DepthRoot root{&spec, wave.depth * (1 - 1e-6)};
    const double xEnd = fluidXRange(spec).second;
    // The first sign change landward of the crest, in steps of a quarter
    // spacing (the bed may have several kinks), then Brent inside it.
    const double step = 0.25 * (spec.spacing > 0 ? spec.spacing : 0.01 * wave.depth);
    double a = wave.crest;
    if (depthMinusTarget(a, &root) < 0)
    {
        return a;
    }
    double b = a;
    for (;;)
    {
        if (b >= xEnd)
        {
            return std::numeric_limits<double>::infinity();
        }
        b = std::min(a + step, xEnd);
        if (depthMinusTarget(b, &root) < 0)
        {
            break;
        }
        a = b;
    }
    gsl_function f{&depthMinusTarget, &root};
    gsl_error_handler_t* old = gsl_set_error_handler_off();
    gsl_root_fsolver* s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    gsl_root_fsolver_set(s, &f, a, b);
    double x = 0.5 * (a + b);
    for (int iter = 0; iter < 200; ++iter)
    {
        if (gsl_root_fsolver_iterate(s) != GSL_SUCCESS)
        {
            break;
        }
        x = gsl_root_fsolver_root(s);
        if (gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s),
                                   1e-9 * wave.depth, 0) == GSL_SUCCESS)
        {
            break;
        }
    }
    gsl_root_fsolver_free(s);
    gsl_set_error_handler(old);
    return x;
}

void checkSolitaryWave(const ParticleSetupSpec& spec)
{
    const SolitaryWaveSpec& wave = waveOf(spec);
    if (!(wave.depth > 0) || !std::isfinite(wave.depth))
    {
        fail(wave.depthOrigin, "depth",
             "the still-water depth d must be positive, found " + num(wave.depth));
    }
    if (!(wave.height > 0) || !(wave.height < wave.depth))
    {
        fail(wave.heightOrigin, "height",
             "the wave height H must be positive and below the depth d = " + num(wave.depth) +
                 ", found " + num(wave.height));
    }
    const double g = spec.gravity.norm();
    if (!(g > 0))
    {
        throw FatalError(wave.source.describe() + ": a solitary wave needs gravity (constant/g)");
    }
    const SolitaryWave sw(wave, g);
    const double h0 = stillWaterDepth(spec, wave.crest);
    if (std::abs(h0 - wave.depth) > 0.01 * wave.depth)
    {
        fail(wave.crestOrigin, "crest",
             "the crest at x = " + num(wave.crest) + " m stands on still water " + num(h0) +
                 " m deep, not on the flat bed of depth d = " + num(wave.depth) +
                 " m (the fluid regions' bottom there is not at stillWaterLevel - depth)");
    }
    double toe = beachToe(spec);
    const double halfL = 0.5 * sw.wavelength();
    auto [xSea, xLand] = fluidXRange(spec);
    // A vertical end (the depth drops from d to nothing at once) is a wall,
    // not a beach: the wave's 1% tail must stay clear of it, as seaward.
    if (std::isfinite(toe) && stillWaterDepth(spec, toe + 1e-3 * wave.depth) < 0.5 * wave.depth)
    {
        xLand = std::min(xLand, toe);
        toe = std::numeric_limits<double>::infinity();
    }
    if (std::isfinite(toe))
    {
        const double etaToe = sw.eta(toe);
        if (etaToe > 1.01 * 0.05 * wave.height)
        {
            fail(wave.crestOrigin, "crest",
                 "the wave overlaps the beach: the bed leaves the depth d at x = " + num(toe) +
                     " m (the toe), where eta = " + num(etaToe / wave.height) +
                     " H, above H/20; the crest must be at least L/2 = " + num(halfL) +
                     " m seaward of the toe (crest <= " + num(toe - halfL) + " m)");
        }
    }
    else if (wave.crest + sw.halfWidthAt(0.01) > xLand)
    {
        fail(wave.crestOrigin, "crest",
             "the wave's 1% tail reaches x = " + num(wave.crest + sw.halfWidthAt(0.01)) +
                 " m, beyond the landward end of the fluid at x = " + num(xLand) + " m");
    }
    const double tail = wave.crest - sw.halfWidthAt(0.01);
    if (tail < xSea || tail < spec.domainMin.x())
    {
        fail(wave.crestOrigin, "crest",
             "the wave's 1% tail (eta = 0.01 H) reaches x = " + num(tail) +
                 " m, beyond the seaward end of the fluid at x = " + num(xSea) +
                 " m (and the domain from x = " + num(spec.domainMin.x()) +
                 " m): move the crest at least " + num(xSea - tail) +
                 " m landward or extend the flat bed seaward");
    }
}

std::vector<std::pair<long, long>> solitaryWaveLattice(const ParticleSetupSpec& spec)
{
    const SolitaryWaveSpec& wave = waveOf(spec);
    const SolitaryWave sw(wave, spec.gravity.norm());
    const double dx = spec.spacing;
    const auto [lo, hi] = fluidXRange(spec);
    std::vector<std::pair<long, long>> cells;
    const long i0 = static_cast<long>(std::floor(lo / dx)) - 1;
    const long i1 = static_cast<long>(std::ceil(hi / dx)) + 1;
    for (long i = i0; i <= i1; ++i)
    {
        const double x = (i + 0.5) * dx;
        if (!(stillWaterDepth(spec, x) > 0))
        {
            continue;
        }
        const double top = wave.stillWaterLevel + sw.eta(x);
        // The lattice points of the column, moved as the still water's are
        // (bedFittedLattice): the shift is the column's, whatever the height.
        const double shift = latticeShift(spec, Point2(x, wave.stillWaterLevel));
        for (long j = static_cast<long>(std::floor(wave.stillWaterLevel / dx)) - 1;
             (j + 0.5) * dx + shift < top; ++j)
        {
            const double y = (j + 0.5) * dx + shift;
            if (y >= wave.stillWaterLevel)
            {
                cells.push_back({j, i});
            }
        }
    }
    return cells;
}

void initialiseSolitaryWave(ParticleSet& particles, const ParticleSetupSpec& spec)
{
    const SolitaryWaveSpec& wave = waveOf(spec);
    const SolitaryWave sw(wave, spec.gravity.norm());
    for (std::size_t p = 0; p < particles.size(); ++p)
    {
        if (!isFluid(particles.type[p]))
        {
            continue;
        }
        const double x = particles.position[p][0];
        const double y = particles.position[p][dim - 1];
        const auto [yBed, slope] = bedAt(spec, x);
        Vector u = Vector::Zero();
        u[0] = sw.u(x);
        u[dim - 1] = sw.w(x, y, yBed, slope);
        particles.velocity[p] = u;
        if (spec.hydrostaticPressure)
        {
            particles.pressure[p] = sw.pressure(x, y, spec.density);
        }
    }
}

} // namespace isph
