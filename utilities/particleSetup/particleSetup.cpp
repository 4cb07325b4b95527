// particleSetup: builds a case's initial particles, 0/particles.vtp, from
// system/particleSetupDict (the geometry and the spacing), system/sphSchemes
// (h/dx, for the number of dummy layers), constant/physicalProperties (rho)
// and constant/g (for the hydrostatic pressure).  The geometry work is in
// libisph's setup/ module; this program only reads, writes and reports.
#include "case/CaseDimension.hpp"
#include "case/CommandLine.hpp"
#include "case/SetupSurfaces.hpp"
#include "core/FatalError.hpp"
#include "dictionary/Dictionary.hpp"
#include "io/ParticleFile.hpp"
#include "kernels/KernelModel.hpp"
#include "particles/ParticleSet.hpp"
#include "setup/ParticleGenerator.hpp"
#include "setup/ParticleSetupSpecReader.hpp"

#include <filesystem>
#include <iostream>
#include <sstream>

using namespace isph;
namespace fs = std::filesystem;

namespace
{
Dictionary readCaseDictionary(const fs::path& caseDir, const std::string& name)
{
    const fs::path file = caseDir / name;
    if (!fs::exists(file))
    {
        throw FatalError("cannot find " + file.string() + " (is " + caseDir.string() +
                         " a case folder?)");
    }
    return Dictionary::readFile(file);
}

WriteFormat readWriteFormat(const fs::path& caseDir)
{
    const fs::path file = caseDir / "system/controlDict";
    if (!fs::exists(file))
    {
        return WriteFormat::binary;
    }
    const Dictionary controlDict = Dictionary::readFile(file);
    return controlDict.getWordOrDefault("writeFormat", {"ascii", "binary"}, "binary") == "ascii"
               ? WriteFormat::ascii
               : WriteFormat::binary;
}

void printSummary(std::ostream& out, const ParticleSet& particles, const ParticleSetupSpec& spec,
                  double smoothingLengthRatio)
{
    Vector lo = particles.position.front();
    Vector hi = lo;
    for (const Vector& r : particles.position)
    {
        lo = lo.cwiseMin(r);
        hi = hi.cwiseMax(r);
    }
    const auto vec = [](const Vector& v)
    {
        std::ostringstream s;
        s << '(' << v[0];
        for (int d = 1; d < dim; ++d)
        {
            s << ' ' << v[d];
        }
        s << ')';
        return s.str();
    };
    out << "Particles\n"
        << "    fluid        " << particles.count(ParticleType::fluid) << '\n'
        << "    wall         " << particles.count(ParticleType::wall) << '\n'
        << "    dummy        " << particles.count(ParticleType::dummy) << '\n'
        << "    total        " << particles.size() << '\n'
        << "Spacing dx       " << spec.spacing << " m\n"
        << "Smoothing length h = " << smoothingLengthRatio
        << " dx = " << smoothingLengthRatio * spec.spacing << " m (support 2h)\n"
        << "Dummy layers     " << spec.dummyLayers << " (behind 1 wall layer)\n"
        << "Bounding box     " << vec(lo) << " - " << vec(hi) << '\n'
        << "Initial pressure "
        << (spec.hydrostaticPressure ? "hydrostatic, rho |g| (eta - y)" : "zero") << '\n';
}
} // namespace

int isph::programMain(int argc, char* argv[])
{
    try
    {
        CommandLine args(
            "particleSetup",
            "Builds the initial particles of a case, 0/particles.vtp: fluid on a "
            "lattice inside the fluid regions, wall and dummy layers behind the walls.");
        args.addDictionary("system/particleSetupDict",
                           "the particle spacing, the domain, the fluid regions and the walls");
        args.addDictionary("system/sphSchemes", "smoothingLengthRatio h/dx (dummy layers)");
        args.addDictionary("constant/physicalProperties", "rho");
        args.addDictionary("constant/g", "gravity, for the hydrostatic pressure");
        args.parse(argc, argv);
        const fs::path& caseDir = args.caseDir();
        printBanner(std::cout, args.programName(), caseDir, args.commandText());

        const Dictionary setupDict = readCaseDictionary(caseDir, "system/particleSetupDict");
        const Dictionary sphSchemes = readCaseDictionary(caseDir, "system/sphSchemes");
        const Dictionary physicalProperties =
            readCaseDictionary(caseDir, "constant/physicalProperties");
        const Dictionary gravity = readCaseDictionary(caseDir, "constant/g");
        const WriteFormat format = readWriteFormat(caseDir);

        ParticleSetupSpec spec =
            readParticleSetupSpec(setupDict, sphSchemes, physicalProperties, gravity, &std::cerr);
        readSetupSurfaces(spec, caseDir); // the STL files a 3D case names
        std::cout << "Generating particles from " << setupDict.fileName() << "\n\n";
        ParticleFile file;
        file.particles = generateParticles(spec, &std::cerr);
        file.time = 0;

        // The ratio the dummy layers were counted with (the reader's).
        printSummary(std::cout, file.particles, spec,
                     readKernelModel(sphSchemes).smoothingLengthRatio);

        const fs::path output = caseDir / "0" / "particles.vtp";
        fs::create_directories(output.parent_path());
        writeParticleFile(output, file, format);
        writeTimeSeriesIndex(caseDir, {{0.0, "0/particles.vtp"}});
        std::cout << "\nWrote " << output.string() << " ("
                  << (format == WriteFormat::ascii ? "ascii" : "binary") << ")\n\nEnd\n";
        return 0;
    }
    catch (const FatalError& e)
    {
        std::cerr << "\n--> FOAM FATAL ERROR:\n" << e.what() << "\n" << std::endl;
        return 1;
    }
    catch (const std::exception& e)
    {
        std::cerr << "\n--> FOAM FATAL ERROR:\n" << e.what() << "\n" << std::endl;
        return 1;
    }
}
