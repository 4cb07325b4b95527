#pragma once
// The pressure the free-surface (Dirichlet) particles are given: the
// freeSurfacePressure family of system/sphSchemes.
//   freeSurfacePressure { type zero; }
//       P = 0 at the particle (the reference paper's);
//   freeSurfacePressure { type hydrostaticOffset; depth 0.5; }
//       P = rho0 max(0, -g.n) depth dx at a fluid surface particle, n its
//       outward normal (-sum_b V_b grad W_ab, normalised).
// Why: the water's surface lies about dx/2 beyond the centres of the
// particles that carry the Dirichlet condition, so P = 0 there puts the whole
// pressure field rho g dx/2 low, and whenever a particle joins or leaves the
// surface set the offset beneath it changes by about rho g dx: the
// step-to-step jump of that size that every source shows.  Giving the
// surface particle the hydrostatic pressure of its depth below the surface
// makes the condition the same wherever the set's boundary falls.  Gravity
// only: the fluid's own acceleration at the surface is left out.
#include "core/Types.hpp"

#include <memory>
#include <string>
#include <vector>

namespace isph
{

struct ParticleSet;
class NeighbourList;
class Dictionary;
struct SphModel;

class FreeSurfacePressure
{
public:
    virtual ~FreeSurfacePressure() = default;
    // The Dirichlet value of every free-surface particle (others 0).
    virtual void compute(const ParticleSet& particles, const NeighbourList& neighbours,
                         const SphModel& model, std::vector<scalar>& value) const = 0;

    // The model sphSchemes.freeSurfacePressure names; null for zero (the default).
    static std::unique_ptr<FreeSurfacePressure> New(const Dictionary& sphSchemes,
                                                    std::string* summary = nullptr);
};

} // namespace isph
