#pragma once
// Function objects, as OpenFOAM's: what system/controlDict's
//   functions
//   {
//       wallProbes { type probes; fields (p); probeLocations ((1.61 0.003 0)); }
//       tongue     { type momentumBudget; min (0 -0.02 0); max (4.62 0.3 0); }
//   }
// asks to be done at the start and after every time step, each entry a
// model chosen by `type` (an unknown type lists the valid ones).  They see
// the particles, never change them, and write under postProcessing/<name>/.
// The types: probes (case/Probes.hpp), forces (case/Forces.hpp).
#include "core/Types.hpp"
#include "dynamics/Viscosity.hpp"
#include "dynamics/ViscousAcceleration.hpp"
#include "postProcessing/WallForces.hpp"

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace isph
{

struct ParticleSet;
struct SphModel;
struct MomentumTerms;
class Dictionary;

// What a function object is built with.
struct FunctionObjectContext
{
    std::filesystem::path caseDir;
    const SphModel& model;
    const ParticleSet& startParticles;
    double startTime;
    std::string startTimeName; // postProcessing/<name>/<startTimeName>/
    // The box the particles may occupy (particleSetupDict's domain), if any.
    std::optional<std::pair<Vector, Vector>> domain;
    // The wall a point lies behind (on its solid side), with where it is
    // defined, or "" when the point is on the fluid side of every wall.
    std::function<std::string(const Vector&)> wallBehind;
    // The viscous term as the solver has it (forces' viscous part): nu(t)
    // and the walls' part in it (sphSchemes wallShear).
    Viscosity viscosity{};
    WallShearModel wallShear{};
    // The fluid particles whose pressure gradient the scheme corrects
    // (sphSchemes surfacePressureGradient): forces' pairs follow it.
    CorrectedGradient correctedGradient = CorrectedGradient::none;
};

class FunctionObject
{
public:
    virtual ~FunctionObject() = default;
    // At the start time (and after each step, unless executeAfterStep is overridden).
    virtual void execute(double t, const ParticleSet& particles) = 0;

    // Whether it needs each step's momentum terms: the step records them
    // only when a function object asks (dynamics/MomentumTerms.hpp).
    virtual bool needsMomentumTerms() const { return false; }

    // After each step, with the step's terms when needsMomentumTerms() (null
    // otherwise); by default execute(t, particles).
    virtual void executeAfterStep(double t, const ParticleSet& particles, const MomentumTerms*)
    {
        execute(t, particles);
    }

    // Once, when the run has reached its end time (not after a failure).
    virtual void end() {}
};

// The wall a point lies more than a quarter spacing behind (on its solid
// side, or inside a block) by the walls of the case's
// system/particleSetupDict, as "wall 'tank' (system/particleSetupDict:91)";
// an empty function when the case has no such file.
std::function<std::string(const Vector&)> wallBehindTest(const std::filesystem::path& caseDir);

// The lines of an existing output file up to (not including) the first row
// at or after startTime, header included: a run started again from a time
// replaces the rows from it on.  "" when the file does not exist.
std::string keptRowsBefore(const std::filesystem::path& file, double startTime);

// The function objects of `controlDict` (none when it has no `functions`).
std::vector<std::unique_ptr<FunctionObject>> readFunctionObjects(const Dictionary& controlDict,
                                                                 const FunctionObjectContext& c);

} // namespace isph
