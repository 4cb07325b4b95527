#include "dynamics/FreeSurfacePressure.hpp"

#include "dictionary/ModelTable.hpp"
#include "dynamics/SphModel.hpp"
#include "dynamics/SurfacePressureGradient.hpp"
#include "neighbourhood/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace isph
{

namespace
{
// The geometric outward normal of a free-surface particle: minus
// sum_b grad W_ab over every neighbour within the support, dummies included
// when `withDummies` (the solid is no gap), normalised; false when the sum
// vanishes.
bool geometricNormal(const ParticleSet& p, const NeighbourList& nl, const SphModel& model,
                     std::size_t a, bool withDummies, Vector& outward)
{
    const scalar r2max = model.kernel.radius() * model.kernel.radius();
    const auto dummy = static_cast<std::uint8_t>(ParticleType::dummy);
    Vector inward = Vector::Zero();
    for (const std::int32_t* it = nl.begin(a); it != nl.end(a); ++it)
    {
        const auto b = static_cast<std::size_t>(*it);
        if (p.type[b] == dummy && !withDummies)
            continue;
        const Vector rab = p.position[a] - p.position[b];
        const scalar r2 = rab.squaredNorm();
        if (r2 >= r2max || r2 == 0)
            continue;
        inward += model.kernel.gradW(rab, std::sqrt(r2));
    }
    const scalar norm = inward.norm();
    if (!(norm > 0))
        return false;
    outward = -inward / norm;
    return true;
}

// The height along `outward` of the outermost fluid particle of a's own
// column (within dx/2 of the line through a along it); 0 when a is the
// outermost.
scalar heightAbove(const ParticleSet& p, const NeighbourList& nl, const SphModel& model,
                   std::size_t a, const Vector& outward)
{
    const scalar r2max = model.kernel.radius() * model.kernel.radius();
    const scalar column2 = 0.25 * model.spacing * model.spacing;
    scalar above = 0;
    for (const std::int32_t* it = nl.begin(a); it != nl.end(a); ++it)
    {
        const auto b = static_cast<std::size_t>(*it);
        if (!isFluid(p.type[b]))
            continue;
        const Vector rba = p.position[b] - p.position[a];
        const scalar along = rba.dot(outward);
        if (along > above && rba.squaredNorm() < r2max &&
            rba.squaredNorm() - along * along < column2)
            above = along;
    }
    return above;
}

using Matrix = Eigen::Matrix<scalar, dim, dim>;

// The surface's normal at a free-surface particle for the ghost fluid: the
// surface is the isobar P = 0, so its normal is -grad P / |grad P|, and the
// corrected form K^-1 sum gives grad P exactly for a linear P however the
// particles lie.  The geometric normal tilts with every particle's
// displacement: rho g times that tilt drove the top rows of the still tank
// along each other, and next to a wall, where the dry wall above the water
// fills the support, it leans away from the wall, so that the column of a
// second-row particle missed the particle above it and its ghosts were put
// a spacing too near (the 3D tank's second row rose at the walls).  Where
// the gradient is weak (free fall, or a start without pressure) the
// geometric normal serves.
Vector isobarNormal(const ParticleSet& p, const NeighbourList& nl, const SphModel& model,
                    std::size_t a, const DifferenceSums& s)
{
    if (std::abs(s.K.determinant()) > 0.05)
    {
        const Vector fitted = s.K.inverse() * s.sum;
        const scalar norm = fitted.norm();
        if (norm > 0.1 * model.rho0 * model.g.norm())
            return -fitted / norm;
    }
    Vector outward = Vector::Zero();
    geometricNormal(p, nl, model, a, true, outward);
    return outward;
}

class HydrostaticOffset final : public FreeSurfacePressure
{
public:
    explicit HydrostaticOffset(scalar depth) : depth_(depth) {}

    void compute(const ParticleSet& p, const NeighbourList& nl, const SphModel& model,
                 std::vector<scalar>& value, std::vector<Vector>& normal) const override
    {
        const std::size_t n = p.size();
        value.assign(n, 0);
        normal.clear();
#pragma omp parallel for schedule(dynamic, 128)
        for (std::size_t a = 0; a < n; ++a)
        {
            if (!isFluid(p.type[a]) || !p.freeSurface[a])
                continue;
            // The column, not the whole support, so that a particle at the
            // foot of a concave surface is not given its neighbours' height;
            // a second-row particle that the detector flags gets its depth's
            // pressure, not the top row's.
            Vector outward;
            if (!geometricNormal(p, nl, model, a, false, outward))
                continue;
            value[a] = model.rho0 * std::max<scalar>(0, -model.g.dot(outward)) *
                       (depth_ * model.spacing + heightAbove(p, nl, model, a, outward));
        }
    }

private:
    scalar depth_;
};

class GhostFluid final : public FreeSurfacePressure
{
public:
    GhostFluid(scalar distance, scalar minDensityRatio, bool surfaceSource)
        : distance_(distance), minDensityRatio_(minDensityRatio), surfaceSource_(surfaceSource)
    {
    }

    // d_a = distance dx + the height of the water above a in its column: a
    // particle of the second row that the detector flags lies a spacing
    // deeper than the surface's and its ghosts continue its P to 0 that
    // much further out (with d = dx/2 there its P was pulled to the top
    // row's and the rows mixed; the tank's second row flickers about
    // beta = 0.98).  Wall particles: distance dx.
    void compute(const ParticleSet& p, const NeighbourList& nl, const SphModel& model,
                 std::vector<scalar>& value, std::vector<Vector>& normal) const override
    {
        const std::size_t n = p.size();
        const scalar d = distance_ * model.spacing;
        normal.assign(n, Vector::Zero());
        const scalar r2max = model.kernel.radius() * model.kernel.radius();
        const scalar sprayDensity = minDensityRatio_ * model.rho0;
        value.assign(n, 0);
#pragma omp parallel for schedule(dynamic, 128)
        for (std::size_t a = 0; a < n; ++a)
        {
            if (p.type[a] == static_cast<std::uint8_t>(ParticleType::dummy))
                continue;
            if (!isFluid(p.type[a]))
            {
                if (p.freeSurface[a] && geometricNormal(p, nl, model, a, true, normal[a]))
                    value[a] = d;
                continue;
            }
            if (p.freeSurface[a] && p.density[a] < sprayDensity)
                continue; // spray: P = 0 at the particle
            bool nearSurface = p.freeSurface[a] != 0;
            for (const std::int32_t* it = nl.begin(a); it != nl.end(a) && !nearSurface; ++it)
            {
                const auto b = static_cast<std::size_t>(*it);
                nearSurface = isFluid(p.type[b]) && p.freeSurface[b] &&
                              (p.position[a] - p.position[b]).squaredNorm() < r2max;
            }
            if (!nearSurface)
                continue;
            const Vector outward = isobarNormal(p, nl, model, a, differenceSums(p, nl, model, a));
            if (outward.isZero())
                continue; // no neighbour: P = 0 at the particle
            normal[a] = outward;
            value[a] = d + heightAbove(p, nl, model, a, outward);
        }
    }
    bool ghost() const override
    {
        return true;
    }

    void adjustSource(const ParticleSet& p, std::vector<scalar>& source) const override
    {
        if (surfaceSource_)
            return;
        const std::size_t n = p.size();
#pragma omp parallel for schedule(static)
        for (std::size_t a = 0; a < n; ++a)
            if (p.freeSurface[a])
                source[a] = 0;
    }

    // The ghosts continue P linearly from P_a to 0 at d_a along n:
    // P_g - P_a = -(P_a / d_a) n.(r_g - r_a).  Their part of
    // sum_g V_g (P_g - P_a) grad W_ag is -(P_a / d_a) K_g n with
    // K_g = sum_g V_g grad W_ag (r_g - r_a)^T, and K over a full support is
    // the identity, so K_g = I - K over the neighbours present.  The
    // completed form is exact for a pressure linear across the particle and
    // the surface, as the corrected form is for one linear across the
    // neighbours; unlike it, it feels the particle's own P against the
    // surface's 0.  n: compute()'s, the equation's.  Dry walls at P <= 0 are left out of
    // the sums (differenceSums) and so count among the ghosts.
    void completeGradient(const ParticleSet& p, const NeighbourList& nl, const SphModel& model,
                          const std::vector<scalar>& distance, const std::vector<Vector>& normal,
                          std::vector<Vector>& grad) const override
    {
        const std::size_t n = p.size();
#pragma omp parallel for schedule(dynamic, 64)
        for (std::size_t a = 0; a < n; ++a)
        {
            if (!isFluid(p.type[a]) || !p.freeSurface[a] || !(distance[a] > 0))
                continue;
            const DifferenceSums s = differenceSums(p, nl, model, a);
            grad[a] =
                (s.sum - (p.pressure[a] / distance[a]) * ((Matrix::Identity() - s.K) * normal[a])) /
                model.rho0;
        }
    }

private:
    scalar distance_;        // units of dx
    scalar minDensityRatio_; // below it a free-surface particle is spray
    bool surfaceSource_;     // false: the free-surface particles' source is 0
};
} // namespace

std::unique_ptr<FreeSurfacePressure> FreeSurfacePressure::New(const Dictionary& sphSchemes,
                                                              std::string* summary)
{
    static const ModelTable<FreeSurfacePressure> table(
        "freeSurfacePressure", "zero",
        {{"zero",
          [](const ModelCoefficients&) -> std::unique_ptr<FreeSurfacePressure> { return nullptr; }},
         {"hydrostaticOffset",
          [](const ModelCoefficients& c) -> std::unique_ptr<FreeSurfacePressure>
          {
              const scalar depth = c.get<double>("depth", 0.5);
              c.require(depth > 0 && depth <= 1, "depth", "a value in (0, 1] (units of dx)", depth);
              return std::make_unique<HydrostaticOffset>(depth);
          }},
         {"ghostFluid",
          [](const ModelCoefficients& c) -> std::unique_ptr<FreeSurfacePressure>
          {
              const scalar distance = c.get<double>("distance", 0.5);
              c.require(distance > 0 && distance <= 2, "distance",
                        "a value in (0, 2] (units of dx)", distance);
              const scalar minDensity = c.get<double>("minDensityRatio", 0.7);
              c.require(minDensity >= 0 && minDensity < 1, "minDensityRatio", "a value in [0, 1)",
                        minDensity);
              const bool surfaceSource =
                  c.getWord("surfaceSource", {"full", "none"}, "full") == "full";
              return std::make_unique<GhostFluid>(distance, minDensity, surfaceSource);
          }}});
    return table.New(sphSchemes, summary);
}

} // namespace isph
