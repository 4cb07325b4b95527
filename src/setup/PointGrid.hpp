#pragma once
// A grid of square cells that points are added to one at a time, for the
// proximity questions of the particle generator ("is a particle already
// within r of here?", "which wall particle is nearest?") without comparing
// every pair.  Cells are hashed by their two full indices, so the grid needs
// no bounds and a point far from the origin shares no cell with another.
#include "setup/Polygon.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

namespace isph
{

class PointGrid
{
public:
    explicit PointGrid(double cellSize);

    // Adds p; returns its index (0, 1, 2, ... in the order added).
    std::size_t add(const Point2& p);

    std::size_t size() const { return points_.size(); }
    const Point2& point(std::size_t i) const { return points_[i]; }

    // True when some point lies strictly closer than radius to p.
    bool anyWithin(const Point2& p, double radius) const;

    // Index of the nearest point within radius of p, if any.
    std::optional<std::size_t> nearestWithin(const Point2& p, double radius) const;

    // Index of the nearest point (the grid must not be empty).
    std::size_t nearest(const Point2& p) const;

private:
    struct CellKey
    {
        long i;
        long j;
        bool operator==(const CellKey& other) const { return i == other.i && j == other.j; }
    };
    struct CellHash
    {
        std::size_t operator()(const CellKey& key) const;
    };
    long cellIndex(double x) const;

    double cellSize_;
    std::vector<Point2> points_;
    std::unordered_map<CellKey, std::vector<std::size_t>, CellHash> cells_;
};

} // namespace isph
