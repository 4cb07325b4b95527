#include "dynamics/ParticleShifting.hpp"

#include "dictionary/ModelTable.hpp"

#include "dynamics/SphModel.hpp"
#include "neighbourhood/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"

#include <algorithm>
#include <cmath>

namespace isph
{

scalar shiftParticles(ParticleSet& p, const NeighbourList& nl, const SphModel& model,
                      const ShiftingSettings& s, std::vector<Vector>& shift)
{
    const std::size_t n = p.size();
    const scalar r2max = model.kernel.radius() * model.kernel.radius();
    const scalar D = s.coefficient * model.kernel.h() * model.kernel.h();
    const scalar cap = s.maxShift * model.spacing;
    shift.assign(n, Vector::Zero());
    // m / rho once a particle, not once a pair (a division each).
    std::vector<scalar> volume(n);
#pragma omp parallel for schedule(static)
    for (std::size_t a = 0; a < n; ++a)
        volume[a] = model.mass / p.density[a];
    scalar largest = 0;
#pragma omp parallel for schedule(dynamic, 128) reduction(max : largest)
    for (std::size_t a = 0; a < n; ++a)
    {
        if (!isFluid(p.type[a]))
            continue;
        Vector gradC = Vector::Zero();
        bool nearSurface = p.freeSurface[a] != 0;
        for (const std::int32_t* it = nl.begin(a); it != nl.end(a); ++it)
        {
            const auto b = static_cast<std::size_t>(*it);
            const Vector rab = p.position[a] - p.position[b];
            const scalar r2 = rab.squaredNorm();
            if (r2 == 0)
                continue;
            // No branch on 'inside the support?' (the list holds a skin, a
            // random 30 % of its pairs outside): those pairs add the kernel's
            // exact zero, and only a pair inside marks a surface neighbour.
            const scalar r = std::sqrt(r2);
            gradC += (volume[b] * model.kernel.gradientFactor(r)) * rab;
            nearSurface |= (r2 < r2max) & isFluid(p.type[b]) & (p.freeSurface[b] != 0);
        }
        Vector dr = -D * gradC;
        if (nearSurface)
        {
            const scalar g = gradC.norm();
            if (g > 0)
            {
                const Vector normal = gradC / g;
                dr -= normal * normal.dot(dr);
            }
        }
        const scalar len = dr.norm();
        if (len > cap)
            dr *= cap / len;
        shift[a] = dr;
        largest = std::max(largest, std::min(len, cap));
    }
#pragma omp parallel for schedule(static)
    for (std::size_t a = 0; a < n; ++a)
        p.position[a] += shift[a];
    return largest / model.spacing;
}

namespace
{
class NoShifting final : public ParticleShifting
{
public:
    scalar shift(ParticleSet&, const NeighbourList&, const SphModel&,
                 std::vector<Vector>&) const override
    {
        return 0;
    }
};

class FickianShifting final : public ParticleShifting
{
public:
    explicit FickianShifting(const ShiftingSettings& s) : settings_(s) {}
    scalar shift(ParticleSet& p, const NeighbourList& nl, const SphModel& model,
                 std::vector<Vector>& work) const override
    {
        return shiftParticles(p, nl, model, settings_, work);
    }

private:
    ShiftingSettings settings_;
};
} // namespace

std::unique_ptr<ParticleShifting> ParticleShifting::New(const Dictionary& sphSchemes,
                                                        std::string* summary)
{
    static const ModelTable<ParticleShifting> table(
        "shifting", "none",
        {{"none",
          [](const ModelCoefficients&) -> std::unique_ptr<ParticleShifting>
          { return std::make_unique<NoShifting>(); }},
         {"fickian",
          [](const ModelCoefficients& c) -> std::unique_ptr<ParticleShifting>
          {
              ShiftingSettings s;
              s.coefficient = c.get<double>("coefficient", s.coefficient);
              c.require(s.coefficient > 0 && s.coefficient < 1, "coefficient",
                        "a value in (0, 1) (about 0.01-0.1)", s.coefficient);
              s.maxShift = c.get<double>("maxShift", s.maxShift);
              c.require(s.maxShift > 0 && s.maxShift <= 1, "maxShift",
                        "a value in (0, 1] (units of dx)", s.maxShift);
              return std::make_unique<FickianShifting>(s);
          }}});
    return table.New(sphSchemes, summary);
}

} // namespace isph
