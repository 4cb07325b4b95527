#pragma once
// Dummy particles take the pressure of the wall particle they belong to
// (ParticleSet::wallId, set by particleSetup as the nearest wall particle),
// plus the hydrostatic difference between the two positions:
//   P_dummy = P_wall + rho0 g.(r_dummy - r_wall),
// so that a fluid at rest sees no spurious pressure jump across the wall
// (the wall's Neumann condition dP/dn = rho0 g.n).  Negative results are
// clipped to zero, as a dry wall has P_wall = 0.  A dummy particle also takes
// its wall particle's freeSurface flag (the wall is dry there), so that the
// surface gradient can leave both out (SurfacePressureGradient.hpp); the
// surface detector clears it again at the next step.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace isph
{

struct ParticleSet;
struct SphModel;
class NeighbourList;
class Dictionary;

class WallPressure
{
public:
    // Maps wall ids to indices; call after every reorder of the particles.
    void update(const ParticleSet& particles);
    void extrapolateToDummies(ParticleSet& particles, const SphModel& model) const;

    // Wall particles on the free surface (too few neighbours to pass the
    // density test: the water line, a wall being wetted) are not unknowns of
    // the pressure equation.  P = 0 there would pull the fluid next to them
    // into the wall; instead they take the pressure of their fluid neighbours
    // carried hydrostatically to the wall particle (Adami et al. 2012):
    //   P_w = sum_f (P_f + rho_f g.(r_w - r_f)) W_wf / sum_f W_wf,
    // clipped at zero; a wall particle with no fluid neighbour keeps P = 0.
    void extrapolateToDryWalls(ParticleSet& particles, const NeighbourList& neighbours,
                               const SphModel& model) const;

private:
    std::vector<std::int64_t> indexOfId_;
};

// The wallPressure family of system/sphSchemes: how the wall and dummy
// particles get their pressure after the solve.
//   wallPressure { type wallParticles; }  the reference paper's: wall
//     particles are unknowns of the Poisson equation, dry ones take the
//     extrapolated pressure above, dummy particles their wall particle's.
class WallPressureTreatment
{
public:
    virtual ~WallPressureTreatment() = default;
    virtual void apply(ParticleSet& particles, const NeighbourList& neighbours,
                       const SphModel& model, const WallPressure& walls) const = 0;

    // The treatment sphSchemes.wallPressure names (wallParticles when absent).
    static std::unique_ptr<WallPressureTreatment> New(const Dictionary& sphSchemes,
                                                      std::string* summary = nullptr);
};

} // namespace isph
