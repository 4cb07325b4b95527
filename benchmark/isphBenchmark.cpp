// isphBenchmark: the dam break of tutorials/damBreak, generated with the
// library's setup code at several resolutions (only the spacing changes),
// stepped with the library's projection pieces and the tutorial's solver
// settings, timed per phase with 1 and 2 threads.  See benchmark/README.md.
#include "case/Application.hpp"
#include "case/CaseDimension.hpp"
#include "case/RunControl.hpp"
#include "case/SetupSurfaces.hpp"
#include "case/SolverSettings.hpp"
#include "core/FatalError.hpp"
#include "dictionary/Dictionary.hpp"
#include "driver/StepDriver.hpp"
#include "setup/ParticleGenerator.hpp"
#include "setup/ParticleSetupSpecReader.hpp"

#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace isph;
namespace fs = std::filesystem;

namespace
{

struct Options
{
    fs::path caseDir = fs::path(ISPH_SOURCE_DIR) / "tutorials" / "damBreak";
    std::vector<double> sizes{5000, 20000, 80000};
    std::vector<double> threads{1, 2};
    int steps = 50;
    int warmup = 5;
    int repeats = 3;
    double endTime = 0; // > 0: also run the first size from t = 0 to endTime
    std::string solver;
    std::string preconditioner;
    fs::path csv; // non-empty: also write the rows there (benchmark/report reads them)
};

double parseNumber(const std::string& option, const std::string& text)
{
    std::size_t used = 0;
    double value = 0;
    try
    {
        value = std::stod(text, &used);
    }
    catch (const std::exception&)
    {
        used = 0;
    }
    if (used == 0 || used != text.size() || !std::isfinite(value))
        throw FatalError("option " + option + ": expected a number, found '" + text + "'");
    return value;
}

std::vector<double> parseList(const std::string& option, const std::string& text)
{
    std::vector<double> out;
    std::stringstream s(text);
    std::string item;
    while (std::getline(s, item, ','))
        out.push_back(parseNumber(option, item));
    return out;
}

int parseCount(const std::string& option, const std::string& text)
{
    const double v = parseNumber(option, text);
    if (v != std::floor(v) || v < 0 || v > 1e7)
        throw FatalError("option " + option + ": expected a whole number from 0 to 1e7, found '" +
                         text + "'");
    return static_cast<int>(v);
}

void usage()
{
    std::cout
        << "Usage: isphBenchmark [-case dir] [-sizes 5000,20000,80000] [-threads 1,2]\n"
           "                     [-steps 50] [-warmup 5] [-repeats 3] [-endTime T]\n"
           "                     [-solver PCG] [-preconditioner DIC] [-csv file]\n"
           "Generates the case -case (tutorials/damBreak; a 3D case runs in 3D) with the\n"
           "fluid particle counts of -sizes (only the spacing changes, dx = dx0 (N0/N)^(1/dim)\n"
           "from the case's spacing dx0 and fluid count N0), runs\n"
           "-warmup steps, then times -steps steps from t = 0, -repeats times (median),\n"
           "with each thread count.  -endTime T also runs the first size to t = T with\n"
           "the largest thread count.  -solver/-preconditioner override system/sphSolution.\n"
           "-csv file also writes the rows (and the -endTime run) as comma-separated values.\n";
}

Options parse(int argc, char* argv[])
{
    Options o;
    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        if (a == "-help" || a == "--help")
        {
            usage();
            std::exit(0);
        }
        if (i + 1 >= argc)
            throw FatalError("option " + a + " needs a value (see -help)");
        const std::string v = argv[++i];
        if (a == "-case")
            o.caseDir = v;
        else if (a == "-sizes")
            o.sizes = parseList(a, v);
        else if (a == "-threads")
            o.threads = parseList(a, v);
        else if (a == "-steps")
            o.steps = parseCount(a, v);
        else if (a == "-warmup")
            o.warmup = parseCount(a, v);
        else if (a == "-repeats")
            o.repeats = parseCount(a, v);
        else if (a == "-endTime")
            o.endTime = parseNumber(a, v);
        else if (a == "-solver")
            o.solver = v;
        else if (a == "-preconditioner")
            o.preconditioner = v;
        else if (a == "-csv")
            o.csv = v;
        else
            throw FatalError("unknown option " + a + " (see -help)");
    }
    if (o.steps < 1 || o.repeats < 1 || o.sizes.empty() || o.threads.empty())
        throw FatalError("expected -steps >= 1, -repeats >= 1 and non-empty lists");
    for (double t : o.threads)
        if (t < 1 || t > 1024 || t != std::floor(t))
            throw FatalError("option -threads: expected whole numbers from 1 to 1024");
    for (double n : o.sizes)
        if (n < 100 || n != std::floor(n)) // the particle generator bounds the upper end
            throw FatalError("option -sizes: expected whole numbers of fluid particles >= 100");
    return o;
}

double peakRssBytes()
{
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) * 1024.0; // Linux: kilobytes
}

template <class T> double capacityBytes(const std::vector<T>& v)
{
    return static_cast<double>(v.capacity() * sizeof(T));
}

// Bytes held by the solver's containers: the particle fields, the step's
// copies, the pair lists, the matrix and its vectors, and the PCG work space
// (4 vectors, the diagonal positions and the preconditioner's per-row arrays;
// IC0 adds a copy of the matrix values and a transpose map).
double containerBytes(const SolverFields& f, const PressureSolverControls& c)
{
    const ParticleSet& p = f.particles;
    double bytes = capacityBytes(p.position) + capacityBytes(p.velocity) +
                   capacityBytes(p.pressure) + capacityBytes(p.density) + capacityBytes(p.type) +
                   capacityBytes(p.id) + capacityBytes(p.wallId) + capacityBytes(p.freeSurface);
    bytes += capacityBytes(f.oldPosition) + capacityBytes(f.oldVelocity) +
             capacityBytes(f.acceleration) + capacityBytes(f.source);
    bytes += static_cast<double>(f.neighbours.bytes() + f.support.bytes());
    const SparseMatrix& A = f.poisson.matrix();
    const double rows = static_cast<double>(A.rows());
    const double nnz = static_cast<double>(A.nonZeros());
    bytes += nnz * (sizeof(scalar) + sizeof(int)) + (rows + 1) * sizeof(int); // A
    bytes += 2 * rows * sizeof(scalar);                                       // b, x
    bytes += static_cast<double>(p.size()) * sizeof(std::int32_t) +
             rows * (sizeof(std::size_t) + 2); // unknown maps, flags
    bytes += rows * (4 * sizeof(scalar) + sizeof(int) + sizeof(scalar) + 2 * sizeof(int));
    if (c.preconditioner == "IC0" || c.preconditioner == "blockIC0")
        bytes += nnz * (sizeof(scalar) + sizeof(int)) + rows * sizeof(int);
    if (c.preconditioner == "AMG") // an estimate: the coarse levels hold about half of A's
        bytes += 0.5 * nnz * (sizeof(scalar) + sizeof(int)) +       // entries again, and each
                 rows * (sizeof(int) + 3 * sizeof(scalar)) * 4 / 3; // level its maps and vectors
    bytes += static_cast<double>(p.size()) * sizeof(std::int64_t);  // wall-pressure index
    return bytes;
}

struct Setup
{
    ParticleSet particles;
    SolverSettings settings;
    RunControl control;
    std::size_t fluid = 0;
};

Setup makeSetup(const Options& o, double fluidParticles)
{
    const Dictionary setupDict = Dictionary::readFile(o.caseDir / "system/particleSetupDict");
    const Dictionary schemes = Dictionary::readFile(o.caseDir / "system/sphSchemes");
    const Dictionary props = Dictionary::readFile(o.caseDir / "constant/physicalProperties");
    const Dictionary g = Dictionary::readFile(o.caseDir / "constant/g");
    ParticleSetupSpec spec = readParticleSetupSpec(setupDict, schemes, props, g, &std::cerr);
    readSetupSurfaces(spec, o.caseDir);
    // The case's own spacing gives its fluid count N0; N scales as dx^-dim,
    // so dx = dx0 (N0 / N)^(1/dim) (for tutorials/damBreak, 0.02 sqrt(5000 / N)).
    const double caseFluid =
        static_cast<double>(generateParticles(spec).count(ParticleType::fluid));
    spec.spacing *= std::pow(caseFluid / fluidParticles, 1.0 / dim);
    Setup s;
    s.particles = generateParticles(spec);
    s.fluid = s.particles.count(ParticleType::fluid);
    s.settings = readSolverSettings(o.caseDir, s.particles.spacing, std::cerr);
    if (!o.solver.empty())
    {
        s.settings.pressureSolver.solver = o.solver;
        for (const PressureSolver::Type& t : PressureSolver::types())
            if (t.name == o.solver) // the solver's default, unless -preconditioner names one
                s.settings.pressureSolver.preconditioner = t.preconditioners.front();
    }
    if (!o.preconditioner.empty())
        s.settings.pressureSolver.preconditioner = o.preconditioner;
    s.control = RunControl::read(o.caseDir, std::cerr);
    return s;
}

struct RunResult
{
    PhaseTimes times; // over the timed steps
    double wall = 0;  // wall-clock seconds of the timed steps
    int steps = 0;    // timed steps
    long iterations = 0;
    double simulated = 0; // end time reached
    double bytes = 0;     // containers at the end
    std::size_t particles = 0;
    std::string failure;
};

// Runs warmup + steps steps from t = 0 (or, with endTime > 0, until t >=
// endTime, all timed), the step sequence of isphFoam without any output.
RunResult run(const Setup& s, int warmup, int steps, double endTime)
{
    StepDriver driver(s.settings, s.control, ParticleFile{s.particles, 0, {}, {}}, false);
    RunResult result;
    double t = 0;
    double start = omp_get_wtime();
    PhaseTimes atWarmup;
    const int total = endTime > 0 ? -1 : warmup + steps;
    for (int step = 0; total < 0 ? t < endTime - 1e-12 : step < total; ++step)
    {
        if (step == warmup && endTime <= 0)
        {
            atWarmup = driver.times();
            result.iterations = 0;
            start = omp_get_wtime();
        }
        const TimeStepChoice choice = driver.choose(t);
        double dt = choice.deltaT;
        if (endTime > 0)
            dt = std::min(dt, endTime - t);
        const StepOutcome outcome = driver.advance(t, dt, choice);
        if (!outcome.failure.empty())
        {
            result.failure = "step " + std::to_string(step) + ": " + outcome.failure;
            break;
        }
        t += dt;
        result.iterations += outcome.report.solve.iterations;
        ++result.steps;
    }
    result.wall = omp_get_wtime() - start;
    if (endTime <= 0)
        result.steps -= std::min(result.steps, warmup);
    const PhaseTimes& all = driver.times();
    result.times.neighbours = all.neighbours - atWarmup.neighbours;
    result.times.sweeps = all.sweeps - atWarmup.sweeps;
    result.times.assembly = all.assembly - atWarmup.assembly;
    result.times.solve = all.solve - atWarmup.solve;
    result.times.solveSetup = all.solveSetup - atWarmup.solveSetup;
    result.simulated = t;
    result.bytes = containerBytes(driver.fields(), s.settings.pressureSolver);
    result.particles = driver.particles().size();
    return result;
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Row
{
    std::size_t fluid = 0;
    std::size_t particles = 0;
    int threads = 0;
    double perStep = 0;    // wall seconds per step (median)
    double perStepMin = 0; // the fastest repeat (the least disturbed on a shared machine)
    double neighbours = 0, sweeps = 0, assembly = 0, solve = 0;
    double setup = 0; // the preconditioner's build, part of solve
    double iterations = 0;
    double bytesPerParticle = 0;
    double rssPerParticle = 0;
};

// The rows as comma-separated values, written to a temporary file and renamed,
// so that a reader never sees half a table.  kind: "steps" for the timed
// windows, "endTime" for the run to -endTime (its ms/step is a mean).
void writeCsv(const fs::path& file, const std::string& solver, const std::vector<Row>& rows,
              const Row* endRun, double endSimulated, int endSteps, double endWall)
{
    const fs::path tmp = file.string() + ".tmp";
    std::FILE* out = std::fopen(tmp.c_str(), "w");
    if (!out)
        throw FatalError("cannot write " + tmp.string());
    std::fprintf(out, "kind,solver,fluid,particles,threads,ms_per_step,ms_per_step_min,"
                      "neighbours_ms,sweeps_ms,assembly_ms,solve_ms,setup_ms,iterations,"
                      "bytes_per_particle_containers,bytes_per_particle_rss,"
                      "simulated_s,steps,wall_s\n");
    auto line = [&](const char* kind, const Row& r, double simulated, int steps, double wall)
    {
        std::fprintf(
            out,
            "%s,%s,%zu,%zu,%d,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%d,%.6g\n",
            kind, solver.c_str(), r.fluid, r.particles, r.threads, 1e3 * r.perStep,
            1e3 * r.perStepMin, 1e3 * r.neighbours, 1e3 * r.sweeps, 1e3 * r.assembly, 1e3 * r.solve,
            1e3 * r.setup, r.iterations, r.bytesPerParticle, r.rssPerParticle, simulated, steps,
            wall);
    };
    for (const Row& r : rows)
        line("steps", r, 0, 0, 0);
    if (endRun)
        line("endTime", *endRun, endSimulated, endSteps, endWall);
    const bool ok = std::fflush(out) == 0 && !std::ferror(out);
    std::fclose(out);
    if (!ok)
        throw FatalError("cannot write " + tmp.string());
    fs::rename(tmp, file);
}

} // namespace

int isph::programMain(int argc, char* argv[])
{
    // As every program: passive waiting unless OMP_WAIT_POLICY is set (so
    // OMP_WAIT_POLICY=active measures the spinning runtime).
    waitPassivelyUnlessAsked(argv);
    keepFreedMemory();
    try
    {
        const Options o = parse(argc, argv);
        const double baselineRss = peakRssBytes();
        std::vector<Row> rows;
        std::printf("isphBenchmark: %s, %d warm-up + %d timed steps from t = 0, median of %d\n",
                    o.caseDir.string().c_str(), o.warmup, o.steps, o.repeats);
        std::vector<double> sizes = o.sizes;
        std::sort(sizes.begin(), sizes.end()); // so that the peak RSS grows with the size
        std::string solverName;
        for (double size : sizes)
        {
            const Setup s = makeSetup(o, size);
            const PressureSolverControls& c = s.settings.pressureSolver;
            solverName =
                c.solver + (c.solver == "PCG" || c.solver == "EigenPCG" || c.solver == "PBiCGStab"
                                ? " " + c.preconditioner
                                : "");
            for (double threadCount : o.threads)
            {
                omp_set_num_threads(static_cast<int>(threadCount));
                std::vector<double> perStep, nb, sw, as, so, su, it, bytes;
                std::size_t particles = 0;
                for (int r = 0; r < o.repeats; ++r)
                {
                    const RunResult res = run(s, o.warmup, o.steps, 0);
                    if (!res.failure.empty())
                        throw FatalError("the run failed at " + std::to_string(size) +
                                         " particles: " + res.failure);
                    const double n = std::max(res.steps, 1);
                    perStep.push_back(res.wall / n);
                    nb.push_back(res.times.neighbours / n);
                    sw.push_back(res.times.sweeps / n);
                    as.push_back(res.times.assembly / n);
                    so.push_back(res.times.solve / n);
                    su.push_back(res.times.solveSetup / n);
                    it.push_back(static_cast<double>(res.iterations) / n);
                    bytes.push_back(res.bytes);
                    particles = res.particles;
                }
                Row row;
                row.fluid = s.fluid;
                row.particles = s.particles.size();
                row.threads = static_cast<int>(threadCount);
                row.perStep = median(perStep);
                row.perStepMin = *std::min_element(perStep.begin(), perStep.end());
                row.neighbours = median(nb);
                row.sweeps = median(sw);
                row.assembly = median(as);
                row.solve = median(so);
                row.setup = median(su);
                row.iterations = median(it);
                row.bytesPerParticle = median(bytes) / static_cast<double>(particles);
                row.rssPerParticle =
                    (peakRssBytes() - baselineRss) / static_cast<double>(row.particles);
                rows.push_back(row);
                std::fflush(stdout);
            }
        }

        std::printf("pressure solver: %s\n\n", solverName.c_str());
        std::printf("%8s %8s %3s | %9s %7s | %8s %8s %8s %8s %8s | %6s | %10s | %8s %8s\n", "fluid",
                    "total", "thr", "ms/step", "min", "neighb", "sweeps", "assembly", "solve",
                    "(setup)", "iters", "p-steps/s", "B/p cont", "B/p RSS");
        for (const Row& r : rows)
        {
            std::printf("%8zu %8zu %3d | %9.3f %7.3f | %8.3f %8.3f %8.3f %8.3f %8.3f | %6.1f | "
                        "%10.3g | %8.0f %8.0f\n",
                        r.fluid, r.particles, r.threads, 1e3 * r.perStep, 1e3 * r.perStepMin,
                        1e3 * r.neighbours, 1e3 * r.sweeps, 1e3 * r.assembly, 1e3 * r.solve,
                        1e3 * r.setup, r.iterations, static_cast<double>(r.particles) / r.perStep,
                        r.bytesPerParticle, r.rssPerParticle);
        }
        std::printf("\n(ms/step: wall clock per step, median over the repeats, min: the fastest "
                    "repeat;\n phases: medians; B/p cont: bytes per particle held by the solver's "
                    "containers at the\n end of a run; B/p RSS: growth of the process's peak "
                    "resident set (getrusage\n ru_maxrss) over its start, per particle, sizes "
                    "run in increasing order)\n");

        std::printf("\nCost-per-step exponent d log(time per step) / d log(total particles):\n");
        for (double threadCount : o.threads)
        {
            const Row* prev = nullptr;
            for (const Row& r : rows)
            {
                if (r.threads != static_cast<int>(threadCount))
                    continue;
                if (prev)
                    std::printf("  %d thread(s) %zu -> %zu: %.2f (N log N would give %.2f)\n",
                                r.threads, prev->particles, r.particles,
                                std::log(r.perStep / prev->perStep) /
                                    std::log(static_cast<double>(r.particles) /
                                             static_cast<double>(prev->particles)),
                                1 + std::log(std::log(static_cast<double>(r.particles)) /
                                             std::log(static_cast<double>(prev->particles))) /
                                        std::log(static_cast<double>(r.particles) /
                                                 static_cast<double>(prev->particles)));
                prev = &r;
            }
        }
        if (o.threads.size() > 1)
        {
            std::printf("\nSpeed-up %d vs %d threads (time per step ratio; total, solve):\n",
                        static_cast<int>(o.threads.back()), static_cast<int>(o.threads.front()));
            for (const Row& a : rows)
                for (const Row& b : rows)
                    if (a.particles == b.particles &&
                        a.threads == static_cast<int>(o.threads.front()) &&
                        b.threads == static_cast<int>(o.threads.back()))
                        std::printf("  %8zu particles: %.2f, %.2f\n", a.particles,
                                    a.perStep / b.perStep, a.solve / b.solve);
        }

        Row endRow;
        double endSimulated = 0, endWall = 0;
        int endSteps = 0;
        if (o.endTime > 0)
        {
            const int threadCount = static_cast<int>(o.threads.back());
            omp_set_num_threads(threadCount);
            const Setup s = makeSetup(o, sizes.front());
            const RunResult res = run(s, 0, 0, o.endTime);
            std::printf("\nDam break, %zu fluid particles, %d threads, t = 0 to %g s (no output): "
                        "%s%d steps, %.2f s wall, %.3f ms/step (neighbours %.3f, sweeps %.3f, "
                        "assembly %.3f, solve %.3f), %.1f iterations/step\n",
                        s.fluid, threadCount, res.simulated,
                        res.failure.empty() ? "" : ("FAILED " + res.failure + ", ").c_str(),
                        res.steps, res.wall, 1e3 * res.wall / std::max(res.steps, 1),
                        1e3 * res.times.neighbours / std::max(res.steps, 1),
                        1e3 * res.times.sweeps / std::max(res.steps, 1),
                        1e3 * res.times.assembly / std::max(res.steps, 1),
                        1e3 * res.times.solve / std::max(res.steps, 1),
                        static_cast<double>(res.iterations) / std::max(res.steps, 1));
            const double n = std::max(res.steps, 1);
            endRow.fluid = s.fluid;
            endRow.particles = s.particles.size();
            endRow.threads = threadCount;
            endRow.perStep = endRow.perStepMin = res.wall / n;
            endRow.neighbours = res.times.neighbours / n;
            endRow.sweeps = res.times.sweeps / n;
            endRow.assembly = res.times.assembly / n;
            endRow.solve = res.times.solve / n;
            endRow.setup = res.times.solveSetup / n;
            endRow.iterations = static_cast<double>(res.iterations) / n;
            endRow.bytesPerParticle = res.bytes / static_cast<double>(res.particles);
            endSimulated = res.simulated;
            endSteps = res.steps;
            endWall = res.wall;
            if (!res.failure.empty())
                throw FatalError("the run to -endTime failed: " + res.failure);
        }
        if (!o.csv.empty())
            writeCsv(o.csv, solverName, rows, o.endTime > 0 ? &endRow : nullptr, endSimulated,
                     endSteps, endWall);
        return 0;
    }
    catch (const std::exception& e)
    {
        std::cerr << "\n--> FOAM FATAL ERROR:\n" << e.what() << "\n" << std::endl;
        return 1;
    }
}
