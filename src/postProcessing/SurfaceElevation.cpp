#include "postProcessing/SurfaceElevation.hpp"

#include "core/FatalError.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace isph
{

namespace
{
const scalar notANumber = std::numeric_limits<scalar>::quiet_NaN();
} // namespace

FluidColumns::Footprint FluidColumns::footprint(const Vector& r)
{
    Footprint f;
    for (int k = 0; k < horizontalDims; ++k)
        f[k] = r[horizontalAxis(k)];
    return f;
}

FluidColumns::FluidColumns(const ParticleSet& particles, scalar columnWidth) : width_(columnWidth)
{
    if (!(columnWidth > 0))
        throw FatalError("free-surface columns: the column width must be positive");
    Footprint lo = Footprint::Constant(std::numeric_limits<scalar>::max());
    Footprint hi = Footprint::Constant(std::numeric_limits<scalar>::lowest());
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (!isFluid(particles.type[i]))
            continue;
        lo = lo.cwiseMin(footprint(particles.position[i]));
        hi = hi.cwiseMax(footprint(particles.position[i]));
    }
    if (lo[0] > hi[0])
        return; // no fluid
    min_ = lo;
    std::size_t nBins = 1;
    for (int k = 0; k < horizontalDims; ++k)
    {
        count_[k] = static_cast<long>(std::floor((hi[k] - lo[k]) / width_)) + 1;
        nBins *= static_cast<std::size_t>(count_[k]);
        if (nBins > (std::size_t(1) << 26))
            throw FatalError("free-surface columns: the fluid spans too many columns of width " +
                             std::to_string(width_));
    }
    bins_.resize(nBins);
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (!isFluid(particles.type[i]))
            continue;
        const Vector& r = particles.position[i];
        const Footprint f = footprint(r);
        std::size_t b = 0;
        for (int k = horizontalDims - 1; k >= 0; --k)
        {
            const long c =
                std::min(static_cast<long>(std::floor((f[k] - min_[k]) / width_)), count_[k] - 1);
            b = b * static_cast<std::size_t>(count_[k]) + static_cast<std::size_t>(c);
        }
        bins_[b].push_back({r[verticalAxis], f});
    }
    for (auto& bin : bins_)
        std::sort(bin.begin(), bin.end(),
                  [](const Entry& a, const Entry& b) { return a.height < b.height; });
}

std::vector<std::size_t> FluidColumns::binsAround(const Footprint& f0) const
{
    std::vector<std::size_t> bins;
    if (bins_.empty())
        return bins;
    long first[2] = {0, 0};
    long last[2] = {0, 0};
    for (int k = 0; k < horizontalDims; ++k)
    {
        first[k] =
            std::max(static_cast<long>(std::floor((f0[k] - 0.5 * width_ - min_[k]) / width_)), 0L);
        last[k] = std::min(static_cast<long>(std::floor((f0[k] + 0.5 * width_ - min_[k]) / width_)),
                           count_[k] - 1);
        if (first[k] > last[k])
            return bins;
    }
    const long jFirst = horizontalDims == 1 ? 0 : first[1];
    const long jLast = horizontalDims == 1 ? 0 : last[1];
    for (long j = jFirst; j <= jLast; ++j)
        for (long i = first[0]; i <= last[0]; ++i)
            bins.push_back(static_cast<std::size_t>(j * count_[0] + i));
    return bins;
}

bool FluidColumns::inside(const Entry& e, const Footprint& f0) const
{
    return ((e.footprint - f0).cwiseAbs().array() <= 0.5 * width_).all();
}

scalar FluidColumns::connectedTop(const Vector& base, scalar maxGap) const
{
    const Footprint f0 = footprint(base);
    const scalar y0 = base[verticalAxis];
    const std::vector<std::size_t> bins = binsAround(f0);
    if (bins.empty())
        return notANumber;
    // A merge walk over the (at most three, or nine in 3D) bins'
    // height-sorted lists, starting at y0 and stopping at the first gap:
    // only the particles of this column between y0 and its top are visited.
    const std::size_t nb = bins.size();
    std::vector<std::size_t> head(nb);
    for (std::size_t b = 0; b < nb; ++b)
    {
        const auto& bin = bins_[bins[b]];
        head[b] = static_cast<std::size_t>(std::lower_bound(bin.begin(), bin.end(), y0,
                                                            [](const Entry& e, scalar y)
                                                            { return e.height < y; }) -
                                           bin.begin());
    }
    scalar top = y0;
    bool any = false;
    while (true)
    {
        // The lowest next particle inside the column among the bins.
        long best = -1;
        scalar bestY = 0;
        for (std::size_t b = 0; b < nb; ++b)
        {
            const auto& bin = bins_[bins[b]];
            std::size_t& h = head[b];
            while (h < bin.size() && !inside(bin[h], f0))
                ++h;
            if (h < bin.size() && (best < 0 || bin[h].height < bestY))
            {
                best = static_cast<long>(b);
                bestY = bin[h].height;
            }
        }
        if (best < 0 || bestY - top > maxGap)
            break;
        top = std::max(top, bestY);
        any = true;
        ++head[static_cast<std::size_t>(best)];
    }
    return any ? top : notANumber;
}

scalar FluidColumns::lowest(const Vector& base) const
{
    const Footprint f0 = footprint(base);
    scalar low = notANumber;
    for (const std::size_t b : binsAround(f0))
    {
        for (const Entry& e : bins_[b])
        {
            if (inside(e, f0))
            {
                if (!(low <= e.height))
                    low = e.height;
                break; // sorted by height: the first inside the column is the lowest
            }
        }
    }
    return low;
}

std::vector<scalar> surfaceElevation(const ParticleSet& particles, const ColumnOptions& options)
{
    if (!(options.maxGap > 0))
        throw FatalError("free-surface elevation: maxGap must be positive");
    const FluidColumns columns(particles, options.columnWidth);
    const std::size_t n = particles.size();
    std::vector<scalar> eta(n, notANumber);
    for (std::size_t i = 0; i < n; ++i)
    {
        if (particles.type[i] == static_cast<std::uint8_t>(ParticleType::dummy))
            continue;
        const Vector& r = particles.position[i];
        const scalar top = columns.connectedTop(r, options.maxGap);
        if (!std::isnan(top))
            eta[i] = top + options.surfaceOffset;
    }
    // Dummies: their wall particle's value.
    const std::vector<long> wall = wallIndexOfDummies(particles);
    for (std::size_t i = 0; i < n; ++i)
        if (wall[i] >= 0)
            eta[i] = eta[static_cast<std::size_t>(wall[i])];
    return eta;
}

std::vector<long> wallIndexOfDummies(const ParticleSet& particles)
{
    const std::size_t n = particles.size();
    std::unordered_map<label, std::size_t> indexOfId;
    for (std::size_t i = 0; i < n; ++i)
        if (particles.type[i] == static_cast<std::uint8_t>(ParticleType::wall))
            indexOfId.emplace(particles.id[i], i);
    std::vector<long> wall(n, -1);
    for (std::size_t i = 0; i < n; ++i)
    {
        if (particles.type[i] != static_cast<std::uint8_t>(ParticleType::dummy))
            continue;
        const auto w = indexOfId.find(particles.wallId[i]);
        if (w != indexOfId.end())
            wall[i] = static_cast<long>(w->second);
    }
    return wall;
}

} // namespace isph
