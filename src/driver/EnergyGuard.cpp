#include "driver/EnergyGuard.hpp"

#include "dynamics/MechanicalEnergy.hpp"

#include <sstream>

namespace isph
{

namespace
{
scalar carriedOr(const std::map<std::string, double>& carried, const char* key, scalar fresh)
{
    const auto it = carried.find(key);
    return it != carried.end() ? it->second : fresh;
}
} // namespace

EnergyGuard::EnergyGuard(const ParticleSet& particles, scalar mass, const Vector& g,
                         scalar maxGrowth, std::string where,
                         const std::map<std::string, double>& carried)
    : mass_(mass), g_(g), maxGrowth_(maxGrowth), where_(std::move(where))
{
    datum_ = carriedOr(carried, "energyDatum", lowestFluidHeight(particles, g));
    const MechanicalEnergy here = mechanicalEnergy(particles, mass, g, datum_);
    startEnergy_ = carriedOr(carried, "startEnergy", here.total());
    scale_ = carriedOr(carried, "energyScale", here.potential > 0 ? here.potential : here.total());
    scaleName_ = here.potential > 0 ? "potential" : "mechanical";
}

std::optional<std::string> EnergyGuard::check(const ParticleSet& particles) const
{
    if (!(maxGrowth_ > 0 && scale_ > 0))
        return std::nullopt;
    const scalar growth =
        (mechanicalEnergy(particles, mass_, g_, datum_).total() - startEnergy_) / scale_;
    if (!(growth > maxGrowth_))
        return std::nullopt;
    std::ostringstream cause;
    cause << "the mechanical energy rose by " << growth << " of the start's " << scaleName_
          << " energy (maxEnergyGrowth " << maxGrowth_ << " in " << where_ << ")";
    return cause.str();
}

void EnergyGuard::store(std::map<std::string, double>& fieldScalars) const
{
    fieldScalars["energyDatum"] = datum_;
    fieldScalars["startEnergy"] = startEnergy_;
    fieldScalars["energyScale"] = scale_;
}

} // namespace isph
