#pragma once
// The pressure Poisson equation of the projection (the reference paper's
// eq. 9 with the Laplacian of its eq. 13):
//   sum_b c_ab (P_a - P_b) = s_a,
//   c_ab = -8 m / (rho_a + rho_b)^2 * r_ab.grad W_ab / (r_ab^2 + eta^2)  (> 0),
// i.e. minus the paper's equation, so that the matrix is symmetric positive
// definite; the source s_a (the paper's (rho*_a - rho0) / (rho0 dt^2), or
// another) is the caller's (dynamics/PressureSource).  Unknowns: fluid and wall particles not on
// the free surface. Free-surface neighbours enter with P = 0 (Dirichlet).  Dummy particles are left
// out of the Laplacian: their pressure is slaved to their wall particle after the solve, so leaving
// them out keeps the matrix symmetric (a dummy term would couple row a to the wall particle's
// column without the transposed entry) and makes the wall layer's equation a zero-flux one through
// the dummy side.
#include "kernels/SmoothingKernel.hpp"
#include "pressure/PressureSolver.hpp"

#include <cstdint>
#include <vector>

namespace isph
{

struct ParticleSet;
class NeighbourList;

// What the Laplacian's coefficients c_ab need.
struct LaplacianCoefficients
{
    SmoothingKernel kernel;
    scalar mass; // particle mass
    scalar eta2; // regularisation of 1/r^2
};

// The free-surface condition (dynamics/FreeSurfacePressure names it).
//  - ghostDistance null: the free-surface particles carry a Dirichlet value,
//    `value` (0 when null).  It enters the right-hand side of the rows that
//    see the particle, and distribute() gives it to the particle.
//  - ghostDistance non-null: P = 0 lies at the distance d = ghostDistance[a]
//    beyond each free-surface particle a, not at it (a ghost-fluid condition, as
//    Gibou et al. 2002 put a Dirichlet value between grid nodes).  The
//    free-surface particles are unknowns.  The support a particle misses in
//    the air is filled, in thought, with particles whose P continues the
//    particle's own linearly to 0 at d along the outward normal n:
//    P_g = P_a (1 - n.(r_g - r_a) / d).  Their terms sum to
//    P_a n.sum_g c_ag (r_g - r_a) / d, and on a full support
//    sum_b c_ab (r_b - r_a) is about 0, so the missing sum is the present
//    one's negative, D = sum_b c_ab r_ab over every neighbour the particle
//    has, dummies included (the solid is not a gap); n is taken along D and
//    the row gains the diagonal |D| / d.  (n from the pressure's gradient,
//    max(0, n.D) / d, held the still tank worse: max |u| 5.8 % of sqrt(gH)
//    by 2 s against 1.4 %; tests/studies/stillWaterTank's setup.)  Only a
//    diagonal, so A stays symmetric; a particle with a full support gains
//    little (a flag set by a gap in the interior costs little), a splash's
//    lone particle gains much (it goes to P = 0), and on a hydrostatic
//    lattice the top row's P is rho g d.  A free-surface particle with
//    ghostDistance[a] = 0 keeps P = 0 at the particle (Dirichlet, as with
//    the first form).
struct SurfaceCondition
{
    const std::vector<scalar>* value = nullptr;
    const std::vector<scalar>* ghostDistance = nullptr;
};

class PressurePoissonEquation
{
public:
    // Assembles A and b directly in compressed rows (a count pass, then a
    // fill pass; columns come out sorted because neighbour lists are built
    // from cell-sorted particles).  The initial guess is the particles'
    // current pressure (the previous step's solution).  sourceOf[a] is s_a
    // of particle a (read for the unknowns only).
    // surface: how the free-surface particles enter (SurfaceCondition).
    void assemble(const ParticleSet& particles, const NeighbourList& neighbours,
                  const LaplacianCoefficients& laplacian, const std::vector<scalar>& sourceOf,
                  const SurfaceCondition& surface = {});

    // A second right-hand side on the same matrix (the same particles and
    // free surface): b from sourceOf, rows pinned or isolated in assemble()
    // kept at 0, the initial guess 0.
    void setSource(const std::vector<scalar>& sourceOf);

    std::size_t unknowns() const { return particleOf_.size(); }
    // The particle of unknown k.
    std::size_t particleOf(std::size_t k) const { return particleOf_[k]; }
    const SparseMatrix& matrix() const { return A_; }
    const ScalarField& source() const { return b_; }
    ScalarField& solution() { return x_; }

    // Writes the solution into the unknowns' pressure; P = 0 on the free
    // surface and on the particles of floating groups (below).
    void distribute(ParticleSet& particles) const;

    // Unknowns pinned to P = 0 in the last assembly because their connected
    // group touches no free-surface particle (see pinFloatingGroups).
    std::size_t pinnedUnknowns() const { return pinned_; }

private:
    // A group of unknowns coupled to no Dirichlet particle (a compressed
    // droplet splashed off the flow, every particle of it above beta rho0)
    // makes the matrix singular.  Such a group floats in air: its pressure
    // is atmospheric, so its rows become P = 0.
    void pinFloatingGroups(const std::vector<std::uint8_t>& touchesSurface);

    std::size_t pinned_ = 0;
    std::vector<std::uint8_t> isPinned_;
    std::vector<std::uint8_t> reached_;   // the search's flags (kept: no allocation a step)
    std::vector<std::uint8_t> isolated_;  // rows of particles coupled to nothing
    std::vector<scalar> surfaceValue_;    // Dirichlet values (empty: all 0)
    std::vector<std::int32_t> unknownOf_; // particle -> unknown, -1 if none
    std::vector<std::size_t> particleOf_; // unknown -> particle
    SparseMatrix A_;
    ScalarField b_;
    ScalarField x_;
};

} // namespace isph
