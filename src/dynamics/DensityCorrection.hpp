#pragma once
// The densityCorrection family of system/sphSchemes: a second projection,
// of the positions only, that restores the reference density without
// entering the pressure that drives the velocity (after Hu & Adams 2007's
// two projections; Asai et al. 2012 mix the same two errors in one source).
//   densityCorrection { type none; }
//   densityCorrection { type positionProjection; relaxation 1; nearSurface compressionOnly; }
// With positionProjection, after the velocity's pressure P is solved, the
// same matrix is solved again with the density-invariant source,
//   sum_b c_ab (Q_a - Q_b) = relaxation (rho*_a - rho0) / (rho0 dt^2),
// and the positions of the correction step are moved by
//   dr_a = -dt^2 grad(Q)_a / rho_a
// (the symmetric gradient, and the surface treatment of
// surfacePressureGradient); the velocities and the written pressure are the
// velocity projection's.  Why: a velocity-divergence source gives a smooth
// pressure but lets density errors (compression at an impact) accumulate;
// the density-invariant source corrects them but its 1/dt^2 turns each one
// into a pressure kick.  Split, the pressure keeps the first's smoothness
// and the positions the second's density.  Costs a second solve per step.
#include "dynamics/PressureSource.hpp"

#include <memory>
#include <string>

namespace isph
{

class Dictionary;
class FreeSurfaceDetector;
struct SphModel;

// The correction's source (a densityInvariant source), or null for none.
std::unique_ptr<PressureSource> readDensityCorrection(const Dictionary& sphSchemes,
                                                      const SphModel& model,
                                                      const FreeSurfaceDetector& surface,
                                                      std::string* summary = nullptr);

} // namespace isph
