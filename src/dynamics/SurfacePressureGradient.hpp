#pragma once
// The surfacePressureGradient family of system/sphSchemes:
//   surfacePressureGradient { type symmetric; }   the reference paper's
//     symmetric form on every particle (PressureGradient);
//   surfacePressureGradient { type corrected; particles surface; }   the
//     form below on the free-surface particles (particles all: on every
//     fluid particle, the gradient correction everywhere that issue #23
//     lists; the difference form then has no P_a + P_b repulsion anywhere).
//     Measured: it holds the still tank (docs/stillWaterTank.md: RMS speed
//     0.09 % of sqrt(gH), the rows sliding at most 0.4 mm by 2 s against
//     9 mm, the largest speed 0.57 % at t = 0.01 s, the start), but the
//     impact's noise is 8 times impactPressure's at P1 (docs/pressure.md):
//     in a violent flow the particles lose their order without the
//     repulsion.  particles surfaceAndWalls: on the free-surface particles
//     and on every fluid particle with a wall or dummy particle in its
//     support.  Next to a fixed wall the symmetric form's P_a term sums the
//     kernel gradient over wall particles the fluid has slid past, which is
//     not normal to the wall.  In the 3D slab of damBreakSlab.sh (free-slip
//     side walls; its layers output) the layer next to each side wall ran
//     3.6 % slower than the middle at t = 0.1 s with the symmetric form and
//     as fast with this (by hand), but at t = 0.7 s it is 8 % slower
//     either way (the wall collision, WallCollision.hpp), and the 2D
//     back-wall probe's roughness more than doubles (SLAB_SCHEMES of the
//     script, by hand).  On the 2D impact it costs noise (docs/pressure.md).
//     No preset uses it.
//
// grad(P)/rho for the free-surface (Dirichlet, P = 0) fluid particles with the
// kernel-gradient-corrected difference form
//
//   grad P_a / rho0 = L_a sum_b V_b (P_b - P_a) grad W_ab / rho0,
//   L_a = ( sum_b V_b grad W_ab (r_b - r_a)^T )^-1      (Bonet & Lok),
//
// which is exact for a linear pressure however the support is truncated.
//
// Why: a surface particle sees pressure only from below.  The symmetric form
// (PressureGradient) then returns about half of the hydrostatic gradient, so
// the surface layer falls at ~g/2 onto the second layer, the PPE pushes it
// back, and the kick seeds the noise that grows into the contact-line
// blow-up of the still tank.  Interior particles keep the symmetric form,
// whose P_a + P_b repulsion keeps the particle lattice regular.
//
// Dry wall particles (flagged freeSurface) and the dummy particles behind
// them (flagged with their wall particle by WallPressure::extrapolateToDummies)
// are left out of the sum where their pressure is zero: above the water line
// that zero (no fluid neighbour, or the extrapolation clipped at 0) is no
// sample of the water's pressure, and a plane fitted through it is too flat.
// With them in, the top particle at each side wall of the still tank slid
// down and away from the wall at 4% of sqrt(gH) in the first 0.1 s; without
// them it stays below 0.5%.  A dry wall being wetted (an impact) has a
// positive extrapolated pressure and stays in: leaving out every dry wall
// particle let the free drop of the stress suite compress by 17% instead of
// 14% (docs/stability.md).
#include "core/Types.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace isph
{

struct ParticleSet;
class NeighbourList;
class Dictionary;
struct SphModel;

// The sums of the difference form at a over its neighbours within the
// support: sum = sum_b V_b (P_b - P_a) grad W_ab and the moment
// K = sum_b V_b grad W_ab (r_b - r_a)^T (K^-1 sum is the corrected gradient),
// dry walls at P <= 0 left out (no sample of the water's pressure).
struct DifferenceSums
{
    Vector sum = Vector::Zero();
    Eigen::Matrix<scalar, dim, dim> K = Eigen::Matrix<scalar, dim, dim>::Zero();
};
DifferenceSums differenceSums(const ParticleSet& particles, const NeighbourList& neighbours,
                              const SphModel& model, std::size_t a);

// Which fluid particles take the corrected form: those flagged freeSurface;
// those and every one with a wall or dummy particle within its support; all.
enum class CorrectedParticles
{
    surface,
    surfaceAndWalls,
    all
};

// Overwrites gradPOverRho[a] of the fluid particles `which` selects; the
// other entries are left as they are.  A particle whose support is too
// sparse for L_a (a lone splash) keeps the uncorrected difference form.
void correctSurfacePressureGradient(const ParticleSet& particles, const NeighbourList& neighbours,
                                    const SphModel& model, std::vector<Vector>& gradPOverRho,
                                    CorrectedParticles which = CorrectedParticles::surface);

class SurfacePressureGradient
{
public:
    virtual ~SurfacePressureGradient() = default;
    // Replaces gradPOverRho (the symmetric form, on entry) where the model
    // treats the surface otherwise.
    virtual void apply(const ParticleSet& particles, const NeighbourList& neighbours,
                       const SphModel& model, std::vector<Vector>& gradPOverRho) const = 0;

    // Which fluid particles it gives the corrected form (none: symmetric).
    virtual std::optional<CorrectedParticles> corrected() const { return std::nullopt; }

    // The treatment sphSchemes.surfacePressureGradient names (symmetric when absent).
    static std::unique_ptr<SurfacePressureGradient> New(const Dictionary& sphSchemes,
                                                        std::string* summary = nullptr);
};

} // namespace isph
