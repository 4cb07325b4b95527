#pragma once
// The solver's own dictionaries, read into the structures the physics uses:
//   constant/physicalProperties  rho, nu (a constant, or "nu table ((t nu) ...)")
//   constant/g                   value (gx gy gz)
//   constant/turbulenceProperties simulationType laminar|LES (optional: laminar)
//   system/sphSchemes            the scheme: one model per family (dynamics/SphSchemes.hpp)
//   system/sphSolution           p { solver; preconditioner; tolerance; relTol; maxIter; }
//   system/particleSetupDict     domain { min; max; }: particles leaving it are removed
#include "dynamics/SphModel.hpp"
#include "dynamics/SphSchemes.hpp"
#include "dynamics/Turbulence.hpp"
#include "dynamics/Viscosity.hpp"
#include "kernels/KernelModel.hpp"
#include "particles/DomainBounds.hpp"
#include "pressure/PressureSolver.hpp"

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

namespace isph
{

struct SolverSettings
{
    SphModel model;
    KernelModel kernel;
    SphSchemes schemes;
    Viscosity viscosity;
    std::unique_ptr<TurbulenceModel> turbulence; // null: laminar
    std::string turbulenceSummary = "laminar";
    PressureSolverControls pressureSolver;
    std::optional<DomainBounds> domain;
};

// Reads every dictionary above for a case whose particles have `spacing`.
// Unknown keywords are warned about on `warnings` (in the scheme's models
// they are errors).
SolverSettings readSolverSettings(const std::filesystem::path& caseDir, scalar spacing,
                                  std::ostream& warnings);

// The kernel of system/sphSchemes (particleSetup and the utilities need its
// smoothing length before any particle exists).
KernelModel readKernelModel(const std::filesystem::path& caseDir);

} // namespace isph
