// sampleRunup: the shoreline of a wave running up a beach at every selected
// time, its elevation R(t) above still water and the maximum run-up.
//   postProcessing/sampleRunup/runup.dat     t T x X R R/d
//   postProcessing/sampleRunup/maxRunup.dat  the largest R/d, when and where
// The shoreline is the most landward fluid particle (largest x) with at
// least minNeighbours fluid neighbours within radius (SurgeFront.hpp: lone
// drops and spray thrown up the beach have fewer and never lead); R is the
// height of its centre above the still-water level, so it is the elevation
// of the wet beach under the shoreline plus about dx/2.
// T = t sqrt(g/d), X = (x - xOrigin)/d.
// Settings: system/sampleRunupDict (or the options of the same names)
//   depth 0.21; stillWaterLevel 0; xOrigin 0; minNeighbours 4; radius (2h);
//   referenceRunup 0.45;   // R/d to compare the maximum with (optional)
#include "case/Application.hpp"
#include "case/CaseDimension.hpp"
#include "case/CommandLine.hpp"
#include "case/PostProcessingSettings.hpp"
#include "core/AtomicFile.hpp"
#include "core/FatalError.hpp"
#include "io/ParticleFile.hpp"
#include "postProcessing/SurgeFront.hpp"

#include <cmath>
#include <iostream>
#include <sstream>

using namespace isph;

namespace
{
const char* const dictFile = "system/sampleRunupDict";
}

int isph::programMain(int argc, char* argv[])
{
    CommandLine args("sampleRunup",
                     "Finds the shoreline (the most landward fluid particle with at least "
                     "minNeighbours fluid neighbours) of each selected time, its elevation R "
                     "above still water and the maximum run-up; writes "
                     "postProcessing/sampleRunup/runup.dat and maxRunup.dat.");
    args.addTimeOptions();
    UtilitySettings::addDictOption(args, dictFile);
    args.addOption("depth", "d",
                   "Still-water depth d (m): R/d, X = (x - xOrigin)/d, T = t sqrt(g/d)");
    args.addOption("stillWaterLevel", "y", "y of the still-water surface (default 0)");
    args.addOption("xOrigin", "x", "x at X = 0, e.g. the initial shoreline (default 0)");
    args.addOption("minNeighbours", "k", "Fluid neighbours a shoreline particle needs (default 4)");
    args.addOption("radius", "length", "Neighbour radius (default the kernel radius 2h)");
    args.addOption("referenceRunup", "R/d", "Measured maximum run-up R/d to compare with");
    return runApplication(
        args, argc, argv,
        [&]
        {
            const UtilitySettings settings(args, dictFile,
                                           {"depth", "stillWaterLevel", "xOrigin", "minNeighbours",
                                            "radius", "referenceRunup"},
                                           std::cerr);
            const CaseConstants constants = readCaseConstants(args.caseDir());
            const double d = settings.number("depth");
            const double level = settings.number("stillWaterLevel", 0);
            const double xOrigin = settings.number("xOrigin", 0);
            const double minNeighbours = settings.number("minNeighbours", 4);
            if (!(d > 0))
                throw FatalError("depth: the still-water depth must be positive");
            if (minNeighbours < 0 || minNeighbours != std::floor(minNeighbours))
                throw FatalError("minNeighbours: expected a whole number >= 0");
            const double timeScale = std::sqrt(constants.g / d);

            std::ostringstream table;
            table.precision(8);
            double best = -1e300, bestT = 0, bestX = 0, radiusUsed = 0;
            std::size_t n = 0;
            for (const TimeDirectory& t : args.selectedTimes())
            {
                const ParticleFile f = readParticleFile(t.particleFile());
                SurgeFrontOptions opt;
                opt.radius = settings.number("radius", 2 * constants.smoothingLengthRatio *
                                                           f.particles.spacing);
                opt.minNeighbours = int(minNeighbours);
                opt.offset = 0;
                radiusUsed = opt.radius;
                const SurgeFront shore = findSurgeFront(f.particles, opt);
                if (!shore.found)
                {
                    std::cout << "Time = " << t.name << ": no fluid particle qualifies, skipped\n";
                    continue;
                }
                const double x = f.particles.position[shore.index][0];
                const double R = f.particles.position[shore.index][dim - 1] - level;
                const double T = t.value * timeScale;
                table << t.value << ' ' << T << ' ' << x << ' ' << (x - xOrigin) / d << ' ' << R
                      << ' ' << R / d << '\n';
                ++n;
                if (R > best)
                {
                    best = R;
                    bestT = T;
                    bestX = x;
                }
                std::cout << "Time = " << t.name << " (T = " << T
                          << "): shoreline x/d = " << (x - xOrigin) / d << ", R/d = " << R / d
                          << "\n";
            }
            if (n == 0)
                throw FatalError("no selected time has a fluid particle with enough neighbours");

            const auto outDir = args.caseDir() / "postProcessing/sampleRunup";
            std::ostringstream head;
            head.precision(6);
            head << "# sampleRunup: shoreline = the largest-x fluid particle with >= "
                 << int(minNeighbours) << " fluid neighbours within " << radiusUsed << " m\n"
                 << "# R = its centre's height above the still-water level y = " << level
                 << " m; d = " << d << " m; T = t sqrt(g/d), X = (x - " << xOrigin << ")/d\n"
                 << "# t[s] T x[m] X R[m] R/d\n";
            writeFileAtomically(outDir / "runup.dat", head.str() + table.str());

            std::ostringstream m;
            m.precision(6);
            m << "# sampleRunup: maximum run-up over the " << n << " selected times\n"
              << "# R/d T X";
            const bool hasRef = settings.found("referenceRunup");
            const double ref = settings.number("referenceRunup", NAN);
            m << (hasRef ? " R/d_ref |dR/d|\n" : "\n");
            m << best / d << ' ' << bestT << ' ' << (bestX - xOrigin) / d;
            if (hasRef)
                m << ' ' << ref << ' ' << std::abs(best / d - ref);
            m << '\n';
            writeFileAtomically(outDir / "maxRunup.dat", m.str());
            std::cout << "\nMaximum run-up R/d = " << best / d << " at T = " << bestT
                      << ", x/d = " << (bestX - xOrigin) / d;
            if (hasRef)
                std::cout << " (reference " << ref << ", |difference| " << std::abs(best / d - ref)
                          << ")";
            std::cout << "\nWrote " << (outDir / "runup.dat").string() << " and "
                      << (outDir / "maxRunup.dat").string() << "\n\nEnd\n";
        });
}
