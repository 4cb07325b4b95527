// sampleSurface: free-surface profiles eta(x) at fixed stations for every
// selected time, optionally compared with reference profiles.
//   postProcessing/sampleSurface/<time>/surface.dat: x eta X E wet
//   postProcessing/sampleSurface/<time>/surfaceComparison.dat (with a
//     reference for that time): X_ref E_ref E_sim |dE|, RMS and max in the header
// X = (x - xOrigin)/L, E = (eta - datum)/L; the shoreline (the largest x of
// the fluid's main body, as sampleLeadingEdge) is in each header.
// Settings: system/sampleSurfaceDict
//   stations   { type uniform; start 0; end 8; n 81; }   or
//   stations   { type list; points (0.5 1 2 4); }
//   lengthScale 1; xOrigin 0; datum 0;                   // normalisation
//   columnWidth, maxGap, surfaceOffset                  // column walk (optional)
//   references { any { time 0.2; file "validation/eta_0.2.csv"; } }   // CSV X,E
//     (columns named x and eta, or xColumn and etaColumn, e.g. x_over_d)
#include "case/Application.hpp"
#include "case/CaseDimension.hpp"
#include "case/CommandLine.hpp"
#include "case/PostProcessingSettings.hpp"
#include "core/AtomicFile.hpp"
#include "core/FatalError.hpp"
#include "io/CsvTable.hpp"
#include "io/ParticleFile.hpp"
#include "postProcessing/SeriesComparison.hpp"
#include "postProcessing/SurfaceProfile.hpp"
#include "postProcessing/SurgeFront.hpp"

#include <cmath>
#include <iostream>
#include <sstream>

using namespace isph;

namespace
{

const char* const dictFile = "system/sampleSurfaceDict";

struct Reference
{
    double time = 0;
    std::filesystem::path file;
    std::vector<ReferencePoint> points;
};

std::vector<scalar> readStations(const UtilitySettings& settings)
{
    if (!settings.hasDict() || !settings.dict().isDict("stations"))
        throw FatalError(std::string("sampleSurface needs a 'stations' sub-dictionary in ") +
                         (settings.hasDict() ? settings.dictName() : std::string(dictFile)) +
                         " (type uniform; start; end; n; or type list; points (...);)");
    const Dictionary& s = settings.dict().subDict("stations");
    const std::string type = s.getWord("type", {"uniform", "list"});
    if (type == "uniform")
    {
        s.warnUnknownKeywords({"type", "start", "end", "n"}, std::cerr);
        const int n = s.get<int>("n");
        if (n < 1)
            throw FatalError(s.location("n") + ": keyword 'n': expected at least 1 station");
        return uniformStations(s.get<double>("start"), s.get<double>("end"), n);
    }
    s.warnUnknownKeywords({"type", "points"}, std::cerr);
    std::vector<scalar> x = s.get<std::vector<double>>("points");
    if (x.empty())
        throw FatalError(s.location("points") + ": keyword 'points': expected at least one x");
    return x;
}

std::vector<Reference> readReferences(const UtilitySettings& settings,
                                      const std::filesystem::path& caseDir)
{
    std::vector<Reference> refs;
    if (!settings.hasDict() || !settings.dict().found("references"))
        return refs;
    const Dictionary& r = settings.dict().subDict("references");
    for (const std::string& k : r.keywords())
    {
        const Dictionary& e = r.subDict(k);
        e.warnUnknownKeywords({"time", "file", "xColumn", "etaColumn"}, std::cerr);
        Reference ref;
        ref.time = e.get<double>("time");
        ref.file = e.get<std::string>("file");
        if (ref.file.is_relative())
            ref.file = caseDir / ref.file;
        const CsvTable t = readCsvTable(ref.file);
        const std::size_t cx =
            t.columns.empty() ? 0 : t.column(e.getOrDefault<std::string>("xColumn", "x"));
        const std::size_t ce =
            t.columns.empty() ? 1 : t.column(e.getOrDefault<std::string>("etaColumn", "eta"));
        for (const auto& row : t.rows)
            ref.points.push_back({1, row.at(cx), row.at(ce)});
        refs.push_back(std::move(ref));
    }
    return refs;
}

} // namespace

int isph::programMain(int argc, char* argv[])
{
    CommandLine args("sampleSurface",
                     "Samples the free surface eta(x) at the stations of "
                     "system/sampleSurfaceDict for each selected time, writes "
                     "postProcessing/sampleSurface/<time>/surface.dat and compares with "
                     "reference profiles (CSV x,eta in the normalised X, E) if given.");
    args.addTimeOptions();
    UtilitySettings::addDictOption(args, dictFile);
    args.addOption("lengthScale", "L",
                   "Normalisation length: X = (x - xOrigin)/L, E = (eta - datum)/L");
    args.addOption("xOrigin", "x", "x at X = 0 (default 0)");
    args.addOption("datum", "y", "eta at E = 0 (default 0)");
    args.addOption("columnWidth", "length", "Width of a station's column (default 2 dx)");
    args.addOption("maxGap", "length", "Largest vertical gap inside a column (default 2h)");
    args.addOption("surfaceOffset", "length",
                   "eta = top particle's y + this (default dx/2: the particle's upper edge, so "
                   "that still water of depth d reads d)");
    args.addOption("minNeighbours", "k", "Main-body neighbours for the shoreline (default 4)");
    args.addOption("stationZ", "z",
                   "3D: the stations' z, a line along x (default 0); a station's column is "
                   "the square of the column width round (x, z)");
    return runApplication(
        args, argc, argv,
        [&]
        {
            const UtilitySettings settings(args, dictFile,
                                           {"stations", "lengthScale", "xOrigin", "datum",
                                            "columnWidth", "maxGap", "surfaceOffset",
                                            "minNeighbours", "references", "stationZ"},
                                           std::cerr);
            const CaseConstants constants = readCaseConstants(args.caseDir());
            const std::vector<scalar> stations = readStations(settings);
            ProfileNormalisation norm;
            norm.length = settings.number("lengthScale", 1);
            norm.xOrigin = settings.number("xOrigin", 0);
            norm.datum = settings.number("datum", 0);
            if (!(norm.length > 0))
                throw FatalError("lengthScale must be positive");
            const std::vector<Reference> refs = readReferences(settings, args.caseDir());

            for (const TimeDirectory& t : args.selectedTimes())
            {
                const ParticleFile f = readParticleFile(t.particleFile());
                const scalar dx = f.particles.spacing;
                ColumnOptions opt;
                opt.columnWidth = settings.number("columnWidth", 2 * dx);
                opt.maxGap = settings.number("maxGap", 2 * constants.smoothingLengthRatio * dx);
                opt.surfaceOffset = settings.number("surfaceOffset", 0.5 * dx);
                opt.stationZ = settings.number("stationZ", 0);
                const std::vector<scalar> eta = surfaceProfile(f.particles, stations, opt);

                SurgeFrontOptions fo;
                fo.radius = 2 * constants.smoothingLengthRatio * dx;
                fo.minNeighbours = int(settings.number("minNeighbours", 4));
                fo.offset = 0.5 * dx;
                const SurgeFront shore = findSurgeFront(f.particles, fo);

                std::ostringstream out;
                out.precision(8);
                out << "# sampleSurface: free surface at time " << t.name << "\n"
                    << "# eta: top of the water column standing on the station's strip "
                       "(width "
                    << opt.columnWidth << " m, gaps <= " << opt.maxGap << " m) + "
                    << opt.surfaceOffset << " m; NaN where dry\n"
                    << "# X = (x - " << norm.xOrigin << ")/" << norm.length << ", E = (eta - "
                    << norm.datum << ")/" << norm.length << "\n"
                    << "# shoreline x = " << (shore.found ? shore.x : NAN)
                    << " m, X = " << (shore.found ? norm.X(shore.x) : NAN) << "\n"
                    << "# x[m] eta[m] X E wet\n";
                std::vector<scalar> X, E;
                std::size_t wet = 0;
                for (std::size_t k = 0; k < stations.size(); ++k)
                {
                    const bool isWet = !std::isnan(eta[k]);
                    wet += isWet;
                    X.push_back(norm.X(stations[k]));
                    E.push_back(isWet ? norm.E(eta[k]) : NAN);
                    out << stations[k] << ' ' << (isWet ? eta[k] : NAN) << ' ' << X.back() << ' '
                        << E.back() << ' ' << int(isWet) << '\n';
                }
                const auto dir = args.caseDir() / "postProcessing/sampleSurface" / t.name;
                writeFileAtomically(dir / "surface.dat", out.str());
                std::cout << "Time = " << t.name << ": " << wet << " of " << stations.size()
                          << " stations wet, shoreline x = " << shore.x << " m\n";

                for (const Reference& ref : refs)
                {
                    if (std::abs(ref.time - t.value) > 1e-9 * std::max(1.0, std::abs(t.value)))
                        continue;
                    // Interpolation needs increasing X: the stations are
                    // taken in the order given, so sort a copy.
                    std::vector<std::size_t> order(X.size());
                    for (std::size_t k = 0; k < order.size(); ++k)
                        order[k] = k;
                    std::sort(order.begin(), order.end(),
                              [&](std::size_t i, std::size_t j) { return X[i] < X[j]; });
                    std::vector<scalar> Xs, Es;
                    for (const std::size_t k : order)
                    {
                        Xs.push_back(X[k]);
                        Es.push_back(E[k]);
                    }
                    const auto cmp = compareWithReference(Xs, Es, ref.points);
                    const ErrorStatistics s = errorStatistics(cmp);
                    std::ostringstream c;
                    c.precision(8);
                    c << "# sampleSurface: profile at time " << t.name << " against "
                      << ref.file.string() << "\n"
                      << "# points " << s.count << ", RMS |dE| " << s.rms << ", max |dE| " << s.max
                      << " (reference points outside the wet sampled range left out)\n"
                      << "# X_ref E_ref E_sim |dE|\n";
                    for (const ComparedPoint& p : cmp)
                        c << p.x << ' ' << p.reference << ' ' << p.computed << ' ' << p.absError
                          << '\n';
                    writeFileAtomically(dir / "surfaceComparison.dat", c.str());
                    std::cout << "    against " << ref.file.string() << ": " << s.count
                              << " points, RMS error " << s.rms << ", max " << s.max << "\n";
                }
            }
            std::cout << "\nEnd\n";
        });
}
