#pragma once
// The pressure the free-surface (Dirichlet) particles are given: the
// freeSurfacePressure family of system/sphSchemes.
//   freeSurfacePressure { type zero; }
//       P = 0 at the particle (the reference paper's);
//   freeSurfacePressure { type hydrostaticOffset; depth 0.5; }
//       P = rho0 max(0, -g.n) (depth dx + h_a) at a fluid surface particle,
//       n its outward normal (-sum_b grad W_ab over the fluid and wall
//       particles, normalised), h_a the height along n of the outermost
//       fluid particle in its column (within dx/2 of the line through a
//       along n): 0 on the top row, dx on a second row that the detector
//       flags.  The normal counts particles, not volumes: weighted by
//       m/rho_b the sparse top row outweighs the rows below a second-row
//       particle and n points down.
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
