#pragma once
// The local free-surface elevation eta above a point: the top of the water
// column standing on it.
//
// Definition used here.  The column of a point (x0, y0) is the strip
// |x - x0| <= w/2 (w = 2 dx by default in the utilities: one or two
// particles wide).  Walking up that strip from
// y0 through the fluid particles in order of height, the column continues
// while each next particle is no more than maxGap above the previous one;
// the last particle reached is the top.  eta = y_top + surfaceOffset.
//
// Why this and not something simpler:
//  * a global maximum of y (or of the free-surface particles' y) over the
//    whole fluid would give every particle the height of the highest splash
//    or run-up, far from it;
//  * the highest fluid particle of the strip alone (no connectivity) would
//    take spray, or the jet of an overturning front, flying above an air
//    gap as the water surface: the particles under the gap feel the air's
//    pressure (zero), not the weight of the jet, so the column must stop at
//    the gap;
//  * the solver's free-surface flags mark the particles that got p = 0, but
//    they also mark particles at the sides of a splash and inside thin
//    sheets; the top of the connected strip is the free-surface particle
//    directly above, which is what a hydrostatic head needs.
// The strip width: a collapsing column spreads sideways, so its particles
// drift apart horizontally (rows 1.5 dx apart and closer vertically are
// common at its foot) while staying aligned in lattice columns; a strip
// one dx wide then falls between two lattice columns for many rows, the walk
// stops at that false gap and eta comes out far too low.  A strip 2 dx wide
// always holds a particle of every row while the horizontal spacing is
// below 2 dx; on a surface of slope s it reads the top up to s dx too high,
// 0.02 a for dx = 0.02 a at slope 1.
// maxGap defaults (in the utilities) to the kernel radius 2h: a disordered
// particle set leaves a row out of the strip now and then, so the gap must
// be larger than dx, while an air gap the kernel cannot bridge is one the
// pressure equation also sees as a free surface.
//
// y is the vertical (index 1) in 2D and in 3D.  In 3D a column is the
// square |x - x0| <= w/2, |z - z0| <= w/2 instead of a strip: eta of a
// particle is that of its own (x, z), and a station of a profile is a point
// (x, z) (SurfaceProfile.hpp).
#include "particles/ParticleSet.hpp"

#include <cstddef>
#include <utility>
#include <vector>

namespace isph
{

struct ColumnOptions
{
    scalar columnWidth = 0;   // w, the strip width (2 dx in the utilities)
    scalar maxGap = 0;        // largest vertical gap inside one column
    scalar surfaceOffset = 0; // added to the top particle's centre to give eta
    scalar stationZ = 0;      // 3D: the z of a profile's stations (a line along x)
};

// The fluid particles binned in vertical columns of width w (strips in 2D,
// squares in 3D) and sorted by height, for column walks that visit only the
// particles of the column.
class FluidColumns
{
public:
    static constexpr int verticalAxis = 1;
    static constexpr int horizontalDims = dim - 1;
    // x, then z in 3D.
    static constexpr int horizontalAxis(int k) { return k == 0 ? 0 : 2; }
    using Footprint = Eigen::Matrix<scalar, horizontalDims, 1>;

    FluidColumns(const ParticleSet& particles, scalar columnWidth);

    // The y of the top particle of the column above `base` (its x, and z in
    // 3D; the walk starts at its height y itself); NaN when the first fluid
    // particle at or above it in the column is more than maxGap above it, or
    // there is none.
    scalar connectedTop(const Vector& base, scalar maxGap) const;

    // The lowest fluid particle's y in the column around base's x (and z);
    // NaN if none.  base's y is not used.
    scalar lowest(const Vector& base) const;

    scalar width() const { return width_; }

private:
    struct Entry
    {
        scalar height;
        Footprint footprint;
    };
    static Footprint footprint(const Vector& r);
    // The bins overlapping the column around f0, clipped to the grid.
    std::vector<std::size_t> binsAround(const Footprint& f0) const;
    bool inside(const Entry& e, const Footprint& f0) const;

    scalar width_ = 0;
    Footprint min_ = Footprint::Zero();
    long count_[2] = {0, 0}; // bins along each horizontal axis
    // Per bin (x fastest), its fluid particles sorted by height.
    std::vector<std::vector<Entry>> bins_;
};

// eta of every particle (NaN where undefined):
//   fluid: the top of its own column (always defined, at least its own y);
//   wall:  the top of the column of fluid standing on it, NaN when none
//          starts within maxGap above it (a dry or vertical wall);
//   dummy: that of its wall particle (wallId), as the solver gives a dummy
//          its wall particle's pressure.
std::vector<scalar> surfaceElevation(const ParticleSet& particles, const ColumnOptions& options);

// For every dummy particle the index of its wall particle (by wallId), -1
// for the other particles and for a dummy whose wall particle is missing.
std::vector<long> wallIndexOfDummies(const ParticleSet& particles);

} // namespace isph
