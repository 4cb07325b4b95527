// Probes: the kernel-weighted (Shepard) average of the fluid's pressure at a
// point (postProcessing/ProbeSampler), the probes function object that
// writes it every step in OpenFOAM's layout (case/Probes), restarts, and the
// errors for a probe outside the domain or behind a wall and for an unknown
// field.
#include "case/Probes.hpp"
#include "TestDirectory.hpp"
#include "TestModel.hpp"
#include "case/FunctionObject.hpp"
#include "core/FatalError.hpp"
#include "dictionary/Dictionary.hpp"
#include "particles/ParticleSet.hpp"
#include "postProcessing/ProbeSampler.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <fstream>
#include <sstream>

using namespace isph;

namespace
{
// A block of fluid [0, 1] x [0, 0.5] at dx, with p = 1000 + 2000 y and
// u = (y, 0), and a row of wall particles below y = 0.
ParticleSet block(scalar dx, const SphModel& m)
{
    ParticleSet p;
    p.spacing = dx;
    label id = 0;
    for (int i = 0; i < static_cast<int>(1 / dx); ++i)
    {
        for (int j = -1; j < static_cast<int>(0.5 / dx); ++j)
        {
            Vector r = Vector::Zero();
            r[0] = (i + 0.5) * dx;
            r[1] = (j + 0.5) * dx;
            Vector u = Vector::Zero();
            u[0] = r[1];
            p.add(r, j < 0 ? ParticleType::wall : ParticleType::fluid, id++, u,
                  j < 0 ? 99999 : 1000 + 2000 * r[1], m.rho0);
        }
    }
    return p;
}

Vector at(scalar x, scalar y)
{
    Vector r = Vector::Zero();
    r[0] = x;
    r[1] = y;
    return r;
}

std::string readText(const std::filesystem::path& f)
{
    std::ifstream in(f);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
} // namespace

// Inside the fluid a linear field is read to within the kernel's
// truncation; at the bed (half the support is wall) the wall particles'
// pressure does not enter; beyond the fluid's reach the probe is dry.
TEST(ProbeSampler, ReadsTheFluidsFieldAndZeroWhereDry)
{
    const SphModel m = isph::test::latticeModel(0.02);
    const ParticleSet p = block(0.02, m);
    const ProbeSampler s({at(0.5, 0.25), at(0.5, 0.0), at(0.5, 0.9)}, m.kernel);
    const ProbeValues v = s.sample(p, m.mass);
    EXPECT_NEAR(v.p[0], 1000 + 2000 * 0.25, 1e-6);
    EXPECT_NEAR(v.U[0][0], 0.25, 1e-9);
    // At the bed the average over the fluid half-support sits above y = 0.
    EXPECT_GT(v.p[1], 1000);
    EXPECT_LT(v.p[1], 1000 + 2000 * 0.04);
    EXPECT_EQ(v.p[2], 0);
    EXPECT_EQ(v.weight[2], 0);
}

TEST(ProbeSampler, TheSameOnOneAndTwoThreads)
{
    const SphModel m = isph::test::latticeModel(0.02);
    const ParticleSet p = block(0.02, m);
    const ProbeSampler s({at(0.31, 0.011), at(0.77, 0.4)}, m.kernel);
    omp_set_num_threads(1);
    const ProbeValues one = s.sample(p, m.mass);
    omp_set_num_threads(2);
    const ProbeValues two = s.sample(p, m.mass);
    omp_set_num_threads(1);
    for (std::size_t i = 0; i < 2; ++i)
        EXPECT_NEAR(one.p[i], two.p[i], 1e-9 * one.p[i]);
}

namespace
{
Dictionary controlDict(const std::string& functions)
{
    return Dictionary::readString("FoamFile { object controlDict; }\n" + functions,
                                  "system/controlDict");
}

std::string errorOf(const std::string& functions, FunctionObjectContext c)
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
} // namespace

// The file: a header with the locations, then "time value" rows, one per
// execute(); a run started again from a time keeps the rows before it and
// replaces the rest; a later start writes its own file, and readProbeSeries
// joins them.
TEST(Probes, WritesEveryStepInOpenFoamsLayoutAndRestartsJoin)
{
    isph::test::TestDirectory dir;
    const SphModel m = isph::test::latticeModel(0.02);
    const ParticleSet p = block(0.02, m);
    const std::string text =
        "functions\n{\n    wall\n    {\n        type probes;\n        fields (p U);\n"
        "        probeLocations ((0.5 0.25 0) (0.5 0.9 0));\n    }\n}\n";
    {
        FunctionObjectContext c{dir.path(), m, p, 0, "0", {}, {}};
        auto f = readFunctionObjects(controlDict(text), c);
        ASSERT_EQ(f.size(), 1u);
        for (double t : {0.0, 0.1, 0.2, 0.3})
            f[0]->execute(t, p);
    }
    const std::string file = readText(dir.path() / "postProcessing/wall/0/p");
    EXPECT_EQ(file.rfind("# Probe 0 (0.5 0.25 0)\n# Probe 1 (0.5 0.9 0)\n", 0), 0u) << file;
    EXPECT_NE(file.find("Time"), std::string::npos);
    EXPECT_NE(readText(dir.path() / "postProcessing/wall/0/U").find("(0.25 0 0)"),
              std::string::npos);
    {
        // Started again at 0.2: the rows 0.2 and 0.3 are replaced.
        FunctionObjectContext c{dir.path(), m, p, 0.2, "0", {}, {}};
        auto f = readFunctionObjects(controlDict(text), c);
        f[0]->execute(0.2, p);
        f[0]->execute(0.25, p);
    }
    {
        // A restart from the written time 0.25.
        FunctionObjectContext c{dir.path(), m, p, 0.25, "0.25", {}, {}};
        auto f = readFunctionObjects(controlDict(text), c);
        f[0]->execute(0.25, p);
        f[0]->execute(0.4, p);
    }
    const ProbeSeries s = readProbeSeries(dir.path(), "wall", "p");
    ASSERT_EQ(s.locations.size(), 2u);
    EXPECT_NEAR(s.locations[1][1], 0.9, 1e-12);
    const std::vector<double> times{0, 0.1, 0.2, 0.25, 0.4};
    EXPECT_EQ(s.time, times);
    ASSERT_EQ(s.values.size(), times.size());
    EXPECT_NEAR(s.values[3][0], 1500, 1e-6);
    EXPECT_EQ(s.values[3][1], 0); // dry
}

TEST(Probes, BadLocationsAndFieldsNameTheLineAndTheProbe)
{
    isph::test::TestDirectory dir;
    const SphModel m = isph::test::latticeModel(0.02);
    const ParticleSet p = block(0.02, m);
    FunctionObjectContext c{
        dir.path(), m, p, 0, "0", std::make_pair(at(-0.1, -0.1), at(2, 2)), [](const Vector& r) {
            return r[1] < 0 ? std::string("wall 'bed'") : "";
        }};
    const std::string outside =
        errorOf("functions\n{\n  w\n  {\n    type probes;\n    fields (p);\n"
                "    probeLocations ((0.5 0.1 0) (3 0.1 0));\n  }\n}\n",
                c);
    EXPECT_NE(outside.find("system/controlDict:8"), std::string::npos) << outside;
    EXPECT_NE(outside.find("probe 1 (3 0.1 0) lies outside the domain"), std::string::npos)
        << outside;
    const std::string solid =
        errorOf("functions { w { type probes; fields (p); probeLocations ((0.5 -0.05 0)); } }", c);
    EXPECT_NE(solid.find("probe 0 (0.5 -0.05 0) lies inside the solid behind wall 'bed'"),
              std::string::npos)
        << solid;
    const std::string field =
        errorOf("functions { w { type probes; fields (p T); probeLocations ((0.5 0.1 0)); } }", c);
    EXPECT_NE(field.find("unknown field 'T': a probe samples (p U)"), std::string::npos) << field;
    const std::string type = errorOf("functions { w { type probe; } }", c);
    EXPECT_NE(type.find("expected one of (probes forces momentumBudget)"), std::string::npos)
        << type;
}
