#pragma once
// How fast the fluid compresses: the largest |D rho/Dt| / rho0 over the fluid,
// from the continuity equation in SPH form,
//   D rho_a/Dt = sum_b m (u_a - u_b) . grad_a W_ab
// (walls and dummies at rest).  The projection removes compression only
// after the predictor has made it, so at an impact (a jet or a falling block
// meeting a wall) the predicted density rho* overshoots rho0 by about
// dt |D rho/Dt| / rho0 in one step, whatever the Courant number allows; the
// time step's density-change limit (controlDict maxDensityChange) keeps
// that overshoot below a fraction.  Only computed when the limit is on.
#include "core/Types.hpp"

namespace isph
{

struct ParticleSet;
class NeighbourList;
struct SphModel;

scalar maxDensityRate(const ParticleSet& particles, const NeighbourList& neighbours,
                      const SphModel& model);

} // namespace isph
