// dynamicPressure: the pressure of each selected time split into its
// hydrostatic part rho g (eta - y), eta the local free surface above the
// particle, and the dynamic rest p - rho g (eta - y).
//   <time>/particles.vtp gets the point arrays p_hydrostatic, p_dynamic and,
//     divided by rho g a, p_hydrostatic_rga, p_dynamic_rga, p_rga (the
//     solver's arrays are kept as they are; a re-run replaces these five);
//   postProcessing/dynamicPressure/summary.dat: one line per time.
#include "postProcessing/DynamicPressure.hpp"
#include "case/Application.hpp"
#include "case/CaseDimension.hpp"
#include "case/CommandLine.hpp"
#include "case/PostProcessingSettings.hpp"
#include "core/AtomicFile.hpp"
#include "core/FatalError.hpp"
#include "io/ParticleFile.hpp"
#include "postProcessing/Normalisation.hpp"

#include <cmath>
#include <iostream>
#include <sstream>

using namespace isph;

namespace
{

const char* const dictFile = "system/dynamicPressureDict";

WriteFormat caseWriteFormat(const std::filesystem::path& caseDir)
{
    const auto file = caseDir / "system/controlDict";
    if (!std::filesystem::exists(file))
        return WriteFormat::binary;
    const Dictionary d = Dictionary::readFile(file);
    return d.getWordOrDefault("writeFormat", {"ascii", "binary"}, "binary") == "ascii"
               ? WriteFormat::ascii
               : WriteFormat::binary;
}

} // namespace

int isph::programMain(int argc, char* argv[])
{
    CommandLine args("dynamicPressure",
                     "Splits the pressure of each selected time into hydrostatic and dynamic "
                     "parts, adds them (and p, both parts over rho g a) as point arrays to "
                     "<time>/particles.vtp and writes postProcessing/dynamicPressure/summary.dat.");
    args.addTimeOptions();
    UtilitySettings::addDictOption(args, dictFile);
    args.addOption("a", "length", "Pressure scale length: arrays *_rga are p/(rho g a) (m)");
    args.addOption("rho", "value", "Density (default constant/physicalProperties)");
    args.addOption("g", "value", "Gravity (m/s^2; default |value| of constant/g)");
    args.addOption("columnWidth", "length", "Width of a particle's column (default 2 dx)");
    args.addOption("maxGap", "length",
                   "Largest vertical gap inside a column (default the kernel radius 2h)");
    args.addOption("surfaceOffset", "length",
                   "eta = top particle's y + this (default 0: the solver's p = 0 sits on the "
                   "free-surface particles' centres)");
    args.addOption("damSiteX", "x", "The 'dam site' region is x <= this (default a)");
    args.addOption("probeX", "x", "Bed pressure probe centre x (default 0: the back wall)");
    args.addOption("probeY", "y", "Bed pressure probe centre y (default 0: the bed)");
    args.addOption("probeRadius", "length", "Probe radius (default 3 dx)");
    return runApplication(
        args, argc, argv,
        [&]
        {
            const UtilitySettings settings(args, dictFile,
                                           {"a", "rho", "g", "columnWidth", "maxGap",
                                            "surfaceOffset", "damSiteX", "probeX", "probeY",
                                            "probeRadius"},
                                           std::cerr);
            const CaseConstants constants = readCaseConstants(args.caseDir());
            DamBreakScales scales;
            scales.a = settings.number("a");
            scales.rho = settings.number("rho", constants.rho);
            scales.g = settings.number("g", constants.g);
            if (!(scales.a > 0) || !(scales.rho > 0) || !(scales.g > 0))
                throw FatalError("a, rho and g must be positive");
            const double rga = scales.pressureScale();
            const double damSiteX = settings.number("damSiteX", scales.a);
            const WriteFormat format = caseWriteFormat(args.caseDir());

            std::ostringstream table;
            table.precision(8);
            std::string optionsText;
            for (const TimeDirectory& t : args.selectedTimes())
            {
                ParticleFile f = readParticleFile(t.particleFile());
                const ParticleSet& p = f.particles;
                const scalar dx = p.spacing;
                ColumnOptions opt;
                opt.columnWidth = settings.number("columnWidth", 2 * dx);
                opt.maxGap = settings.number("maxGap", 2 * constants.smoothingLengthRatio * dx);
                opt.surfaceOffset = settings.number("surfaceOffset", 0);
                const PressureDecomposition d = decomposePressure(p, scales.rho, scales.g, opt);

                auto scaled = [&](const std::vector<scalar>& v)
                {
                    std::vector<double> out(v.size());
                    for (std::size_t i = 0; i < v.size(); ++i)
                        out[i] = v[i] / rga;
                    return out;
                };
                f.extraScalars["p_hydrostatic"] = d.hydrostatic;
                f.extraScalars["p_dynamic"] = d.dynamic;
                f.extraScalars["p_hydrostatic_rga"] = scaled(d.hydrostatic);
                f.extraScalars["p_dynamic_rga"] = scaled(d.dynamic);
                f.extraScalars["p_rga"] = scaled(p.pressure);
                writeParticleFile(t.particleFile(), f, format);

                const PressureSummary all = summarisePressure(p, d, -INFINITY, INFINITY);
                const PressureSummary dam = summarisePressure(p, d, -INFINITY, damSiteX);
                Vector probe = Vector::Zero();
                probe[0] = settings.number("probeX", 0);
                probe[dim - 1] = settings.number("probeY", 0);
                const double probeRadius = settings.number("probeRadius", 3 * dx);
                std::size_t probeCount = 0;
                const double pProbe = probeMean(p, p.pressure, probe, probeRadius, &probeCount);
                const double pHydProbe = probeMean(p, d.hydrostatic, probe, probeRadius);
                const double T = scales.paperTime(t.value);
                table << t.value << ' ' << T << ' ' << all.maxP << ' ' << all.maxP / rga << ' '
                      << all.maxDynamic << ' ' << all.minDynamic << ' ' << all.maxDynamic / rga
                      << ' ' << all.minDynamic / rga << ' ' << all.rmsDynamic / rga << ' '
                      << dam.rmsDynamic / rga << ' ' << pProbe / rga << ' ' << pHydProbe / rga
                      << '\n';
                std::ostringstream o;
                o << "column width " << opt.columnWidth << " m, max gap " << opt.maxGap
                  << " m, surface offset " << opt.surfaceOffset << " m; probe (" << probe[0] << ", "
                  << probe[1] << ") radius " << probeRadius << " m";
                optionsText = o.str();
                std::cout << "Time = " << t.name << " (T = t sqrt(g/a) = " << T
                          << "): max p/(rho g a) = " << all.maxP / rga
                          << ", p_dynamic/(rho g a) in [" << all.minDynamic / rga << ", "
                          << all.maxDynamic / rga << "], RMS " << all.rmsDynamic / rga
                          << " (x <= " << damSiteX << ": " << dam.rmsDynamic / rga
                          << "); bed probe p/(rho g a) = " << pProbe / rga << " over " << probeCount
                          << " particles\n";
            }

            std::ostringstream head;
            head.precision(6);
            head << "# dynamicPressure: p = p_hydrostatic + p_dynamic, p_hydrostatic = rho g "
                    "(eta - y), eta the top of the particle's connected column\n"
                 << "# " << optionsText << "\n"
                 << "# rho = " << scales.rho << " kg/m^3, g = " << scales.g
                 << " m/s^2, a = " << scales.a << " m, rho g a = " << rga
                 << " Pa; T = t sqrt(g/a) (paper)\n"
                 << "# statistics over the fluid particles; *_dam over x <= " << damSiteX
                 << " m; probe: mean over the fluid particles within the probe radius\n"
                 << "# t[s] T p_max[Pa] p_max/rga pdyn_max[Pa] pdyn_min[Pa] pdyn_max/rga "
                    "pdyn_min/rga pdyn_rms/rga pdyn_rms_dam/rga p_probe/rga p_hyd_probe/rga\n";
            const auto file = args.caseDir() / "postProcessing/dynamicPressure/summary.dat";
            writeFileAtomically(file, head.str() + table.str());
            std::cout << "\nWrote " << file.string() << "\n\nEnd\n";
        });
}
