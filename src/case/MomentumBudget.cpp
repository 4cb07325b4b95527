#include "case/MomentumBudget.hpp"

#include "core/FatalError.hpp"
#include "dictionary/Dictionary.hpp"
#include "dictionary/ModelCoefficients.hpp"
#include "dynamics/MomentumTerms.hpp"
#include "dynamics/SphModel.hpp"
#include "particles/ParticleSet.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>
#include <unordered_set>

namespace isph
{

namespace fs = std::filesystem;

namespace
{
// Digits of a row's time (as the probes'), and of the sums: the closure is
// checked from differences of the momentum column.
constexpr int timeDigits = 12;
constexpr int valueDigits = 15;

// The columns' order in vectorColumns().
enum Column
{
    momentum,
    gravity,
    pressure,
    viscous,
    turbulence,
    wallShear,
    wallCollision,
    flux,
    shifting,
    collisionMove,
    columns
};

const char* const componentNames[] = {"x", "y", "z"};

std::string pointText(const Vector& r)
{
    std::ostringstream s;
    s << "(";
    for (int d = 0; d < dim; ++d)
        s << (d ? " " : "") << r[d];
    s << ")";
    return s.str();
}

Vector readPoint(const Dictionary& dict, const std::string& keyword, const std::string& name)
{
    const Eigen::Vector3d v = dict.get<Eigen::Vector3d>(keyword);
    Vector r;
    for (int d = 0; d < dim; ++d)
        r[d] = v[d];
    if (!r.allFinite())
        throw FatalError(dict.location(keyword) + ": keyword '" + keyword + "' of " + name +
                         ": expected a finite point, found " + pointText(r));
    return r;
}
} // namespace

const std::vector<std::string>& MomentumBudget::vectorColumns()
{
    static const std::vector<std::string> names{
        "momentum",  "gravity",       "pressure", "viscous",  "turbulence",
        "wallShear", "wallCollision", "flux",     "shifting", "collisionMove"};
    return names;
}

MomentumBudget::MomentumBudget(const std::string& name, const Dictionary& dict,
                               const FunctionObjectContext& c)
    : name_(name), startTime_(c.startTime), lastTime_(c.startTime)
{
    const std::string what = "momentumBudget '" + name + "'";
    rejectUnknownCoefficients(dict, "function object momentumBudget", {"min", "max"});
    min_ = readPoint(dict, "min", what);
    max_ = readPoint(dict, "max", what);
    where_ = dict.location("min");
    for (int d = 0; d < dim; ++d)
    {
        if (!(min_[d] < max_[d]))
            throw FatalError(dict.location("max") + ": keyword 'max' of " + what + ": min " +
                             pointText(min_) + " is not below max " + pointText(max_) + " in " +
                             componentNames[d] + ": expected min < max in every component");
    }
    if (c.domain)
    {
        const Vector& lo = c.domain->first;
        const Vector& hi = c.domain->second;
        if ((max_.array() < lo.array()).any() || (min_.array() > hi.array()).any())
            throw FatalError(where_ + ": " + what + ": the box " + pointText(min_) + " - " +
                             pointText(max_) + " lies outside the domain " + pointText(lo) + " - " +
                             pointText(hi) +
                             " (system/particleSetupDict): it can hold no particle");
    }

    const fs::path dir = c.caseDir / "postProcessing" / name_ / c.startTimeName;
    fs::create_directories(dir);
    file_ = dir / "momentumBudget.dat";
    const std::string kept = keptRowsBefore(file_, c.startTime);
    out_.open(file_, std::ios::trunc);
    if (!out_)
        throw FatalError("cannot write " + file_.string());
    if (!kept.empty())
        out_ << kept;
    else
    {
        out_ << "# momentumBudget " << name_ << ": the fluid particles inside the box "
             << pointText(min_) << " - " << pointText(max_) << " at the end of each step\n"
             << "# count: how many; removed: of those inside at the step's start, removed from "
                "the domain in it\n"
             << "# momentum: sum of u over them (m/s; times the particle mass "
             << std::setprecision(10) << c.model.mass << " kg for kg m/s)\n"
             << "# gravity pressure viscous turbulence wallShear wallCollision: sum over them "
                "of the term's share of the step's velocity change (m/s)\n"
             << "# flux: sum of u(t) over the particles that entered minus over those that "
                "left (removed included)\n"
             << "# closure: momentum - momentum of the row before = gravity + pressure + "
                "viscous + turbulence + wallShear + wallCollision + flux\n"
             << "# shifting collisionMove: sum of the displacement that shifting and the wall "
                "collision gave them, over dt (m/s; no velocity change)\n"
             << "#" << std::setw(timeDigits + 7) << "Time" << std::setw(10) << "count"
             << std::setw(10) << "removed";
        for (const std::string& col : vectorColumns())
            for (int d = 0; d < dim; ++d)
                out_ << std::setw(valueDigits + 9) << (col + "_" + componentNames[d]);
        out_ << "\n";
    }
    out_.flush();
}

bool MomentumBudget::inside(const Vector& r) const
{
    return (r.array() >= min_.array()).all() && (r.array() <= max_.array()).all();
}

void MomentumBudget::writeRow(double t, std::size_t count, std::size_t removed,
                              const std::vector<Vector>& sums)
{
    out_ << std::setprecision(timeDigits) << std::setw(timeDigits + 8) << t << std::setw(10)
         << count << std::setw(10) << removed << std::setprecision(valueDigits);
    for (const Vector& v : sums)
        for (int d = 0; d < dim; ++d)
            out_ << std::setw(valueDigits + 9) << v[d];
    out_ << "\n";
    out_.flush();
    lastTime_ = t;
    if (count > 0)
        everOccupied_ = true;
}

void MomentumBudget::execute(double t, const ParticleSet& p)
{
    std::vector<Vector> sums(columns, Vector::Zero());
    previous_.clear();
    for (std::size_t a = 0; a < p.size(); ++a)
    {
        if (!isFluid(p.type[a]) || !inside(p.position[a]))
            continue;
        previous_[p.id[a]] = p.velocity[a];
        sums[momentum] += p.velocity[a];
    }
    writeRow(t, previous_.size(), 0, sums);
}

void MomentumBudget::executeAfterStep(double t, const ParticleSet& p, const MomentumTerms* terms)
{
    if (!terms || terms->startVelocity.size() != p.size())
        throw FatalError("momentumBudget '" + name_ +
                         "': the step did not record its momentum terms (the solver must call "
                         "StepDriver::recordMomentumTerms)");
    const MomentumTerms& m = *terms;
    const scalar invDt = 1 / m.deltaT;
    std::vector<Vector> sums(columns, Vector::Zero());
    std::unordered_map<label, Vector> current;
    current.reserve(previous_.size());
    for (std::size_t a = 0; a < p.size(); ++a)
    {
        if (!isFluid(p.type[a]) || !inside(p.position[a]))
            continue;
        current[p.id[a]] = p.velocity[a];
        sums[momentum] += p.velocity[a];
        sums[gravity] += m.gravity[a];
        sums[pressure] += m.pressure[a];
        sums[viscous] += m.viscous[a];
        sums[turbulence] += m.turbulence[a];
        sums[wallShear] += m.wallShear[a];
        sums[wallCollision] += m.wallCollision[a];
        sums[shifting] += m.shifting[a] * invDt;
        sums[collisionMove] += m.collisionDisplacement[a] * invDt;
        if (previous_.find(p.id[a]) == previous_.end())
            sums[flux] += m.startVelocity[a]; // entered
    }
    const std::unordered_set<label> removedIds(m.removedIds.begin(), m.removedIds.end());
    std::size_t removed = 0;
    for (const auto& [id, u] : previous_)
    {
        if (current.find(id) != current.end())
            continue;
        sums[flux] -= u; // left (or removed)
        if (removedIds.count(id))
            ++removed;
    }
    previous_.swap(current);
    ++steps_;
    writeRow(t, previous_.size(), removed, sums);
}

void MomentumBudget::end()
{
    if (everOccupied_)
        return;
    std::ostringstream s;
    s << where_ << ": momentumBudget '" << name_ << "': the box " << pointText(min_) << " - "
      << pointText(max_) << " held no fluid particle at the start or after any of the " << steps_
      << " steps from time " << startTime_ << " to " << lastTime_ << ": the budget is empty ("
      << file_.string() << "); move the box where the fluid is";
    throw FatalError(s.str());
}

} // namespace isph
