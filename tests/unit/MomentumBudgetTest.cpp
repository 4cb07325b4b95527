// The momentum budget (case/MomentumBudget, dynamics/MomentumTerms): the
// step's terms recorded per particle add up to each particle's velocity
// change; recording them changes nothing in the step; a free-falling block
// feels gravity alone in sum (its internal forces cancel pairwise) and a box
// it falls through closes with the flux; the file's layout; and the bad
// input (min not below max, a box off the domain, a box empty at every step).
#include "case/MomentumBudget.hpp"
#include "TestDirectory.hpp"
#include "TestModel.hpp"
#include "case/FunctionObject.hpp"
#include "case/RunControl.hpp"
#include "case/SolverSettings.hpp"
#include "core/FatalError.hpp"
#include "dictionary/Dictionary.hpp"
#include "driver/StepDriver.hpp"
#include "dynamics/MomentumTerms.hpp"
#include "particles/ParticleSet.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace isph;

namespace
{
Dictionary controlDict(const std::string& functions)
{
    return Dictionary::readString("FoamFile { object controlDict; }\n" + functions,
                                  "system/controlDict");
}

std::string errorOf(const std::string& functions, const FunctionObjectContext& c)
{
    try
    {
        readFunctionObjects(controlDict(functions), c);
    }
    catch (const FatalError& e)
    {
        return e.what();
    }
    return "";
}

// A free case in `dir`: water, nu (0: inviscid), gravity -9.81 in y, a fixed
// dt of 1e-3 s, the reference paper's scheme, optionally the SPS model; the
// domain's floor at y = floorY (fluid below it is removed).
void writeCase(const isph::test::TestDirectory& dir, double nu, bool sps, double floorY)
{
    const std::string header = "FoamFile { version 2.0; format ascii; class dictionary; }\n";
    dir.write("system/controlDict", header +
                                        "application isphFoam; startFrom startTime; startTime 0;\n"
                                        "stopAt endTime; endTime 1; deltaT 1e-3;\n"
                                        "writeControl timeStep; writeInterval 1000;\n"
                                        "adjustTimeStep no; maxCo 0.5;\n");
    dir.write("system/sphSchemes", header + "#includeEtc \"caseDicts/sphSchemes/shaoGotoh2005\"\n");
    dir.write("system/sphSolution",
              header + "p { solver PCG; preconditioner DIC; tolerance 1e-10; relTol 0; "
                       "maxIter 2000; }\n");
    std::ostringstream props;
    props << header << "rho [1 -3 0 0 0 0 0] 1000;\nnu [0 2 -1 0 0 0 0] " << nu << ";\n";
    dir.write("constant/physicalProperties", props.str());
    dir.write("constant/g", header + "value (0 -9.81 0);\n");
    std::ostringstream setup;
    setup << header << "domain { min (-1 " << floorY << " -1); max (2 2 2); }\n";
    dir.write("system/particleSetupDict", setup.str());
    if (sps)
        dir.write("constant/turbulenceProperties",
                  header + "simulationType LES; LES { model SPS; Cs 0.12; CI 0.0066; }\n");
}

// A block of n^dim fluid particles moving at u, spacing dx, its lower corner
// at `corner`, the lattice density.  Jittered (deterministically) by up to
// jitter dx so that the pressure and the viscous and SPS stresses are not
// zero.
ParticleSet fluidBlock(int n, scalar dx, const Vector& corner, scalar rho0, scalar jitter,
                       const Vector& u = Vector::Zero())
{
    ParticleSet p;
    p.spacing = dx;
    const int count = static_cast<int>(std::pow(n, dim));
    for (int k = 0; k < count; ++k)
    {
        Vector r = corner;
        int rest = k;
        for (int d = 0; d < dim; ++d)
        {
            const int i = rest % n;
            rest /= n;
            const scalar wobble = jitter * std::sin(12.9898 * k + 78.233 * d);
            r[d] += (i + 0.5 + wobble) * dx;
        }
        p.add(r, ParticleType::fluid, k, u, 0, rho0);
    }
    return p;
}

Vector sumOfTerms(const MomentumTerms& m, std::size_t a)
{
    return m.gravity[a] + m.pressure[a] + m.viscous[a] + m.turbulence[a] + m.wallShear[a] +
           m.wallCollision[a];
}

struct Row
{
    double time = 0;
    long count = 0;
    long removed = 0;
    std::vector<double> values;
};

std::vector<Row> readRows(const std::filesystem::path& file)
{
    std::ifstream in(file);
    std::vector<Row> rows;
    std::string line;
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#')
            continue;
        std::istringstream s(line);
        Row r;
        s >> r.time >> r.count >> r.removed;
        double x = 0;
        while (s >> x)
            r.values.push_back(x);
        rows.push_back(r);
    }
    return rows;
}

// Component d of vector column `name` of a row.
double column(const Row& r, const std::string& name, int d)
{
    const auto& names = MomentumBudget::vectorColumns();
    const auto i =
        static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
    return r.values.at(i * dim + static_cast<std::size_t>(d));
}

double termSum(const Row& r, int d)
{
    double s = 0;
    for (const char* name :
         {"gravity", "pressure", "viscous", "turbulence", "wallShear", "wallCollision", "flux"})
        s += column(r, name, d);
    return s;
}
} // namespace

// A jittered block of 8^dim particles (5^3 in 3D), thrown down at 1 m/s,
// falls freely for 20 steps of 1e-3 s with water's viscosity x 1000 and the
// SPS model, two budgets on it: one box around all of it, one a fixed slab
// across its bottom rows that particles enter (from above) and leave; the
// domain's floor just below, so that the first row is removed as it falls
// through it (from the 15th step or so).  Asserted:
//  - for every fluid particle, every step, the recorded terms add up to its
//    velocity change to 1e-12 m/s (the record is complete: round-off only);
//  - the whole block's gravity column is N g dt to 1e-12 relative (N the
//    particles left), and its pressure, viscous and SPS columns are below
//    1e-9 of it until the first removal: they cancel pairwise (the
//    symmetric forms; no wall), as Newton's third law says, though each
//    particle's share is not small (the jitter: checked > 1e-4 of g dt
//    somewhere);
//  - both boxes close every row: the momentum column's change equals the
//    terms plus the flux to 1e-9 of N g dt (the file's 15 digits), and the
//    slab's flux is not zero (particles enter it);
//  - the whole box's removed column adds up to the particles it lost, and
//    some were lost;
//  - a driver that records no terms steps the same particles to 1e-12.
TEST(MomentumBudget, FreeFallIsGravityAloneAndEveryRowCloses)
{
    isph::test::TestDirectory dir;
    writeCase(dir, 1e-3, true, 0.293);
    const SolverSettings settings = readSolverSettings(dir.path(), 0.02, std::cerr);
    const RunControl control = RunControl::read(dir.path(), std::cerr);
    Vector corner = Vector::Constant(0.3);
    const int n = dim == 2 ? 8 : 5;
    Vector down = Vector::Zero();
    down[1] = -1;
    const ParticleSet block = fluidBlock(n, 0.02, corner, 1000, 0.1, down);
    const std::size_t N = block.size();
    Vector slabMin = Vector::Constant(-1), slabMax = Vector::Constant(2);
    slabMin[1] = 0.295; // the first row (y 0.31) leaves it, the third (0.35) enters
    slabMax[1] = 0.345;
    std::ostringstream functions;
    auto point = [](const Vector& v)
    {
        std::ostringstream s;
        s << "(" << v[0] << " " << v[1] << " " << (dim == 3 ? v[dim - 1] : 0.0) << ")";
        return s.str();
    };
    functions << "functions {\n  all { type momentumBudget; min (-1 -1 -1); max (2 2 2); }\n"
              << "  slab { type momentumBudget; min " << point(slabMin) << "; max "
              << point(slabMax) << "; }\n}\n";
    FunctionObjectContext c{dir.path(), settings.model, block, 0, "0", {}, {}};
    auto budgets = readFunctionObjects(controlDict(functions.str()), c);
    ASSERT_EQ(budgets.size(), 2u);

    StepDriver recorded(settings, control, ParticleFile{block, 0, {}, {}}, false);
    StepDriver plain(settings, control, ParticleFile{block, 0, {}, {}}, false);
    for (const auto& f : budgets)
    {
        ASSERT_TRUE(f->needsMomentumTerms());
        recorded.recordMomentumTerms();
        f->execute(0, recorded.particles());
    }
    EXPECT_EQ(plain.momentumTerms(), nullptr);
    const double dt = 1e-3;
    double t = 0, largestPressure = 0;
    for (int step = 0; step < 20; ++step)
    {
        const TimeStepChoice choice = recorded.choose(t);
        ASSERT_NEAR(choice.deltaT, dt, 1e-15);
        ASSERT_TRUE(recorded.advance(t, dt, choice).failure.empty());
        ASSERT_TRUE(plain.advance(t, dt, plain.choose(t)).failure.empty());
        t += dt;
        const ParticleSet& p = recorded.particles();
        const MomentumTerms& m = *recorded.momentumTerms();
        ASSERT_EQ(m.startVelocity.size(), p.size());
        for (std::size_t a = 0; a < p.size(); ++a)
        {
            const Vector change = p.velocity[a] - m.startVelocity[a];
            EXPECT_LT((change - sumOfTerms(m, a)).norm(), 1e-12) << "particle " << a;
            largestPressure = std::max(largestPressure, m.pressure[a].norm());
        }
        for (const auto& f : budgets)
            f->executeAfterStep(t, p, recorded.momentumTerms());
        const ParticleSet& q = plain.particles();
        ASSERT_EQ(q.size(), p.size());
        for (std::size_t a = 0; a < p.size(); ++a)
        {
            EXPECT_EQ(q.id[a], p.id[a]);
            EXPECT_LT((q.velocity[a] - p.velocity[a]).norm(), 1e-12);
        }
    }
    for (const auto& f : budgets)
        EXPECT_NO_THROW(f->end());
    EXPECT_GT(largestPressure, 1e-4 * 9.81 * dt) << "the jitter gives no pressure: a weak test";

    const double gdt = 9.81 * dt;
    const auto all = readRows(dir.path() / "postProcessing/all/0/momentumBudget.dat");
    const auto slab = readRows(dir.path() / "postProcessing/slab/0/momentumBudget.dat");
    ASSERT_EQ(all.size(), 21u);
    ASSERT_EQ(slab.size(), 21u);
    double slabIn = 0, slabOut = 0;
    long removed = 0, beforeRemoval = 0;
    for (std::size_t i = 1; i < all.size(); ++i)
    {
        const Row& r = all[i];
        removed += r.removed;
        EXPECT_EQ(r.count + removed, static_cast<long>(N)) << "row " << i;
        EXPECT_NEAR(column(r, "gravity", 1), -double(r.count) * gdt, 1e-12 * N * gdt);
        EXPECT_EQ(column(r, "gravity", 0), 0);
        // Pairwise: over the steps before the first removal (a removed
        // particle's share is out of the row's sum, its partners' are in).
        for (const char* name : {"pressure", "viscous", "turbulence"})
            for (int d = 0; d < dim && removed == 0; ++d)
                EXPECT_LT(std::abs(column(r, name, d)), 1e-9 * N * gdt) << name << " row " << i;
        if (removed == 0)
            ++beforeRemoval;
        for (const auto* rows : {&all, &slab})
        {
            for (int d = 0; d < dim; ++d)
            {
                const double change =
                    column((*rows)[i], "momentum", d) - column((*rows)[i - 1], "momentum", d);
                EXPECT_NEAR(change, termSum((*rows)[i], d), 1e-9 * N * gdt) << "row " << i;
            }
        }
        // Every particle moves down: one entering brings negative flux, one leaving positive.
        slabIn = std::min(slabIn, column(slab[i], "flux", 1));
        slabOut = std::max(slabOut, column(slab[i], "flux", 1));
    }
    EXPECT_LT(slabIn, 0) << "no particle entered the slab: the flux is untested";
    EXPECT_GT(slabOut, 0) << "no particle left the slab: the flux is untested";
    EXPECT_GT(removed, 0) << "no particle was removed: the removal is untested";
    EXPECT_GE(beforeRemoval, 10);
    EXPECT_LT(removed, static_cast<long>(N) / 4);
}

// The bad boxes: min not below max (in y), a box that misses the domain,
// an unknown keyword, each with system/controlDict and the line.
TEST(MomentumBudget, BadBoxesNameTheFileAndLine)
{
    isph::test::TestDirectory dir;
    const SphModel m = isph::test::latticeModel(0.02);
    const ParticleSet p;
    FunctionObjectContext c{dir.path(), m, p, 0, "0", {}, {}};
    Vector lo = Vector::Zero(), hi = Vector::Constant(1);
    c.domain = std::make_pair(lo, hi);

    const std::string inverted =
        errorOf("functions\n{\n  r\n  {\n    type momentumBudget;\n    min (0 0.5 0);\n"
                "    max (1 0.2 1);\n  }\n}\n",
                c);
    EXPECT_NE(inverted.find("system/controlDict:8"), std::string::npos) << inverted;
    EXPECT_NE(inverted.find("is not below max"), std::string::npos) << inverted;
    EXPECT_NE(inverted.find(" in y"), std::string::npos) << inverted;

    const std::string outside =
        errorOf("functions\n{\n  r\n  {\n    type momentumBudget;\n    min (2 0 0);\n"
                "    max (3 1 1);\n  }\n}\n",
                c);
    EXPECT_NE(outside.find("system/controlDict:7"), std::string::npos) << outside;
    EXPECT_NE(outside.find("lies outside the domain"), std::string::npos) << outside;

    // Partly outside: allowed.
    EXPECT_EQ(
        errorOf("functions { r { type momentumBudget; min (0.5 0.5 0.5); max (3 3 3); } }", c), "");

    const std::string unknown =
        errorOf("functions { r { type momentumBudget; min (0 0 0); max (1 1 1); box 2; } }", c);
    EXPECT_NE(unknown.find("system/controlDict:"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("box"), std::string::npos) << unknown;
}

// A box the fluid never enters: no error while the run goes on (a tongue's
// box is dry at first), a FatalError with file:line at its end.
TEST(MomentumBudget, BoxEmptyAtEveryStepIsAnErrorAtTheEnd)
{
    isph::test::TestDirectory dir;
    const SphModel m = isph::test::latticeModel(0.02);
    ParticleSet p = fluidBlock(4, 0.02, Vector::Zero(), 1000, 0);
    FunctionObjectContext c{dir.path(), m, p, 0, "0", {}, {}};
    auto f = readFunctionObjects(
        controlDict("functions\n{\n  dry { type momentumBudget; min (5 5 5); max (6 6 6); }\n}\n"),
        c);
    ASSERT_EQ(f.size(), 1u);
    MomentumTerms terms;
    f[0]->execute(0, p);
    for (int step = 1; step <= 3; ++step)
    {
        terms.start(p.velocity, 0.01);
        f[0]->executeAfterStep(0.01 * step, p, &terms);
    }
    try
    {
        f[0]->end();
        ADD_FAILURE() << "no error for a box empty at every step";
    }
    catch (const FatalError& e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("system/controlDict:4"), std::string::npos) << what;
        EXPECT_NE(what.find("held no fluid particle"), std::string::npos) << what;
        EXPECT_NE(what.find("3 steps"), std::string::npos) << what;
    }
    // A box the fluid fills at the start only is no error.
    auto g = readFunctionObjects(
        controlDict("functions { wet { type momentumBudget; min (0 0 0); max (1 1 1); } }"), c);
    g[0]->execute(0, p);
    EXPECT_NO_THROW(g[0]->end());
}

// The header names every column, momentum_x first after the counts.
TEST(MomentumBudget, HeaderNamesTheColumns)
{
    isph::test::TestDirectory dir;
    const SphModel m = isph::test::latticeModel(0.02);
    ParticleSet p = fluidBlock(3, 0.02, Vector::Zero(), 1000, 0);
    FunctionObjectContext c{dir.path(), m, p, 0, "0", {}, {}};
    auto f = readFunctionObjects(
        controlDict("functions { b { type momentumBudget; min (0 0 0); max (1 1 1); } }"), c);
    f[0]->execute(0, p);
    std::ifstream in(dir.path() / "postProcessing/b/0/momentumBudget.dat");
    std::stringstream s;
    s << in.rdbuf();
    const std::string text = s.str();
    EXPECT_NE(text.find("Time     count   removed"), std::string::npos) << text;
    EXPECT_NE(text.find("momentum_x"), std::string::npos) << text;
    EXPECT_NE(text.find("collisionMove_y"), std::string::npos) << text;
    EXPECT_NE(text.find("closure:"), std::string::npos) << text;
    const auto rows = readRows(dir.path() / "postProcessing/b/0/momentumBudget.dat");
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].count, static_cast<long>(p.size()));
    EXPECT_EQ(rows[0].values.size(), MomentumBudget::vectorColumns().size() * dim);
}
