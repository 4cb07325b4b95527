#pragma once
// Fickian particle shifting (Xu et al. 2009; Lind et al. 2012): after each
// step every fluid particle moves a little down the gradient of the particle
// concentration C = sum_b V_b W_ab,
//   dr_a = -D grad C_a,   D = A h^2  (A the coefficient, about 0.01-0.1),
// which keeps the particles evenly spread where the projection alone lets
// them cluster along streamlines and pressure noise grow.  At the free
// surface (a surface particle or a neighbour of one) only the component
// tangential to the surface is kept, n = grad C / |grad C|, so that the
// surface is not smeared outwards.  Each shift is capped at maxShift dx.
// The shifting family of system/sphSchemes:
//   shifting { type none; }
//   shifting { type fickian; coefficient 0.05; maxShift 0.2; }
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

struct ShiftingSettings
{
    scalar coefficient = 0.05; // A
    scalar maxShift = 0.2;     // cap, in units of dx
};

// Returns the largest shift applied, in units of dx.
scalar shiftParticles(ParticleSet& particles, const NeighbourList& neighbours,
                      const SphModel& model, const ShiftingSettings& settings,
                      std::vector<Vector>& work);

class ParticleShifting
{
public:
    virtual ~ParticleShifting() = default;
    // Shifts the fluid particles (work is scratch space); returns the
    // largest shift in units of dx.
    virtual scalar shift(ParticleSet& particles, const NeighbourList& neighbours,
                         const SphModel& model, std::vector<Vector>& work) const = 0;

    // The shifting sphSchemes.shifting names (none when absent).
    static std::unique_ptr<ParticleShifting> New(const Dictionary& sphSchemes,
                                                 std::string* summary = nullptr);
};

} // namespace isph
