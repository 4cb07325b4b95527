#include "dynamics/Turbulence.hpp"

#include "core/FatalError.hpp"
#include "dictionary/Dictionary.hpp"
#include "dictionary/ModelTable.hpp"
#include "dynamics/SphModel.hpp"
#include "neighbourhood/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"

#include <Eigen/Core>

#include <cmath>

namespace isph
{

namespace
{
using Tensor = Eigen::Matrix<scalar, dim, dim>;

class SubParticleScale final : public TurbulenceModel
{
public:
    SubParticleScale(scalar Cs, scalar CI) : Cs_(Cs), CI_(CI) {}

    void addAcceleration(const ParticleSet& p, const NeighbourList& nl, const SphModel& model,
                         std::vector<Vector>& acceleration, std::vector<scalar>& nut) const override
    {
        const std::size_t n = p.size();
        const scalar r2max = model.kernel.radius() * model.kernel.radius();
        const scalar delta = model.spacing;
        std::vector<Tensor> stress(n, Tensor::Zero()); // tau / rho
        nut.assign(n, 0);
#pragma omp parallel for schedule(dynamic, 128)
        for (std::size_t a = 0; a < n; ++a)
        {
            if (!isFluid(p.type[a]))
                continue;
            Tensor grad = Tensor::Zero();
            for (const std::int32_t* it = nl.begin(a); it != nl.end(a); ++it)
            {
                const auto b = static_cast<std::size_t>(*it);
                const Vector rab = p.position[a] - p.position[b];
                const scalar r2 = rab.squaredNorm();
                if (r2 >= r2max || r2 == 0)
                    continue;
                const Vector ub = isFluid(p.type[b]) ? p.velocity[b] : Vector::Zero();
                const Vector gradW = model.kernel.gradW(rab, std::sqrt(r2));
                grad += (model.mass / p.density[b]) * (ub - p.velocity[a]) * gradW.transpose();
            }
            const Tensor S = 0.5 * (grad + grad.transpose());
            const scalar normS = std::sqrt(2 * (S.array() * S.array()).sum());
            const scalar nuT = (Cs_ * delta) * (Cs_ * delta) * normS;
            nut[a] = nuT;
            stress[a] = nuT * (2 * S - (2.0 / 3.0) * S.trace() * Tensor::Identity()) -
                        (2.0 / 3.0) * CI_ * delta * delta * normS * normS * Tensor::Identity();
        }
#pragma omp parallel for schedule(dynamic, 128)
        for (std::size_t a = 0; a < n; ++a)
        {
            if (!isFluid(p.type[a]))
                continue;
            Vector sum = Vector::Zero();
            for (const std::int32_t* it = nl.begin(a); it != nl.end(a); ++it)
            {
                const auto b = static_cast<std::size_t>(*it);
                if (!isFluid(p.type[b]))
                    continue;
                const Vector rab = p.position[a] - p.position[b];
                const scalar r2 = rab.squaredNorm();
                if (r2 >= r2max || r2 == 0)
                    continue;
                const Vector gradW = model.kernel.gradW(rab, std::sqrt(r2));
                sum += model.mass * (stress[a] / p.density[a] + stress[b] / p.density[b]) * gradW;
            }
            acceleration[a] += sum;
        }
    }

private:
    scalar Cs_;
    scalar CI_;
};
} // namespace

std::unique_ptr<TurbulenceModel> readTurbulenceModel(const Dictionary& dict, std::string* summary)
{
    const std::string type = dict.found("simulationType")
                                 ? dict.getWord("simulationType", {"laminar", "LES"})
                                 : "laminar";
    rejectUnknownCoefficients(dict, "turbulenceProperties", {"simulationType", "LES"});
    if (type == "laminar")
    {
        if (summary)
            *summary = "laminar";
        return nullptr;
    }
    if (!dict.found("LES"))
        throw FatalError(dict.location("simulationType") +
                         ": simulationType LES needs a sub-dictionary LES { model SPS; Cs 0.12; "
                         "CI 0.0066; }");
    static const ModelTable<TurbulenceModel> table(
        "LES", "SPS",
        {{"SPS",
          [](const ModelCoefficients& c) -> std::unique_ptr<TurbulenceModel>
          {
              const scalar Cs = c.get<double>("Cs", 0.12);
              c.require(Cs > 0 && Cs <= 0.5, "Cs", "a Smagorinsky constant in (0, 0.5]", Cs);
              const scalar CI = c.get<double>("CI", 0.0066);
              c.require(CI >= 0 && CI <= 0.1, "CI", "a value in [0, 0.1]", CI);
              return std::make_unique<SubParticleScale>(Cs, CI);
          }}},
        "model");
    auto selected = table.select(dict);
    if (summary)
        *summary = "LES " + selected.summary;
    return std::move(selected.model);
}

} // namespace isph
