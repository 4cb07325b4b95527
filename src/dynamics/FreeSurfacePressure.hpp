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
//   freeSurfacePressure { type ghostFluid; distance 0.5; minDensityRatio 0.7;
//                         surfaceSource full; }
//       P = 0 at the distance d_a beyond each particle near the surface,
//       not at the particle: the free-surface particles are unknowns of the
//       equation, and each fluid particle that is flagged or has a flagged
//       fluid neighbour gains the ghost-fluid term that
//       pressure/PressurePoissonEquation.hpp (SurfaceCondition) derives,
//       with d_a = distance dx + h_a (h_a as above along the isobar normal,
//       -grad P/|grad P| of the pressure so far: the rows below the top one
//       miss support too); a flagged wall particle gets distance dx.  A
//       flagged particle below minDensityRatio rho0 is spray and keeps
//       P = 0 (the impact of tutorials/damBreakImpact stopped on the energy
//       guard after 871 steps with 0.5, after 498 with none).  Nothing is assumed about the
//       acceleration: the particle's P is what its own equation gives with its source
//       (dynamics/PressureSource.hpp, surfaceUnknowns), and its gradient
//       is completed by the same ghosts (completeGradient).
//       surfaceSource none: the free-surface particles' source is 0, their
//       P only what their neighbours and the ghosts give.
//       Measured (docs/stillWaterTank.md, docs/pressure.md; no preset uses
//       it): it holds the still tank's pressure level (side-wall force
//       0.9988 of rho g H^2 / 2, zero: 0.957) but moves the tank more
//       (max |u| 1.41 % of sqrt(gH) to 2 s, zero: 1.05 %), and the impact's
//       noise is 3-12 times impactPressure's.  With surfaceSource none the
//       impact's plateau (0.140 / 0.087 / 0.095 at P1 / P3 / P4) and noise
//       are about impactPressure's, but the still tank reaches 9.5 %.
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
    // The Dirichlet value of every free-surface particle (others 0), or with
    // ghost() the ghost distance of every particle (0: none) and in `normal`
    // the outward normal its ghosts continue P along.
    virtual void compute(const ParticleSet& particles, const NeighbourList& neighbours,
                         const SphModel& model, std::vector<scalar>& value,
                         std::vector<Vector>& normal) const = 0;

    // True: compute() gives each particle the distance d_a beyond it at which
    // P = 0, the free-surface particles being unknowns (SurfaceCondition);
    // false: Dirichlet values.
    virtual bool ghost() const { return false; }

    // ghost(): the source of the free-surface particles as the model wants
    // it (before the assembly); others: nothing.
    virtual void adjustSource(const ParticleSet&, std::vector<scalar>& /*source*/) const {}

    // ghost(): replaces grad(P)/rho of the free-surface fluid particles
    // (surfacePressureGradient's, on entry) by the difference form over the
    // particle's neighbours completed by the same ghost particles as the
    // equation's (distance, normal: compute()'s), so that the particle's P, which
    // its equation fixed with the ghosts in, acts on it with them (without
    // them a surface particle whose P drops is pushed further out, and the
    // still tank blew up in 0.2 s).  Others: nothing.
    virtual void completeGradient(const ParticleSet&, const NeighbourList&, const SphModel&,
                                  const std::vector<scalar>& /*distance*/,
                                  const std::vector<Vector>& /*normal*/, std::vector<Vector>&) const
    {
    }

    // The model sphSchemes.freeSurfacePressure names; null for zero (the default).
    static std::unique_ptr<FreeSurfacePressure> New(const Dictionary& sphSchemes,
                                                    std::string* summary = nullptr);
};

} // namespace isph
