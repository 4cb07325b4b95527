#pragma once
// The right-hand side of the pressure Poisson equation: the pressureSource
// family of system/sphSchemes.  With the equation written as
//   sum_b c_ab (P_a - P_b) = s_a        (PressurePoissonEquation)
// the types are
//   densityInvariant { relaxation 1; nearSurface full; }
//       s_a = relaxation (rho*_a - rho0) / (rho0 dt^2)
//     the reference paper's source (relaxation 1: the whole density error is
//     corrected in one step; below 1 it is corrected over several);
//   velocityDivergence { }
//       s_a = -div(u*)_a / dt
//     the divergence-free source (Cummins & Rudman 1999; Lind et al. 2012):
//     smooth, but density errors are not corrected (see DensityCorrection);
//   mixed { densityWeight 0.05; divergenceWeight 1; nearSurface full;
//           stepAveraging 0; wallVelocity zero; }
//       s_a = densityWeight (rho*_a - rho0) / (rho0 dt^2)
//             - divergenceWeight div(u*)_a / dt,
//       rho_a div(u*)_a = sum_b m (u*_b - u*_a).grad W_ab
//     the velocity divergence keeps the field smooth and the small density
//     term keeps the density from drifting (its 1/dt^2 alone grows stiffer
//     as dt shrinks).  stepAveraging N (default 0: off): the weight is
//     densityWeight dt / dtMean, dtMean an exponential mean of the steps over
//     about N steps, so that the density error relaxes over dtMean /
//     densityWeight whatever the step does from one step to the next.  With
//     the weight per step, a step cut by the write schedule (3-6 %) makes the
//     pressure ring (the dam break's back-wall bed probe, damBreak.sh
//     bedProbe; measured in PressureSource.cpp).  The mean is carried in the
//     written files (pressureSourceMeanStep), so a restart goes on with it.
//     divergenceWeight (default 1; in (0, 1]): 1 - densityWeight blends the
//     two sources, whose density term is then, to first order in dt, the
//     error at the start of the step (rho*_a - dt rho_a div u*_a).  Why it
//     matters: let k be how much more the divergence responds to the
//     pressure (the divergence of the pressure gradient the correction
//     applies) than the equation's Laplacian assumes, for one mode.  With
//     D = dt div u and e the density error of that mode, a step does
//       D' = (1 - k divergenceWeight) D - k densityWeight (e + D),
//       e' = e + (D + D') / 2          (the trapezoidal position update),
//     whose root -1 is at k (densityWeight + divergenceWeight) = 2: beyond
//     it the mode's pressure alternates from step to step and grows, at any
//     step size.  k is near 1 on a regular lattice; in the dam break refined
//     to dx = a/200 the bed's shear layer turns into rows sliding over each
//     other, and there some mode reaches k = 1.9-2: with densityWeight 0.1
//     and 0.05 (divergenceWeight 1) the energy guard stopped the run, 0.02,
//     0 and divergenceWeight 0.9 ran on (PressureSource.cpp).
//     wallVelocity (default zero): a wall particle's own velocity in its
//     divergence.  zero: the wall's, at rest.  tangential: the kernel mean of
//     the fluid's velocity in its support less its part along the wall's
//     normal there (sum_b (r_a - r_b) W_ab over its solid neighbours), so
//     that only the water's approach to the wall counts.
//     tangentialAtContactLine: that on the wall particles with a free-surface
//     particle (fluid, or a dry wall particle) in their support, zero on the
//     others.  Why: a film running up a wall (the downstream wall of
//     tutorials/damBreakImpact) wets one wall particle after another, and
//     the one just wetted, at rest, sees the film's water arriving from one
//     side and none leaving on the other: a compression of order U / dx
//     from the cut support, not the flow (tests/unit/PressureSourceTest.cpp,
//     WallVelocityTangential...).  At H/dx = 80 each wetting gave the new
//     wall particle 2.3-2.8 rho g H and the sensor P4 a jump of up to
//     0.8 rho g H that decayed over 5-7 steps (by hand).  Measured on the
//     impact (docs/pressure.md, docs/impactRefinementContactLine.md, against
//     impactPressure's docs/impactRefinement.md), at H/dx = 160:
//     tangentialAtContactLine takes the second rise from 0.29 / 0.39 / 0.38
//     off at P1 / P3 / P4 to 0.14 / 0.26 / 0.09 and the noise from 0.015 /
//     0.014 / 0.014 to 0.012 / 0.013 / 0.012 rho g H; the plateau stays
//     (0.153 / 0.096 / 0.108 against 0.151 / 0.092 / 0.106).  The arrival at
//     P4 and the lowest sample after the arrival are single samples of the
//     film: 0.258 early and -1.33 rho g H in that run, 0.110 late and -0.57
//     in the same scheme with its divergence summed in another order
//     (bd86e24's runs), where the preset has 0.195 early and -0.79.  What
//     the wall velocity leaves: single-step drops and jumps of the whole
//     film's pressure, each with a wall particle under the thin film
//     changing between wet and dry from one step to the next (by hand at
//     H/dx = 80).  At the tutorial's H/dx = 40 its noise is
//     0.036-0.040 against 0.030 and 0.021 at P4.  tangential everywhere
//     lifts the corner's pressure (plateau 0.211 / 0.139 / 0.167 at 40): the
//     bed's wall particles near the corner then take the stream's velocity
//     into the corner as theirs.  Only with the divergence (mixed).
//   errorCompensating { nearSurface full; }
//       s_a = |dt div(u*)_a| (rho*_a - rho0) / (rho0 dt^2)
//             - (1 + |rho*_a - rho0| / rho0) div(u*)_a / dt
//     the error-compensating source of Khayyer & Gotoh (2011): mixed with a
//     weight that follows the flow, so that the density is corrected while
//     the flow compresses or stretches it and not in still water.  Measured
//     (docs/pressure.md, docs/stillWaterTank.md): the impact's noise 2.4
//     times impactPressure's at P1, the still tank 1.17 % to 2 s.
// nearSurface compressionOnly: a particle with a free-surface (Dirichlet)
// neighbour lets only rho* > rho0 into the density term.  Its kernel is
// truncated, so a density deficit there (about 1% for the second row with
// the cubic spline, h = 1.3 dx, just above beta = 0.99) is missing support,
// not expansion; the full source would pull the top rows together every step.
// When the free-surface detector keeps particles below beta rho0 interior
// (densityAndDivergence), their density error is held at the value it has
// at beta rho0: a gap in a disordered support, not expansion.
#include "core/Types.hpp"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace isph
{

struct ParticleSet;
class NeighbourList;
class Dictionary;
class FreeSurfaceDetector;
struct SphModel;

class PressureSource
{
public:
    virtual ~PressureSource() = default;

    // What a restart needs to go on as the uninterrupted run would
    // (stepAveraging's mean step), as the written file's field data: stored
    // with every state written, restored from the state a run starts from.
    virtual void storeState(std::map<std::string, double>&) const {}
    virtual void restoreState(const std::map<std::string, double>&) const {}

    // s_a for every particle that is an unknown of the equation (not a
    // dummy; not on the free surface unless surfaceUnknowns); other entries
    // are left at 0.  Needs rho* and the free-surface flags of this step.
    // surfaceUnknowns (freeSurfacePressure ghostFluid): the free-surface
    // particles are unknowns too, and their density term counts compression
    // only, whatever nearSurface says: their support reaches into the air,
    // so their deficit is the kernel's truncation, not expansion.
    virtual void compute(const ParticleSet& particles, const NeighbourList& neighbours,
                         const SphModel& model, scalar dt, std::vector<scalar>& source,
                         bool surfaceUnknowns = false) const = 0;

    // The source sphSchemes.pressureSource names (densityInvariant when absent).
    static std::unique_ptr<PressureSource> New(const Dictionary& sphSchemes, const SphModel& model,
                                               const FreeSurfaceDetector& surface,
                                               std::string* summary = nullptr);
};

} // namespace isph
