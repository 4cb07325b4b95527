#pragma once
// The fields of the fluid at fixed points, as a probe (a pressure sensor in
// a wall, a gauge in the water) reads them: the kernel-weighted (Shepard)
// average of the fluid particles within the kernel support 2h of the point x,
//
//   f(x) = sum_b f_b W(|x - r_b|, h) V_b / sum_b W(|x - r_b|, h) V_b,   V_b = m / rho_b,
//
// so that a point at a wall, whose support is half wall, reads the fluid's
// value and not a mixture with the wall particles'.  A point no fluid
// particle reaches is dry: it reads 0 (for p, the air's gauge pressure).
// The points are sorted into a cell grid of side 2h; each particle visits
// the 3^dim cells around it, so a step's sampling is O(N), whatever the
// number of points.
#include "core/Types.hpp"
#include "kernels/SmoothingKernel.hpp"
#include "neighbourhood/CellGrid.hpp"

#include <vector>

namespace isph
{

struct ParticleSet;

struct ProbeValues
{
    std::vector<scalar> p;
    std::vector<Vector> U;
    std::vector<scalar> weight; // sum_b W V_b: 0 where the point is dry
};

class ProbeSampler
{
public:
    ProbeSampler(std::vector<Vector> points, const SmoothingKernel& kernel);

    const std::vector<Vector>& points() const { return points_; }

    ProbeValues sample(const ParticleSet& particles, scalar mass) const;

private:
    std::vector<Vector> points_;
    SmoothingKernel kernel_;
    CellGrid grid_;
    std::vector<std::size_t> order_;     // points sorted by cell
    std::vector<std::size_t> cellStart_; // first sorted point of each cell
};

} // namespace isph
