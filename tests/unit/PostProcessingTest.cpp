// The post-processing algorithms on synthetic particle sets: the surge front
// with spray ahead of it, the local free surface over sloped and stepped
// surfaces and under an air gap, the dynamic pressure of a column at rest,
// surface profiles, the interpolated comparison with reference points and
// the reference tables.
#include "core/FatalError.hpp"
#include "io/CsvTable.hpp"
#include "io/ParticleFile.hpp"
#include "postProcessing/DynamicPressure.hpp"
#include "postProcessing/Normalisation.hpp"
#include "postProcessing/SeriesComparison.hpp"
#include "postProcessing/SurfaceElevation.hpp"
#include "postProcessing/SurfaceProfile.hpp"
#include "postProcessing/SurgeFront.hpp"

#include "ThreeDimensionalScene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <unistd.h>

using namespace isph;

namespace
{

constexpr double dx = 0.02;
constexpr int up = 1; // y is vertical in 2D and 3D

Vector point(double x, double y)
{
    Vector r = Vector::Zero();
    r[0] = x;
    r[up] = y;
    return r;
}

// Fluid on the lattice ((i + 1/2) dx, (j + 1/2) dx) of [x0, x1] x [0, top(x)].
void addFluidUnder(ParticleSet& p, double x0, double x1, const std::function<double(double)>& top)
{
    for (int i = 0; (i + 0.5) * dx + x0 < x1; ++i)
    {
        const double x = x0 + (i + 0.5) * dx;
        for (int j = 0; (j + 0.5) * dx < top(x); ++j)
            p.add(point(x, (j + 0.5) * dx), ParticleType::fluid, label(p.size()));
    }
    p.spacing = dx;
}

ColumnOptions columnOptions(double offset = 0)
{
    ColumnOptions o;
    o.columnWidth = dx;
    o.maxGap = 2.6 * dx;
    o.surfaceOffset = offset;
    return o;
}

// The top lattice row centre under height h: the highest (j + 1/2) dx < h.
double topRow(double h)
{
    return (std::ceil(h / dx - 0.5) - 0.5) * dx;
}

} // namespace

TEST(SurgeFront, SprayAheadOfTheFrontDoesNotLead)
{
    ParticleSet p;
    addFluidUnder(p, 0, 1, [](double) { return 0.5; });
    // A lone drop and a pair of drops ahead of the body, and a wall
    // particle further still (never fluid, never the front).
    p.add(point(1.5, 0.01), ParticleType::fluid, 10000);
    p.add(point(2.0, 0.01), ParticleType::fluid, 10001);
    p.add(point(2.0 + dx, 0.01), ParticleType::fluid, 10002);
    p.add(point(3.0, -0.01), ParticleType::wall, 10003);

    SurgeFrontOptions o;
    o.radius = 2.6 * dx;
    o.minNeighbours = 4;
    o.offset = 0.5 * dx;
    const SurgeFront f = findSurgeFront(p, o);
    ASSERT_TRUE(f.found);
    EXPECT_NEAR(f.x, 1.0, 1e-12); // last column centre 0.99 + dx/2
    EXPECT_EQ(f.fluid, 50u * 25u + 3u);
    EXPECT_EQ(f.mainBody, 50u * 25u);

    // Counting every particle, the pair of drops leads.
    o.minNeighbours = 0;
    EXPECT_NEAR(findSurgeFront(p, o).x, 2.0 + 1.5 * dx, 1e-12);
    // One neighbour: the pair qualifies, the lone drop does not.
    o.minNeighbours = 1;
    EXPECT_NEAR(findSurgeFront(p, o).x, 2.0 + 1.5 * dx, 1e-12);
}

TEST(SurgeFront, NeighbourCountsOfALattice)
{
    ParticleSet p;
    addFluidUnder(p, 0, 0.2, [](double) { return 0.2; });
    // Radius 2.6 dx on a square lattice: offsets (i, j) with i^2 + j^2 <=
    // 6.76, i.e. 20 neighbours inside; a corner particle has the 7 with
    // i, j >= 0.
    const std::vector<int> n = countFluidNeighbours(p, 2.6 * dx);
    int maxCount = 0;
    for (const int c : n)
        maxCount = std::max(maxCount, c);
    EXPECT_EQ(maxCount, 20);
    EXPECT_EQ(n[0], 7);
    ParticleSet none;
    EXPECT_FALSE(findSurgeFront(none, {2.6 * dx, 4, 0}).found);
    EXPECT_THROW(countFluidNeighbours(p, 0), FatalError);
}

TEST(SurfaceElevation, FollowsASlopedSurface)
{
    ParticleSet p;
    const auto surface = [](double x) { return 0.3 + 0.25 * x; };
    addFluidUnder(p, 0, 2, surface);
    const std::vector<scalar> eta = surfaceElevation(p, columnOptions());
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        // The strip of width dx around a lattice column holds that column
        // only: eta is its top particle, whatever the particle's depth.
        EXPECT_NEAR(eta[i], topRow(surface(p.position[i][0])), 1e-12) << "particle " << i;
    }
}

TEST(SurfaceElevation, SteppedSurfaceAndDisorder)
{
    ParticleSet p;
    addFluidUnder(p, 0, 1, [](double x) { return x < 0.5 ? 1.0 : 0.4; });
    // Jitter the positions by up to 0.2 dx: the strip then sometimes holds
    // two particles of a row or none, and the walk must bridge the gaps.
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        p.position[i][0] += 0.2 * dx * std::sin(12.9898 * double(i));
        p.position[i][up] += 0.2 * dx * std::cos(78.233 * double(i));
    }
    const std::vector<scalar> eta = surfaceElevation(p, columnOptions());
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const double x = p.position[i][0];
        if (std::abs(x - 0.5) < 1.5 * dx)
            continue; // the step itself: either level
        EXPECT_NEAR(eta[i], x < 0.5 ? 1.0 - 0.5 * dx : 0.4 - 0.5 * dx, 0.25 * dx) << "x " << x;
    }
}

TEST(SurfaceElevation, SpreadingColumnNeedsATwoParticleStrip)
{
    // The foot of a collapsing column: lattice columns 1.5 dx apart, rows
    // dx/1.5 apart (same area per particle), 60 rows high.
    ParticleSet p;
    const double sx = 1.5 * dx, sy = dx / 1.5;
    for (int i = 0; i < 20; ++i)
        for (int j = 0; j < 60; ++j)
            p.add(point((i + 0.5) * sx, (j + 0.5) * sy), ParticleType::fluid, label(p.size()));
    p.spacing = dx;
    const double top = 59.5 * sy;
    ColumnOptions o = columnOptions();
    o.columnWidth = 2 * dx;
    const std::vector<scalar> eta = surfaceElevation(p, o);
    for (std::size_t i = 0; i < p.size(); ++i)
        EXPECT_NEAR(eta[i], top, 1e-12);
    // A strip one dx wide still finds each particle's own lattice column
    // here (x is exact); shifted half a lattice column it holds nothing,
    // which is what happens to stations and to jittered particles.
    const FluidColumns narrow(p, dx);
    Vector base = Vector::Zero();
    base[0] = 0.5 * sx + 0.75 * dx;
    EXPECT_TRUE(std::isnan(narrow.connectedTop(base, 2.6 * dx)));
    const FluidColumns wide(p, 2 * dx);
    EXPECT_NEAR(wide.connectedTop(base, 2.6 * dx), top, 1e-12);
}

TEST(SurfaceElevation, AnAirGapEndsTheColumn)
{
    ParticleSet p;
    addFluidUnder(p, 0, 0.4, [](double) { return 0.2; });
    const std::size_t below = p.size();
    // A jet 5 dx above the water, over the same x: spray flying over it.
    for (int i = 0; i < 20; ++i)
        for (int j = 0; j < 3; ++j)
            p.add(point((i + 0.5) * dx, 0.3 + j * dx), ParticleType::fluid, label(p.size()));
    const std::vector<scalar> eta = surfaceElevation(p, columnOptions());
    for (std::size_t i = 0; i < below; ++i)
        EXPECT_NEAR(eta[i], 0.19, 1e-12);
    for (std::size_t i = below; i < p.size(); ++i)
        EXPECT_NEAR(eta[i], 0.3 + 2 * dx, 1e-12);
    // The global maximum would have been 0.34 for every particle.
}

TEST(DynamicPressure, ColumnAtRestIsHydrostatic)
{
    const double rho = 1000, g = 9.81;
    ParticleSet p;
    addFluidUnder(p, 0, 1, [](double) { return 2.0; });
    const double top = 2.0 - 0.5 * dx; // the solver's p = 0 on the top particles' centres
    for (std::size_t i = 0; i < p.size(); ++i)
        p.pressure[i] = rho * g * (top - p.position[i][up]);
    // The bed: wall particles dx/2 below it with the head of the column
    // above them, a dummy under each, and a dry bed beyond the column.
    const std::size_t firstWall = p.size();
    for (int i = 0; i < 60; ++i)
    {
        const double x = (i + 0.5) * dx;
        const label wid = label(p.size());
        p.add(point(x, -0.5 * dx), ParticleType::wall, wid, Vector::Zero(),
              x < 1 ? rho * g * (top + 0.5 * dx) : 0.0);
        p.add(point(x, -1.5 * dx), ParticleType::dummy, label(p.size()), Vector::Zero(),
              p.pressure.back(), 0, wid);
    }
    const PressureDecomposition d = decomposePressure(p, rho, g, columnOptions());
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        EXPECT_NEAR(d.dynamic[i], 0, 1e-9 * rho * g) << "particle " << i;
        EXPECT_NEAR(d.hydrostatic[i] + d.dynamic[i], p.pressure[i], 1e-9);
    }
    // Dry bed: no head.
    EXPECT_TRUE(std::isnan(d.eta[firstWall + 2 * 55]));
    EXPECT_EQ(d.hydrostatic[firstWall + 2 * 55], 0);

    const PressureSummary s = summarisePressure(p, d, -INFINITY, INFINITY);
    EXPECT_EQ(s.count, 5000u);
    EXPECT_NEAR(s.maxP, rho * g * (top - 0.5 * dx), 1e-9);
    EXPECT_NEAR(s.rmsDynamic, 0, 1e-9);

    // A uniform excess pressure is all dynamic.
    for (std::size_t i = 0; i < firstWall; ++i)
        p.pressure[i] += 0.5 * rho * g;
    const PressureDecomposition e = decomposePressure(p, rho, g, columnOptions());
    const PressureSummary t = summarisePressure(p, e, -INFINITY, 0.5);
    EXPECT_EQ(t.count, 2500u);
    EXPECT_NEAR(t.maxDynamic / (rho * g), 0.5, 1e-12);
    EXPECT_NEAR(t.minDynamic / (rho * g), 0.5, 1e-12);
    EXPECT_NEAR(t.rmsDynamic / (rho * g), 0.5, 1e-12);

    // The probe at the foot of the back wall averages the 8 particles
    // within 3 dx of (0, 0).
    std::size_t n = 0;
    const double mean = probeMean(p, p.pressure, point(0, 0), 3 * dx, &n);
    EXPECT_EQ(n, 8u);
    EXPECT_GT(mean, rho * g * 1.9);
}

TEST(SurfaceProfile, StationsOverAStepAndADryBed)
{
    ParticleSet p;
    addFluidUnder(p, 0, 1, [](double x) { return x < 0.5 ? 0.6 : 0.2; });
    // Spray above the shallow part must not raise its surface.
    p.add(point(0.75, 0.5), ParticleType::fluid, 99999);
    const std::vector<scalar> st = uniformStations(0.05, 1.45, 15); // every 0.1
    ASSERT_EQ(st.size(), 15u);
    EXPECT_NEAR(st[1], 0.15, 1e-12);
    const std::vector<scalar> eta = surfaceProfile(p, st, columnOptions(0.5 * dx));
    for (std::size_t k = 0; k < st.size(); ++k)
    {
        if (st[k] < 0.5)
            EXPECT_NEAR(eta[k], 0.6, 1e-9) << st[k];
        else if (st[k] < 1)
            EXPECT_NEAR(eta[k], 0.2, 1e-9) << st[k];
        else
            EXPECT_TRUE(std::isnan(eta[k])) << st[k];
    }
    ProfileNormalisation n{0.2, 0.5, 0.2};
    EXPECT_NEAR(n.X(0.9), 2.0, 1e-12);
    EXPECT_NEAR(n.E(0.3), 0.5, 1e-12);
}

TEST(SeriesComparison, InterpolatesInTimeWithoutExtrapolating)
{
    // A front moving as Z = 1 + 0.5 T^2 sampled every 0.1.
    std::vector<scalar> T, Z;
    for (int k = 0; k <= 20; ++k)
    {
        T.push_back(0.1 * k);
        Z.push_back(1 + 0.5 * T.back() * T.back());
    }
    EXPECT_NEAR(interpolateLinear(T, Z, 0.1), Z[1], 1e-15);
    // Between samples: the chord of the parabola.
    EXPECT_NEAR(interpolateLinear(T, Z, 0.15), 0.5 * (Z[1] + Z[2]), 1e-15);
    EXPECT_TRUE(std::isnan(interpolateLinear(T, Z, 2.01)));
    EXPECT_TRUE(std::isnan(interpolateLinear(T, Z, -0.01)));

    const std::vector<ReferencePoint> ref = {
        {1, 0.5, 1.125 + 0.1}, // computed 1.125: error 0.1
        {1, 1.0, 1.5 - 0.3},   // error 0.3
        {2, 1.5, 2.125},       // error 0
        {2, 2.5, 9.0},         // outside the computed range: left out
    };
    const std::vector<ComparedPoint> c = compareWithReference(T, Z, ref);
    ASSERT_EQ(c.size(), 3u);
    EXPECT_NEAR(c[0].computed, 1.125, 1e-12);
    EXPECT_NEAR(c[1].absError, 0.3, 1e-12);
    const ErrorStatistics all = errorStatistics(c);
    EXPECT_EQ(all.count, 3u);
    EXPECT_NEAR(all.mean, 0.4 / 3, 1e-12);
    EXPECT_NEAR(all.max, 0.3, 1e-12);
    const ErrorStatistics s1 = errorStatistics(c, 1);
    EXPECT_EQ(s1.count, 2u);
    EXPECT_NEAR(s1.mean, 0.2, 1e-12);
    const ErrorStatistics early = errorStatistics(c, 0, 0.9);
    EXPECT_EQ(early.count, 1u);
    EXPECT_NEAR(early.max, 0.1, 1e-12);
}

TEST(SeriesComparison, FindsTheDelayOfAShiftedReference)
{
    // Computed Z = 1 + T^2 on [0, 3]; the "measurement" is the same curve
    // 0.25 later: Z_ref(T) = 1 + (T - 0.25)^2.
    std::vector<double> T, Z;
    for (int k = 0; k <= 300; ++k)
    {
        T.push_back(0.01 * k);
        Z.push_back(1 + T.back() * T.back());
    }
    std::vector<ReferencePoint> ref;
    for (const double t : {0.8, 1.2, 1.6, 2.3, 2.9})
        ref.push_back({1, t, 1 + (t - 0.25) * (t - 0.25)});
    ErrorStatistics e;
    const double delay = bestDelay(T, Z, ref, 3.0, 1.0, 0.01, e);
    EXPECT_NEAR(delay, 0.25, 1e-9);
    EXPECT_EQ(e.count, 5u);
    EXPECT_LT(e.max, 1e-3); // linear interpolation of T^2 on a 0.01 grid
    // Unshifted, the same points are off by about 2 x 0.25 T.
    EXPECT_GT(errorStatistics(compareWithReference(T, Z, ref)).mean, 0.5);
    // Bounded search: the best delay within [0, 0.1] is its end.
    EXPECT_NEAR(bestDelay(T, Z, ref, 3.0, 0.1, 0.01, e), 0.1, 1e-9);
    EXPECT_THROW(bestDelay(T, Z, ref, 3.0, 1.0, 0.0, e), FatalError);
}

TEST(Normalisation, PaperAndMartinMoyceTimes)
{
    DamBreakScales s; // a = 1, H = 2, g = 9.81
    const double t = 0.5;
    EXPECT_NEAR(s.paperTime(t), 0.5 * std::sqrt(9.81), 1e-12);
    EXPECT_NEAR(s.martinMoyceTime(t), 0.5 * std::sqrt(2 * 9.81), 1e-12);
    EXPECT_NEAR(s.timeOfPaperTime(s.paperTime(t)), t, 1e-15);
    EXPECT_NEAR(s.pressureScale(), 9810, 1e-9);
}

TEST(CsvTable, ReadsMartinMoyceLayout)
{
    const CsvTable t =
        parseCsvTable("# comment\n# more\nseries,T,Z\n1,0.849,1.245\n2, 0.832 ,1.217\n", "mm.csv");
    ASSERT_EQ(t.rows.size(), 2u);
    EXPECT_EQ(t.column("Z"), 2u);
    EXPECT_DOUBLE_EQ(t.rows[1][1], 0.832);
    EXPECT_THROW(t.column("x"), FatalError);
    const CsvTable w = parseCsvTable("0 1\n0.5 2\n", "ws.dat");
    EXPECT_TRUE(w.columns.empty());
    EXPECT_DOUBLE_EQ(w.rows[1][1], 2);
    EXPECT_THROW(parseCsvTable("x,eta\n1,2\n1,abc\n", "bad.csv"), FatalError);
    EXPECT_THROW(parseCsvTable("x,eta\n1,2,3\n", "bad.csv"), FatalError);
    EXPECT_THROW(readCsvTable("/nonexistent/file.csv"), FatalError);
}

TEST(DynamicPressure, AddedArraysKeepTheSolverFields)
{
    // What the utility does to a time: read, add the arrays, write back;
    // then again (a re-run replaces its own arrays).  Every solver field,
    // the other extras and the field data must come back bit for bit.
    namespace fs = std::filesystem;
    const fs::path dir =
        fs::temp_directory_path() / ("isph-PostProcessing-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path file = dir / "particles.vtp";

    ParticleFile f;
    addFluidUnder(f.particles, 0, 0.2, [](double) { return 0.2; });
    ParticleSet& p = f.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        p.pressure[i] = 9810 * (0.19 - p.position[i][up]) + 1e-7 * double(i);
        p.density[i] = 1000 + 1e-9 * double(i);
        p.velocity[i][0] = 0.1 / 3.0 * double(i);
        p.freeSurface[i] = i % 7 == 0;
    }
    f.time = 0.111746;
    f.extraScalars["solverExtra"] = std::vector<double>(p.size(), 1.0 / 3.0);
    f.fieldScalars["deltaT0"] = 1.234e-4;
    writeParticleFile(file, f);
    const ParticleFile original = readParticleFile(file);

    for (int pass = 0; pass < 2; ++pass)
    {
        ParticleFile g = readParticleFile(file);
        const PressureDecomposition d = decomposePressure(g.particles, 1000, 9.81, columnOptions());
        g.extraScalars["p_dynamic"] = d.dynamic;
        g.extraScalars["p_hydrostatic"] = d.hydrostatic;
        writeParticleFile(file, g);
    }
    const ParticleFile back = readParticleFile(file);
    const ParticleSet& q = back.particles;
    ASSERT_EQ(q.size(), original.particles.size());
    EXPECT_EQ(back.time, original.time);
    EXPECT_EQ(q.spacing, original.particles.spacing);
    EXPECT_EQ(back.fieldScalars, original.fieldScalars);
    for (std::size_t i = 0; i < q.size(); ++i)
    {
        EXPECT_EQ(q.position[i], original.particles.position[i]);
        EXPECT_EQ(q.velocity[i], original.particles.velocity[i]);
        EXPECT_EQ(q.pressure[i], original.particles.pressure[i]);
        EXPECT_EQ(q.density[i], original.particles.density[i]);
        EXPECT_EQ(q.type[i], original.particles.type[i]);
        EXPECT_EQ(q.id[i], original.particles.id[i]);
        EXPECT_EQ(q.freeSurface[i], original.particles.freeSurface[i]);
    }
    EXPECT_EQ(back.extraScalars.at("solverExtra"), original.extraScalars.at("solverExtra"));
    EXPECT_EQ(back.extraScalars.size(), 3u); // solverExtra + the two added, once each
    fs::remove_all(dir);
}

TEST(SurgeFront, OnALineAcrossTheWidthIn3D)
{
    ISPH_THREE_DIMENSIONAL_SCENE("a front that differs across the width");
    // Two blocks of fluid 10 dx deep: the one at z < 0.1 reaches x = 0.4, the
    // one at z >= 0.1 x = 0.2.  Across the width the front is the farther;
    // on the line z = 0.15 the nearer one.
    ParticleSet p;
    for (int k = 0; k < 10; ++k)
        for (int j = 0; j < 5; ++j)
        {
            const double z = (k + 0.5) * dx;
            const double reach = z < 0.1 ? 0.4 : 0.2;
            for (int i = 0; (i + 0.5) * dx < reach; ++i)
            {
                Vector r = Vector::Zero();
                r[0] = (i + 0.5) * dx;
                r[1] = (j + 0.5) * dx;
                r[dim - 1] = z;
                p.add(r, ParticleType::fluid, label(p.size()));
            }
        }
    SurgeFrontOptions o;
    o.radius = 2.6 * dx;
    const SurgeFront across = findSurgeFront(p, o);
    ASSERT_TRUE(across.found);
    EXPECT_NEAR(across.x, 0.4 - 0.5 * dx, 1e-12);
    o.lineZ = 0.15;
    o.lineWidth = 2 * dx;
    const SurgeFront line = findSurgeFront(p, o);
    ASSERT_TRUE(line.found);
    EXPECT_NEAR(line.x, 0.2 - 0.5 * dx, 1e-12);
    o.lineWidth = 0;
    EXPECT_THROW(findSurgeFront(p, o), FatalError);
}
