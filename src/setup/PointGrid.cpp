#include "setup/PointGrid.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace isph
{

template <int N> PointGridN<N>::PointGridN(double cellSize) : cellSize_(cellSize)
{
    if (!(cellSize > 0))
    {
        throw std::invalid_argument("PointGrid: cell size must be positive");
    }
}

template <int N> std::size_t PointGridN<N>::CellHash::operator()(const CellKey& key) const
{
    // Unsigned arithmetic (no overflow), odd multipliers mixing all indices.
    std::uint64_t h = 0x632BE59BD9B4E019ULL;
    for (const long index : key)
    {
        const auto i = static_cast<std::uint64_t>(index);
        h = (h ^ i) * 0x9E3779B97F4A7C15ULL;
        h ^= h >> 29;
    }
    return static_cast<std::size_t>(h);
}

template <int N> typename PointGridN<N>::CellKey PointGridN<N>::cellOf(const Point& p) const
{
    CellKey key;
    for (int d = 0; d < N; ++d)
    {
        key[d] = static_cast<long>(std::floor(p[d] / cellSize_));
    }
    return key;
}

template <int N> std::size_t PointGridN<N>::add(const Point& p)
{
    points_.push_back(p);
    cells_[cellOf(p)].push_back(points_.size() - 1);
    return points_.size() - 1;
}

template <int N>
std::optional<std::size_t> PointGridN<N>::nearestWithin(const Point& p, double radius) const
{
    const long reach = static_cast<long>(std::ceil(radius / cellSize_));
    const CellKey centre = cellOf(p);
    std::optional<std::size_t> best;
    double bestDistance = radius;
    // The (2 reach + 1)^N cells round p's, the first index outermost (in 2D
    // i then j, as the grid always walked them: the first of equally near
    // points wins).
    CellKey cell;
    for (int d = 0; d < N; ++d)
    {
        cell[d] = centre[d] - reach;
    }
    while (true)
    {
        const auto found = cells_.find(cell);
        if (found != cells_.end())
        {
            for (const std::size_t k : found->second)
            {
                const double distance = (points_[k] - p).norm();
                if (distance < bestDistance)
                {
                    bestDistance = distance;
                    best = k;
                }
            }
        }
        int d = N - 1;
        while (d >= 0 && cell[d] == centre[d] + reach)
        {
            cell[d] = centre[d] - reach;
            --d;
        }
        if (d < 0)
        {
            break;
        }
        ++cell[d];
    }
    return best;
}

template <int N> bool PointGridN<N>::anyWithin(const Point& p, double radius) const
{
    return nearestWithin(p, radius).has_value();
}

template <int N> std::size_t PointGridN<N>::nearest(const Point& p) const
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

template class PointGridN<2>;
template class PointGridN<3>;

} // namespace isph
