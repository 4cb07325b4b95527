#pragma once
// The force of the fluid on a set of wall and dummy particles (a wall, or a
// part of one), split as OpenFOAM's forces splits it into a pressure and a
// viscous part.  Both come from the pair terms through which the solver's
// fluid particles feel the walls, with the opposite sign (Newton's third
// law), so that what the walls receive is what the fluid gives up:
//
//  pressure: the symmetric pressure gradient of the projection's correction
//  (dynamics/PressureGradient.hpp, the reference paper's eq. 11) gives fluid
//  particle a, from solid particle s, the force
//      -m^2 (P_a / rho_a^2 + P_s / rho_s^2) grad_a W_as,
//  so the wall receives  F_p = sum_a sum_s m^2 (P_a/rho_a^2 + P_s/rho_s^2) grad_a W_as.
//  Why this and not a pressure integrated over a wall line: the wall's
//  particles are where the SPH pressure acts on the fluid, and this is the
//  force the solver's fluid receives: summed over every solid particle, F_p
//  is exactly the sum over the fluid of m grad(P)/rho from the wall pairs
//  (the fluid-fluid pairs cancel), so a fluid at rest under the symmetric
//  form puts its whole weight on the walls.  On a flat wall, with the wall and
//  dummy layers completing the support, the pair sum of a pressure p(y)
//  linear along and across the wall is, in the continuum, the integral of p
//  over the wall line half a spacing in front of the wall layer (where
//  particleSetup puts the line): the factor 2 of the symmetric form meets
//  the kernel gradient's half-support.  On the lattice it is kappa times
//  that, kappa = -(sum_b y_b dW/dy dx^2) / (sum_b W dx^2)^2 = 0.987 for
//  Wendland C2 with h = 1.5 dx (0.954 for the cubic spline with 1.3 dx;
//  tests/unit/ForcesTest.cpp), and the solver's pressure gradient is
//  steeper by about as much.  (The corrected surface gradient, when the
//  scheme uses it, replaces this form on the free-surface particles, whose
//  P is 0; it is not pairwise, so there the walls' sum and the fluid's
//  balance part: the still tank's bed carries 98% of the water's weight.)
//
//  Where the scheme corrects a fluid particle's gradient (the corrected
//  difference form, K_a^-1 sum_b V_b (P_b - P_a) grad W_ab / rho0), its pairs
//  with the wall take that gradient's part of them,
//      m (m / rho_s) (P_a + P_s) / rho0  L_a grad_a W_as,   L_a = K_a^-1,
//  K_a as the solver forms it (every neighbour but a dry wall at P <= 0).
//  Why: with a support that the wall and dummy particles complete, sum_b
//  V_b grad W_ab vanishes, so the difference form equals the (P_a + P_b)
//  form, which is a sum of pairs; its wall pairs are what the corrected
//  particle receives from the wall.  L_a takes the lattice factor kappa
//  away, as the corrected gradient takes it from the pressure field: the
//  still tank held by the corrected gradient everywhere has the exact
//  hydrostatic field, on which the symmetric pairs read kappa = 0.987 of
//  its force and these 1 / S0 = 0.995, S0 = 1.0051 the lattice's kernel sum
//  (the particle's volume m / rho0 is dx^2 / S0; tests/unit/ForcesTest.cpp;
//  WallForceSamplerTest.cpp checks the pairs against the solver's K_a).  Where the support
//  is cut (next to the surface or a dry wall) the two forms differ by
//  2 P_a L_a sum_b V_b grad W_ab, which has no pairs; it is left out, and
//  the free-surface particles, the one place the support is cut far, have
//  P_a = 0 (or the hydrostatic offset's rho g dx / 2).
//
//  viscous: the laminar term of the prediction
//  (dynamics/ViscousAcceleration.hpp, eq. 14, wall particles at u = 0):
//      F_v = -sum_a sum_s m 4 m nu r_as.grad W_as / ((rho_a + rho_s)(r_as^2 + eta^2)) u_a
//  with a no-slip wall; nothing with a slip wall; with the friction law the
//  bed shear stress m cf |u_t| u_t / (2 dx) of each first-row fluid particle,
//  given to its nearest solid particle within 1.25 dx, as the solver finds
//  it.  The SPS stress of an LES case acts between fluid particles only and
//  gives the walls nothing.
//
// Which particles: each solid particle's force f_s enters the sum as
// A_s f_s, A_s a dim x dim weight: the identity for a particle of the walls
// asked for, zero for the others, and in between for a particle that two
// walls share (the square patch behind a tank's corner, which completes the
// support of both: case/Forces.hpp gives each wall the part of f_s along
// its normal).
//
// In 2D the mass is per unit width (kg/m), so the force is per unit width
// (N/m).  The solid particles are fixed: they are sorted once into a cell
// grid of side 2h, and each sample visits, for every fluid particle, the
// 3^dim cells around it (O(N) a step, no neighbour list of the solver's).
#include "core/LawOfTheWall.hpp"
#include "core/Types.hpp"
#include "kernels/SmoothingKernel.hpp"
#include "neighbourhood/CellGrid.hpp"

#include <cstdint>
#include <vector>

namespace isph
{

struct ParticleSet;

struct WallForce
{
    Vector pressure = Vector::Zero();
    Vector viscous = Vector::Zero();
    Vector total() const { return pressure + viscous; }
};

// The wall's part in the viscous term (dynamics' WallShear, which this
// module does not see).
enum class WallViscousTerm
{
    noSlip,
    slip,
    friction,
    wallFunction
};

// Which fluid particles' pressure gradient the solver corrects with the
// kernel-gradient correction L_a (dynamics/SurfacePressureGradient.hpp):
// none, the free-surface ones, or every one (for the walls' force, whose
// pairs all have a solid particle in the support, the surfaceAndWalls
// choice is every one).
enum class CorrectedGradient
{
    none,
    surfaceParticles,
    all
};

struct WallForceTerms
{
    scalar mass = 0;
    scalar eta2 = 0; // regularisation of 1/r^2 (SphModel::eta2)
    scalar nu = 0;   // kinematic viscosity at the sampled time; 0: no viscous force
    WallViscousTerm wall = WallViscousTerm::noSlip;
    scalar frictionCoefficient = 0; // cf, with WallViscousTerm::friction
    scalar spacing = 0;             // dx, with WallViscousTerm::friction and wallFunction
    LawOfTheWall law{};             // with WallViscousTerm::wallFunction (nu: the fluid's)
    CorrectedGradient corrected = CorrectedGradient::none;
    scalar rho0 = 0; // the reference density, with a corrected gradient
};

using WallForceWeight = Eigen::Matrix<scalar, dim, dim>;

class WallForceSampler
{
public:
    // Every wall and dummy particle of `particles` takes part (the friction
    // law looks for the nearest of them); weight[i] is particle i's A_s
    // (ignored for fluid particles).  Particles are known by id afterwards,
    // so the set may be reordered between samples.
    WallForceSampler(const ParticleSet& particles, const std::vector<WallForceWeight>& weight,
                     const SmoothingKernel& kernel);

    // The weights of `selected` (1: the identity, 0: zero).
    static std::vector<WallForceWeight> weights(const std::vector<std::uint8_t>& selected);

    // How many solid particles have a non-zero weight.
    std::size_t selectedCount() const { return selectedCount_; }

    // The force on the selected particles for the particles' present state
    // (their pressure, density, velocity and the fluid's positions).
    WallForce sample(const ParticleSet& particles, const WallForceTerms& terms) const;

private:
    SmoothingKernel kernel_;
    std::vector<Vector> position_; // the solid particles, by slot
    // By slot: 0 not summed, 1 summed whole, k + 2: shared, weight shared_[k].
    std::vector<std::size_t> share_;
    std::vector<WallForceWeight> shared_;
    // The slot of each solid id (index: the id; -1: not a solid particle),
    // looked up for every solid particle at every sample.
    std::vector<std::int64_t> slotOfId_;
    std::size_t selectedCount_ = 0;
    CellGrid grid_;
    std::vector<std::size_t> order_;     // slots sorted by cell
    std::vector<std::size_t> cellStart_; // first sorted slot of each cell
    // The same grid's cells holding only the slots with a weight, in the same
    // order: without the friction law (which looks for the nearest solid of
    // all) the others add nothing, and most of a tank's solid is not the wall
    // asked for.
    std::vector<std::size_t> selectedOrder_;
    std::vector<std::size_t> selectedCellStart_;
    // By cell: whether a selected slot lies in it or a cell around it; a
    // fluid particle in a cell without one adds nothing (the water's bulk).
    std::vector<std::uint8_t> selectedNear_;
    // By cell: whether a selected slot lies within two cells (the fluid a
    // corrected particle's K_a needs).
    std::vector<std::uint8_t> selectedNear2_;
};

} // namespace isph
