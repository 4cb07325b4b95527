#pragma once
// The energy guard: an unstable scheme shows first as mechanical energy that
// rises (nothing in a free-surface flow can add any).  The reference is the
// run's first start, carried through restarts in the written states: the
// datum of the potential energy, the start's total and the scale growth is
// measured in (the start's potential energy, or its mechanical energy when
// it has none).
#include "core/Types.hpp"

#include <map>
#include <optional>
#include <string>

namespace isph
{

struct ParticleSet;

class EnergyGuard
{
public:
    // `carried`: a written state's field scalars (empty for a fresh start).
    // `where`: the file that sets maxGrowth, for the message.
    EnergyGuard(const ParticleSet& particles, scalar mass, const Vector& g, scalar maxGrowth,
                std::string where, const std::map<std::string, double>& carried);

    // The cause, when the energy rose by more than maxGrowth of the scale
    // (maxGrowth 0: never).
    std::optional<std::string> check(const ParticleSet& particles) const;

    // The reference, for a written state.
    void store(std::map<std::string, double>& fieldScalars) const;

private:
    scalar mass_;
    Vector g_;
    scalar maxGrowth_;
    std::string where_;
    scalar datum_;
    scalar startEnergy_;
    scalar scale_;
    std::string scaleName_;
};

} // namespace isph
