#pragma once
// A grid of square (2D) or cubic (3D) cells that points are added to one at
// a time, for the proximity questions of the particle generator ("is a
// particle already within r of here?", "which wall particle is nearest?")
// without comparing every pair.  Cells are hashed by their full indices, so
// the grid needs no bounds and a point far from the origin shares no cell
// with another.
#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

namespace isph
{

template <int N> class PointGridN
{
public:
    using Point = Eigen::Matrix<double, N, 1>;

    explicit PointGridN(double cellSize);

    // Adds p; returns its index (0, 1, 2, ... in the order added).
    std::size_t add(const Point& p);

    std::size_t size() const { return points_.size(); }
    const Point& point(std::size_t i) const { return points_[i]; }

    // True when some point lies strictly closer than radius to p.
    bool anyWithin(const Point& p, double radius) const;

    // Index of the nearest point within radius of p, if any.
    std::optional<std::size_t> nearestWithin(const Point& p, double radius) const;

    // Index of the nearest point (the grid must not be empty).
    std::size_t nearest(const Point& p) const;

private:
    using CellKey = std::array<long, N>;
    struct CellHash
    {
        std::size_t operator()(const CellKey& key) const;
    };
    CellKey cellOf(const Point& p) const;

    double cellSize_;
    std::vector<Point> points_;
    std::unordered_map<CellKey, std::vector<std::size_t>, CellHash> cells_;
};

using PointGrid = PointGridN<2>;
using PointGrid3 = PointGridN<3>;

extern template class PointGridN<2>;
extern template class PointGridN<3>;

} // namespace isph
