// sampleLeadingEdge: the dam break's surge front at every selected time, and
// its comparison with Martin & Moyce's measurements.
//   postProcessing/sampleLeadingEdge/leadingEdge.dat            t x T Z
//   postProcessing/sampleLeadingEdge/leadingEdgeComparison.dat  series T_exp Z_exp Z_sim |dZ|
//   postProcessing/sampleLeadingEdge/leadingEdgeErrors.dat      mean and max |dZ| per series
// The front is the largest x of the fluid's main body (SurgeFront.hpp).
// The comparison is always made in Martin & Moyce's normalisation
// T = n t sqrt(g/a), without any time shift.
#include "case/Application.hpp"
#include "case/CaseDimension.hpp"
#include "case/CommandLine.hpp"
#include "case/PostProcessingSettings.hpp"
#include "core/AtomicFile.hpp"
#include "core/FatalError.hpp"
#include "io/CsvTable.hpp"
#include "io/ParticleFile.hpp"
#include "postProcessing/Normalisation.hpp"
#include "postProcessing/SeriesComparison.hpp"
#include "postProcessing/SurgeFront.hpp"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <set>
#include <sstream>

using namespace isph;

namespace
{

const char* const dictFile = "system/sampleLeadingEdgeDict";

std::vector<ReferencePoint> readReference(const std::filesystem::path& file)
{
    const CsvTable table = readCsvTable(file);
    const std::size_t cT = table.column("T");
    const std::size_t cZ = table.column("Z");
    const bool hasSeries = !table.columns.empty() && [&]
    {
        for (const auto& c : table.columns)
            if (c == "series")
                return true;
        return false;
    }();
    const std::size_t cS = hasSeries ? table.column("series") : 0;
    std::vector<ReferencePoint> points;
    for (const auto& row : table.rows)
        points.push_back({hasSeries ? int(std::lround(row[cS])) : 1, row[cT], row[cZ]});
    return points;
}

void printStatistics(std::ostream& out, const std::string& label, const ErrorStatistics& s)
{
    out << "  " << std::left << std::setw(24) << label << std::right << " points " << std::setw(3)
        << s.count << "  mean |Z - Z_exp| " << std::setw(8) << s.mean << "  max " << std::setw(8)
        << s.max << "\n";
}

} // namespace

int isph::programMain(int argc, char* argv[])
{
    CommandLine args("sampleLeadingEdge",
                     "Finds the surge front (largest x of the fluid's main body) of each selected "
                     "time, writes postProcessing/sampleLeadingEdge/leadingEdge.dat and, with a "
                     "reference (Martin & Moyce's CSV: series,T,Z), the comparison with it.");
    args.addTimeOptions();
    UtilitySettings::addDictOption(args, dictFile);
    args.addOption("a", "length", "Initial column width a (m)");
    args.addOption("H", "length", "Initial column height H (m)");
    args.addOption("g", "value", "Gravity (m/s^2); default |value| of constant/g");
    args.addOption("minNeighbours", "k", "Fluid neighbours a main-body particle needs (default 4)");
    args.addOption("radius", "length", "Neighbour radius (default the kernel radius 2h)");
    args.addOption("lineZ", "z",
                   "3D: the front on the line along x at this z (default: across the whole width)");
    args.addOption("lineWidth", "length", "3D: the width of that line's strip (default 2 dx)");
    args.addOption("frontOffset", "length",
                   "Added to the leading particle's x (default dx/2: its leading edge)");
    args.addOption("normalisation", "paper|martinMoyce",
                   "T column of leadingEdge.dat: paper T = t sqrt(g/a) or martinMoyce "
                   "T = n t sqrt(g/a), n = sqrt(H/a) (default martinMoyce)");
    args.addOption("reference", "file", "Martin & Moyce CSV (series,T,Z), relative to the case");
    args.addOption("compareUpTo", "T",
                   "Also report the errors over the reference points with T <= this "
                   "(Martin & Moyce's T)");
    return runApplication(
        args, argc, argv,
        [&]
        {
            const UtilitySettings settings(args, dictFile,
                                           {"a", "H", "g", "minNeighbours", "radius", "frontOffset",
                                            "lineZ", "lineWidth", "normalisation", "reference",
                                            "compareUpTo"},
                                           std::cerr);
            const CaseConstants constants = readCaseConstants(args.caseDir());
            DamBreakScales scales;
            scales.a = settings.number("a");
            scales.H = settings.number("H");
            scales.g = settings.number("g", constants.g);
            scales.rho = constants.rho;
            if (!(scales.a > 0) || !(scales.H > 0) || !(scales.g > 0))
                throw FatalError("a, H and g must be positive");
            const std::string normName = settings.word("normalisation", "martinMoyce");
            if (normName != "paper" && normName != "martinMoyce")
                throw FatalError("normalisation '" + normName + "': expected paper or martinMoyce");
            const TimeNormalisation norm =
                normName == "paper" ? TimeNormalisation::paper : TimeNormalisation::martinMoyce;
            const double minNeighbours = settings.number("minNeighbours", 4);
            if (minNeighbours < 0 || minNeighbours != std::floor(minNeighbours))
                throw FatalError("minNeighbours: expected a whole number >= 0");

            std::vector<double> times, xs, TmmSim, Zsim;
            double radiusUsed = 0, offsetUsed = 0;
            std::string lineText = dim == 3 ? ", across the whole width" : "";
            std::ostringstream table;
            table.precision(8);
            for (const TimeDirectory& t : args.selectedTimes())
            {
                const ParticleFile f = readParticleFile(t.particleFile());
                const scalar dx = f.particles.spacing;
                SurgeFrontOptions opt;
                opt.radius = settings.number("radius", 2 * constants.smoothingLengthRatio * dx);
                opt.minNeighbours = int(minNeighbours);
                opt.offset = settings.number("frontOffset", 0.5 * dx);
                opt.lineZ = settings.number("lineZ", std::numeric_limits<double>::quiet_NaN());
                opt.lineWidth = settings.number("lineWidth", 2 * dx);
                if (dim == 3 && !std::isnan(opt.lineZ))
                {
                    std::ostringstream line;
                    line << ", on the line z = " << opt.lineZ << " (a strip " << opt.lineWidth
                         << " m wide)";
                    lineText = line.str();
                }
                radiusUsed = opt.radius;
                offsetUsed = opt.offset;
                const SurgeFront front = findSurgeFront(f.particles, opt);
                if (!front.found)
                {
                    std::cout << "Time = " << t.name << ": no main-body fluid particle, skipped\n";
                    continue;
                }
                const double T = scales.time(t.value, norm);
                const double Z = scales.frontZ(front.x);
                table << t.value << ' ' << front.x << ' ' << T << ' ' << Z << '\n';
                times.push_back(t.value);
                xs.push_back(front.x);
                TmmSim.push_back(scales.martinMoyceTime(t.value));
                Zsim.push_back(Z);
                std::cout << "Time = " << t.name << ": front x = " << front.x << " m, Z = " << Z
                          << ", T = " << T << "; " << front.mainBody << " of " << front.fluid
                          << " fluid particles in the main body\n";
            }
            if (times.empty())
                throw FatalError("no selected time has a main-body fluid particle");

            const auto outDir = args.caseDir() / "postProcessing/sampleLeadingEdge";
            std::ostringstream head;
            head.precision(6);
            head << "# sampleLeadingEdge: surge front of the dam break\n"
                 << "# x: largest x of the fluid particles with >= " << int(minNeighbours)
                 << " fluid neighbours within " << radiusUsed << " m, plus " << offsetUsed
                 << " m (the particle's leading edge)" << lineText << "\n"
                 << "# a = " << scales.a << " m, H = " << scales.H << " m, g = " << scales.g
                 << " m/s^2, n = sqrt(H/a) = " << scales.n() << "\n"
                 << "# normalisation " << normalisationName(norm) << ": "
                 << normalisationFormula(norm) << "; Z = x/a\n"
                 << "# t[s] x[m] T Z\n";
            writeFileAtomically(outDir / "leadingEdge.dat", head.str() + table.str());
            std::cout << "\nWrote " << (outDir / "leadingEdge.dat").string() << "\n";

            if (!settings.found("reference"))
            {
                std::cout << "\nEnd\n";
                return;
            }
            std::filesystem::path ref =
                args.optionFound("reference")
                    ? args.option<std::filesystem::path>("reference")
                    : std::filesystem::path(settings.dict().get<std::string>("reference"));
            if (ref.is_relative())
                ref = args.caseDir() / ref;
            const std::vector<ReferencePoint> reference = readReference(ref);
            const std::vector<ComparedPoint> compared =
                compareWithReference(TmmSim, Zsim, reference);

            std::ostringstream cmp;
            cmp.precision(8);
            cmp << "# sampleLeadingEdge: front compared with " << ref.string() << "\n"
                << "# Martin & Moyce normalisation: T = n t sqrt(g/a), n = sqrt(H/a) = "
                << scales.n() << "; Z = x/a; no time shift\n"
                << "# Z_sim interpolated linearly in T between written times; reference points "
                   "outside the simulated range ["
                << TmmSim.front() << ", " << TmmSim.back() << "] left out\n"
                << "# series T_exp Z_exp Z_sim |dZ|\n";
            for (const ComparedPoint& p : compared)
                cmp << p.series << ' ' << p.x << ' ' << p.reference << ' ' << p.computed << ' '
                    << p.absError << '\n';
            writeFileAtomically(outDir / "leadingEdgeComparison.dat", cmp.str());

            std::set<int> seriesIds;
            for (const ReferencePoint& r : reference)
                seriesIds.insert(r.series);
            const bool limited = settings.found("compareUpTo");
            const double upTo =
                settings.number("compareUpTo", std::numeric_limits<double>::infinity());
            // The label of the compared range in the tables: "all" or "T<=3".
            std::ostringstream rangeLabel;
            if (limited)
                rangeLabel << "T<=" << upTo;
            else
                rangeLabel << "all";
            std::ostringstream err;
            err.precision(6);
            err << "# sampleLeadingEdge: |Z - Z_exp| over the reference points inside the "
                   "simulated range (Martin & Moyce's T, no time shift)\n"
                << "# range series points mean max\n";
            std::cout << "\nFront against " << ref.string()
                      << " (T = n t sqrt(g/a), no time shift):\n";
            std::cout.precision(4);
            auto report = [&](const std::string& range, double Tmax)
            {
                for (const int s : seriesIds)
                {
                    const ErrorStatistics e = errorStatistics(compared, s, Tmax);
                    err << range << ' ' << s << ' ' << e.count << ' ' << e.mean << ' ' << e.max
                        << '\n';
                    printStatistics(std::cout, "series " + std::to_string(s) + ", " + range, e);
                }
                const ErrorStatistics e = errorStatistics(compared, 0, Tmax);
                err << range << " all " << e.count << ' ' << e.mean << ' ' << e.max << '\n';
                printStatistics(std::cout, "all, " + range, e);
            };
            report("all", std::numeric_limits<double>::infinity());
            if (limited)
                report(rangeLabel.str(), upTo);
            // Beside the unshifted comparison, for the reader: the delay of
            // the measurement that fits best (Martin & Moyce's column was
            // not released instantaneously) and the errors with it.
            {
                ErrorStatistics shifted;
                const double delay = bestDelay(TmmSim, Zsim, reference, upTo, 1.0, 0.005, shifted);
                err << "# with the best delay of the measurement, " << delay << " in T (T_exp - "
                    << delay << " compared; for information, not the comparison above)\n"
                    << "delayed" << rangeLabel.str() << " all " << shifted.count << ' '
                    << shifted.mean << ' ' << shifted.max << '\n';
                std::cout << "\nFor information only: delaying the measurement by dT = " << delay
                          << " (the best fit in [0, 1]) gives, " << rangeLabel.str() << ":\n";
                printStatistics(std::cout, "all, delayed", shifted);
            }
            writeFileAtomically(outDir / "leadingEdgeErrors.dat", err.str());
            std::cout << "\nWrote " << (outDir / "leadingEdgeComparison.dat").string() << " and "
                      << (outDir / "leadingEdgeErrors.dat").string() << "\n\nEnd\n";
        });
}
