#pragma once
// The momentum budget of a box (type momentumBudget):
//   tongue
//   {
//       type    momentumBudget;
//       min     (0 -0.02 0);         // (x y [z]): the box, min below max in
//       max     (4.62 0.3 0);        // every component of the run's dimension
//   }
// After every step, over the fluid particles inside the box at the end of
// the step (the set B'), the sum of each term of the step's velocity change
// (dynamics/MomentumTerms.hpp: gravity, pressure, viscous, turbulence,
// wallShear, wallCollision), in m/s per particle: per unit mass (times the
// particle mass, the header's, for kg m/s); the displacement shifting and the
// wall collision gave them, over dt (m/s: velocity-equivalents, which move
// particles but change no velocity); the region's momentum sum_B' u; and
// the flux.  Particles cross the box's faces, so the terms alone do not
// close: with B the set at the start of the step,
//   sum_B' u(t+dt) - sum_B u(t)
//     = sum_B' (u(t+dt) - u(t))                   the terms
//     + sum_(B' not B) u(t) - sum_(B not B') u(t)  the flux
// the flux being the momentum, at the start of the step, of the particles
// that entered minus that of those that left (the removed ones among them).
// "Closure": the momentum column's change from one row to the next equals
// the sum of the term columns and the flux (to round-off, since the step
// records every term; the displacement columns are not in it).  `removed`:
// particles of B removed from the domain in the step.
//
// Written like the probes, every line flushed, to
// postProcessing/<name>/<startTime>/momentumBudget.dat: a header, then
//   Time count removed momentum_x momentum_y [momentum_z] gravity_x ...
// one row at the start (the state, terms 0) and one after each step.  The
// step records the terms only because the budget asks (needsMomentumTerms).
// Bad input (FatalError with file:line): min not below max in some
// component, a box that does not overlap the domain (system/
// particleSetupDict; a box partly outside it is allowed), an unknown
// keyword; and, at the end of the run, a box that held no fluid particle at
// any step (only the end can tell: a tongue's box is dry at the start).
#include "case/FunctionObject.hpp"

#include <fstream>
#include <string>
#include <unordered_map>
#include <vector>

namespace isph
{

class MomentumBudget final : public FunctionObject
{
public:
    // `dict`: the entry's sub-dictionary; its name (the entry's keyword) names the output folder.
    MomentumBudget(const std::string& name, const Dictionary& dict, const FunctionObjectContext& c);

    void execute(double t, const ParticleSet& particles) override;
    bool needsMomentumTerms() const override { return true; }
    void executeAfterStep(double t, const ParticleSet& particles,
                          const MomentumTerms* terms) override;
    void end() override;

    // The vector columns after Time, count and removed, in file order (each
    // with dim components, _x _y [_z]).
    static const std::vector<std::string>& vectorColumns();

    const std::filesystem::path& file() const { return file_; }

private:
    bool inside(const Vector& r) const;
    void writeRow(double t, std::size_t count, std::size_t removed,
                  const std::vector<Vector>& sums);

    std::string name_;
    std::string where_; // file:line of the entry, for the end's error
    Vector min_;
    Vector max_;
    std::filesystem::path file_;
    std::ofstream out_;
    // The fluid in the box at the last row: id -> u.
    std::unordered_map<label, Vector> previous_;
    double startTime_ = 0;
    double lastTime_ = 0;
    std::size_t steps_ = 0;
    bool everOccupied_ = false;
};

} // namespace isph
