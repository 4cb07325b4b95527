#pragma once
// nu lap(u) of the reference paper (its eq. 14, Morris-type): for fluid a,
//   sum_b 4 m (mu_a + mu_b) r_ab.grad W_ab / ((rho_a + rho_b)^2 (r_ab^2 + eta^2)) u_ab
// with mu = rho nu.  Wall and dummy particles carry u = 0, which makes the
// walls no-slip; with WallShear::slip (sphSchemes `wallShear { type slip; }`)
// they are left out of the sum, so the wall exerts no shear.  Why a choice: a run-up tongue on a beach is a few particles thick, and a no-slip
// bed with the reference paper's nu = 1e-4 m^2/s (100 times water's) acts
// on all of it.  Only called when nu > 0: an inviscid case does no sweep.
#include "core/Types.hpp"

#include <string>
#include <vector>

namespace isph
{

struct ParticleSet;
class NeighbourList;
class Dictionary;
struct SphModel;

// The wallShear family of system/sphSchemes: wallShear { type noSlip; } or
// { type slip; }.
enum class WallShear
{
    noSlip,
    slip
};

// The treatment sphSchemes.wallShear names (noSlip when absent).
WallShear readWallShear(const Dictionary& sphSchemes, std::string* summary = nullptr);

void addViscousAcceleration(const ParticleSet& particles, const NeighbourList& neighbours,
                            const SphModel& model, scalar nu, std::vector<Vector>& acceleration,
                            WallShear wallShear = WallShear::noSlip);

} // namespace isph
