#include "setup/PointGrid.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace isph
{

PointGrid::PointGrid(double cellSize) : cellSize_(cellSize)
{
    if (!(cellSize > 0))
    {
        throw std::invalid_argument("PointGrid: cell size must be positive");
    }
}

std::size_t PointGrid::CellHash::operator()(const CellKey& key) const
{
    // Unsigned arithmetic (no overflow), odd multipliers mixing both indices.
    const auto i = static_cast<std::uint64_t>(key.i);
    const auto j = static_cast<std::uint64_t>(key.j);
    const std::uint64_t h = i * 0x9E3779B97F4A7C15ULL ^ (j + 0x632BE59BD9B4E019ULL + (i << 6));
    return static_cast<std::size_t>(h ^ (h >> 29));
}

long PointGrid::cellIndex(double x) const
{
    return static_cast<long>(std::floor(x / cellSize_));
}

std::size_t PointGrid::add(const Point2& p)
{
    points_.push_back(p);
    cells_[CellKey{cellIndex(p.x()), cellIndex(p.y())}].push_back(points_.size() - 1);
    return points_.size() - 1;
}

std::optional<std::size_t> PointGrid::nearestWithin(const Point2& p, double radius) const
{
    const long reach = static_cast<long>(std::ceil(radius / cellSize_));
    const long ci = cellIndex(p.x());
    const long cj = cellIndex(p.y());
    std::optional<std::size_t> best;
    double bestDistance = radius;
    for (long i = ci - reach; i <= ci + reach; ++i)
    {
        for (long j = cj - reach; j <= cj + reach; ++j)
        {
            const auto cell = cells_.find(CellKey{i, j});
            if (cell == cells_.end())
            {
                continue;
            }
            for (const std::size_t k : cell->second)
            {
                const double distance = (points_[k] - p).norm();
                if (distance < bestDistance)
                {
                    bestDistance = distance;
                    best = k;
                }
            }
        }
    }
    return best;
}

bool PointGrid::anyWithin(const Point2& p, double radius) const
{
    return nearestWithin(p, radius).has_value();
}

std::size_t PointGrid::nearest(const Point2& p) const
{
    if (points_.empty())
    {
        throw std::logic_error("PointGrid::nearest on an empty grid");
    }
    for (double radius = 2 * cellSize_;; radius *= 2)
    {
        if (const auto k = nearestWithin(p, radius))
        {
            return *k;
        }
        if (radius > 1e12 * cellSize_)
        {
            break;
        }
    }
    return 0;
}

} // namespace isph
