#include "dynamics/PressureSource.hpp"

#include "dictionary/ModelTable.hpp"
#include "dynamics/DensityCorrection.hpp"
#include "dynamics/FreeSurfaceDetector.hpp"
#include "dynamics/SphModel.hpp"
#include "neighbourhood/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"

#include <algorithm>
#include <cmath>

namespace isph
{

namespace
{

// A wall particle's own velocity in its divergence (PressureSource.hpp).
enum class WallVelocity
{
    zero,
    tangential,
    tangentialAtContactLine
};

// Both types: a weighted density term, with or without the divergence.
class DensityAndVelocitySource final : public PressureSource
{
public:
    DensityAndVelocitySource(scalar densityWeight, bool divergence, bool compressionOnly,
                             const FreeSurfaceDetector& surface, bool errorCompensating = false,
                             scalar stepAveraging = 0, scalar divergenceWeight = 1,
                             WallVelocity wallVelocity = WallVelocity::zero)
        : weight_(densityWeight), divergence_(divergence), compressionOnly_(compressionOnly),
          errorCompensating_(errorCompensating), holdSparseInterior_(surface.keepsSparseInterior()),
          floorError_(surface.densityRatio() - 1), stepAveraging_(stepAveraging),
          divergenceWeight_(divergenceWeight), wallVelocity_(wallVelocity)
    {
    }

    void compute(const ParticleSet& p, const NeighbourList& nl, const SphModel& model, scalar dt,
                 std::vector<scalar>& source, bool surfaceUnknowns) const override
    {
        const std::size_t n = p.size();
        const auto dummy = static_cast<std::uint8_t>(ParticleType::dummy);
        const auto wall = static_cast<std::uint8_t>(ParticleType::wall);
        const scalar r2max = model.kernel.radius() * model.kernel.radius();
        const scalar sourceScale = 1 / (model.rho0 * dt * dt);
        const scalar weight = stepWeight(dt);
        const bool needNeighbours = divergence_ || compressionOnly_;
        source.assign(n, 0);
#pragma omp parallel for schedule(static)
        for (std::size_t a = 0; a < n; ++a)
        {
            if (p.type[a] == dummy || (p.freeSurface[a] && !surfaceUnknowns))
                continue;
            scalar divergence = 0; // rho_a div(u*)_a
            bool touchesSurface = false;
            // sum_b m r_ab F_ab over the non-dummy neighbours: the divergence
            // with a's velocity u instead of u*_a is divergence - (u - u*_a).moment.
            Vector moment = Vector::Zero();
            const bool wallMoment =
                divergence_ && wallVelocity_ != WallVelocity::zero && p.type[a] == wall;
            if (needNeighbours)
            {
                for (const std::int32_t* it = nl.begin(a); it != nl.end(a); ++it)
                {
                    const auto b = static_cast<std::size_t>(*it);
                    if (p.type[b] == dummy)
                        continue;
                    const Vector rab = p.position[a] - p.position[b];
                    const scalar r2 = rab.squaredNorm();
                    if (r2 >= r2max)
                        continue;
                    const scalar r = std::sqrt(r2);
                    if (divergence_ && r > 0)
                    {
                        const Vector ub = isFluid(p.type[b]) ? p.velocity[b] : Vector::Zero();
                        divergence += model.mass * (ub - p.velocity[a]).dot(rab) *
                                      model.kernel.gradientFactor(r);
                        if (wallMoment)
                            moment += (model.mass * model.kernel.gradientFactor(r)) * rab;
                    }
                    if (p.freeSurface[b])
                        touchesSurface = true;
                }
            }
            if (wallMoment &&
                (wallVelocity_ == WallVelocity::tangential ||
                 (wallVelocity_ == WallVelocity::tangentialAtContactLine && touchesSurface)))
                divergence -=
                    (tangentialFluidVelocity(p, nl, model, a) - p.velocity[a]).dot(moment);
            scalar densityError = p.density[a] - model.rho0;
            if (((compressionOnly_ && touchesSurface) || p.freeSurface[a]) && densityError < 0)
                densityError = 0;
            if (holdSparseInterior_)
                densityError = std::max(densityError, floorError_ * model.rho0);
            if (errorCompensating_)
            {
                // Khayyer & Gotoh 2011: each term weighted by the other's
                // size, |dt div u*| on the density error and 1 + |error| on
                // the divergence, so that the density is corrected only
                // while the flow compresses or stretches it.
                const scalar rate = divergence / p.density[a] * dt; // dt div u*
                source[a] = std::abs(rate) * densityError * sourceScale -
                            (1 + std::abs(densityError) / model.rho0) * rate / (dt * dt);
            }
            else
                source[a] =
                    weight * densityError * sourceScale -
                    (divergence_ ? divergenceWeight_ * divergence / (p.density[a] * dt) : 0);
        }
    }

    void storeState(std::map<std::string, double>& data) const override
    {
        if (stepAveraging_ > 0 && meanStep_ > 0)
            data[meanStepKey] = meanStep_;
    }
    void restoreState(const std::map<std::string, double>& data) const override
    {
        const auto it = data.find(meanStepKey);
        if (stepAveraging_ > 0 && it != data.end() && it->second > 0)
            meanStep_ = it->second;
    }

private:
    static constexpr const char* meanStepKey = "pressureSourceMeanStep";

    // The density weight of this step (called once a step).  With
    // stepAveraging N the weight is densityWeight dt / dtMean, dtMean the
    // mean step (an exponential mean over about N steps, started at the
    // first): the density error then relaxes over dtMean / densityWeight
    // however the step changes from one step to the next.  With the weight
    // per step, the relief flow the density term asked for on the last step
    // (a divergence of about weight error / dt_last) comes back in this
    // step's div u* over dt, and a step 4.5 % shorter than the last
    // unbalanced the two: the dam break's back-wall bed probe fell by
    // 0.1-0.16 rho g a on every step the write schedule cut the step by 3-6 %
    // (tutorials/damBreak with impactPressure; damBreak.sh bedProbe).
    scalar stepWeight(scalar dt) const
    {
        if (!(stepAveraging_ > 0))
            return weight_;
        if (!(meanStep_ > 0))
            meanStep_ = dt;
        const scalar w = std::min<scalar>(1, weight_ * dt / meanStep_);
        meanStep_ += (dt - meanStep_) / stepAveraging_;
        return w;
    }

    scalar weight_;
    bool divergence_;
    bool compressionOnly_;
    bool errorCompensating_;
    bool holdSparseInterior_;
    scalar floorError_; // beta - 1
    scalar stepAveraging_;
    // divergenceWeight (PressureSource.hpp says why).  Measured on
    // tutorials/damBreak at spacing 0.005 (80 000 fluid particles) with
    // impactPressure, restarted from its state at t = 0.268 s with each
    // variant, two threads: the back-wall bed probe's largest second
    // difference from step to step (Pa; rho g a = 9810) over 0.285-0.29 s
    // and 0.295-0.30 s, or the time the energy guard stopped the run:
    //   densityWeight 0.1 (the preset's), divergenceWeight 1: 3.9e6, 0.2874 s
    //   the same at maxCo 0.1 / 0.3: stopped at 0.2876 / 0.2886 s
    //   densityWeight 0.05: stopped at 0.2946 s
    //   densityWeight 0.02: 1 956 / 24 472, ran to 0.32 s
    //   velocityDivergence: 1 831 / 20 340, ran to 0.32 s
    //   densityWeight 0.1, divergenceWeight 0.9: 426 / 2 499, ran to 0.32 s
    //   densityWeight 0.1, divergenceWeight 0.8: 114 / 176, ran to 0.32 s
    // Not cured by: no shifting (stopped at 0.2803 s), the symmetric surface
    // gradient (0.2923 s), SPS (0.2870 s), the density error averaged over
    // the kernel (0.2882 s).
    scalar divergenceWeight_;
    // wallVelocity tangential: a wall particle's own velocity in its
    // divergence is the fluid's next to it along the wall (PressureSource.hpp).
    WallVelocity wallVelocity_;
    mutable scalar meanStep_ = 0; // the state of stepWeight

    // The kernel-weighted mean velocity of the fluid in a's support less its
    // part along the wall's normal at a (from the solid particles around a,
    // sum_b (r_a - r_b) W_ab, which points out of the wall); zero with no
    // fluid in the support.
    static Vector tangentialFluidVelocity(const ParticleSet& p, const NeighbourList& nl,
                                          const SphModel& model, std::size_t a)
    {
        const scalar r2max = model.kernel.radius() * model.kernel.radius();
        Vector mean = Vector::Zero(), normal = Vector::Zero();
        scalar weight = 0;
        for (const std::int32_t* it = nl.begin(a); it != nl.end(a); ++it)
        {
            const auto b = static_cast<std::size_t>(*it);
            const Vector rab = p.position[a] - p.position[b];
            const scalar r2 = rab.squaredNorm();
            if (r2 >= r2max || r2 == 0)
                continue;
            const scalar w = model.kernel.W(std::sqrt(r2));
            if (isFluid(p.type[b]))
            {
                mean += w * p.velocity[b];
                weight += w;
            }
            else
                normal += w * rab;
        }
        if (weight <= 0)
            return Vector::Zero();
        mean /= weight;
        const scalar length = normal.norm();
        if (length > 0)
            mean -= mean.dot(normal / length) * (normal / length);
        return mean;
    }
};

bool readCompressionOnly(const ModelCoefficients& c)
{
    return c.getWord("nearSurface", {"full", "compressionOnly"}, "full") == "compressionOnly";
}

using SourceTable = ModelTable<PressureSource, const SphModel&, const FreeSurfaceDetector&>;

std::unique_ptr<PressureSource> densityInvariantSource(const ModelCoefficients& c,
                                                       const FreeSurfaceDetector& s)
{
    const scalar relaxation = c.get<double>("relaxation", 1.0);
    c.require(relaxation > 0 && relaxation <= 1, "relaxation", "a value in (0, 1]", relaxation);
    return std::make_unique<DensityAndVelocitySource>(relaxation, false, readCompressionOnly(c), s);
}

const SourceTable& sourceTable()
{
    static const SourceTable table(
        "pressureSource", "densityInvariant",
        {{"densityInvariant",
          [](const ModelCoefficients& c, const SphModel&, const FreeSurfaceDetector& s)
              -> std::unique_ptr<PressureSource> { return densityInvariantSource(c, s); }},
         {"velocityDivergence",
          [](const ModelCoefficients& c, const SphModel&,
             const FreeSurfaceDetector& s) -> std::unique_ptr<PressureSource>
          { return std::make_unique<DensityAndVelocitySource>(0, true, false, s); }},
         {"errorCompensating",
          [](const ModelCoefficients& c, const SphModel&,
             const FreeSurfaceDetector& s) -> std::unique_ptr<PressureSource> {
              return std::make_unique<DensityAndVelocitySource>(0, true, readCompressionOnly(c), s,
                                                                true);
          }},
         {"mixed",
          [](const ModelCoefficients& c, const SphModel&,
             const FreeSurfaceDetector& s) -> std::unique_ptr<PressureSource>
          {
              const scalar weight = c.get<double>("densityWeight", 0.05);
              c.require(weight >= 0 && weight <= 1, "densityWeight", "a value in [0, 1]", weight);
              const scalar averaging = c.get<double>("stepAveraging", 0.0);
              c.require(averaging == 0 || (averaging >= 1 && averaging <= 1e6), "stepAveraging",
                        "0 (the weight per step) or a number of steps in [1, 1e6]", averaging);
              const scalar divergenceWeight = c.get<double>("divergenceWeight", 1.0);
              c.require(divergenceWeight > 0 && divergenceWeight <= 1, "divergenceWeight",
                        "a value in (0, 1]", divergenceWeight);
              const std::string wallVelocity = c.getWord(
                  "wallVelocity", {"zero", "tangential", "tangentialAtContactLine"}, "zero");
              return std::make_unique<DensityAndVelocitySource>(
                  weight, true, readCompressionOnly(c), s, false, averaging, divergenceWeight,
                  wallVelocity == "zero"         ? WallVelocity::zero
                  : wallVelocity == "tangential" ? WallVelocity::tangential
                                                 : WallVelocity::tangentialAtContactLine);
          }}});
    return table;
}

} // namespace

std::unique_ptr<PressureSource> readDensityCorrection(const Dictionary& sphSchemes,
                                                      const SphModel& model,
                                                      const FreeSurfaceDetector& surface,
                                                      std::string* summary)
{
    static const SourceTable table(
        "densityCorrection", "none",
        {{"none",
          [](const ModelCoefficients&, const SphModel&,
             const FreeSurfaceDetector&) -> std::unique_ptr<PressureSource> { return nullptr; }},
         {"positionProjection",
          [](const ModelCoefficients& c, const SphModel&, const FreeSurfaceDetector& s)
              -> std::unique_ptr<PressureSource> { return densityInvariantSource(c, s); }}});
    return table.New(sphSchemes, summary, model, surface);
}

std::unique_ptr<PressureSource> PressureSource::New(const Dictionary& sphSchemes,
                                                    const SphModel& model,
                                                    const FreeSurfaceDetector& surface,
                                                    std::string* summary)
{
    return sourceTable().New(sphSchemes, summary, model, surface);
}

} // namespace isph
