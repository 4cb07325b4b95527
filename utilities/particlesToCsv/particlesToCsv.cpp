// particlesToCsv: the particles of the selected times as CSV tables, for
// gnuplot, spreadsheets and quick checks without ParaView.
//   postProcessing/particlesToCsv/<time>.csv: id,type,x,y[,z],Ux,Uy[,Uz],p,rho,freeSurface[,extras]
#include "case/Application.hpp"
#include "case/CaseDimension.hpp"
#include "case/CommandLine.hpp"
#include "core/AtomicFile.hpp"
#include "io/ParticleFile.hpp"

#include <iostream>
#include <sstream>

using namespace isph;

int isph::programMain(int argc, char* argv[])
{
    CommandLine args("particlesToCsv", "Writes the particles of each selected time as a CSV table "
                                       "under postProcessing/particlesToCsv/.");
    args.addTimeOptions();
    args.addBoolOption("fluidOnly", "write fluid particles only");
    return runApplication(
        args, argc, argv,
        [&]
        {
            const bool fluidOnly = args.optionFound("fluidOnly");
            const char* axes = "xyz";
            for (const TimeDirectory& t : args.selectedTimes())
            {
                const ParticleFile f = readParticleFile(t.particleFile());
                const ParticleSet& p = f.particles;
                std::ostringstream out;
                out.precision(10);
                out << "id,type";
                for (int d = 0; d < dim; ++d)
                    out << ',' << axes[d];
                for (int d = 0; d < dim; ++d)
                    out << ",U" << axes[d];
                out << ",p,rho,freeSurface";
                for (const auto& e : f.extraScalars)
                    out << ',' << e.first;
                out << '\n';
                for (std::size_t i = 0; i < p.size(); ++i)
                {
                    if (fluidOnly && !isFluid(p.type[i]))
                        continue;
                    out << p.id[i] << ',' << int(p.type[i]);
                    for (int d = 0; d < dim; ++d)
                        out << ',' << p.position[i][d];
                    for (int d = 0; d < dim; ++d)
                        out << ',' << p.velocity[i][d];
                    out << ',' << p.pressure[i] << ',' << p.density[i] << ','
                        << int(p.freeSurface[i]);
                    for (const auto& e : f.extraScalars)
                        out << ',' << e.second[i];
                    out << '\n';
                }
                const auto file =
                    args.caseDir() / "postProcessing/particlesToCsv" / (t.name + ".csv");
                writeFileAtomically(file, out.str());
                std::cout << "Time = " << t.name << ": wrote " << file.string() << "\n";
            }
            std::cout << "\nEnd\n";
        });
}
