#include "case/SolverSettings.hpp"

#include "core/FatalError.hpp"
#include "dictionary/Dictionary.hpp"
#include "pressure/Preconditioner.hpp"

#include <algorithm>
#include <ostream>
#include <utility>
#include <vector>

namespace isph
{

namespace
{

Vector toVector(const Eigen::Vector3d& v)
{
    Vector out;
    for (int d = 0; d < dim; ++d)
        out[d] = v[d];
    return out;
}

Viscosity readViscosity(const Dictionary& props)
{
    if (!props.found("nu"))
        return Viscosity(0.0);
    const DictEntry& e = props.entry("nu");
    const DictValue& last = e.values.back();
    if (e.values.size() >= 2 && e.values.front().kind == DictValue::Kind::word &&
        e.values.front().text == "table")
    {
        const auto rows = props.get<std::vector<std::vector<double>>>("nu");
        std::vector<std::pair<scalar, scalar>> table;
        for (const auto& row : rows)
        {
            if (row.size() != 2)
                throw FatalError(props.location("nu") +
                                 ": keyword 'nu': expected a table of (time nu) pairs");
            if (!table.empty() && row[0] <= table.back().first)
                throw FatalError(props.location("nu") +
                                 ": keyword 'nu': table times must increase");
            if (row[1] < 0)
                throw FatalError(props.location("nu") + ": keyword 'nu': negative viscosity");
            table.emplace_back(row[0], row[1]);
        }
        if (table.empty())
            throw FatalError(props.location("nu") + ": keyword 'nu': empty table");
        return Viscosity(std::move(table));
    }
    (void)last;
    const double nu = props.get<double>("nu");
    if (nu < 0)
        throw FatalError(props.location("nu") + ": keyword 'nu': expected nu >= 0, found " +
                         std::to_string(nu));
    return Viscosity(nu);
}

} // namespace

scalar readSmoothingLengthRatio(const std::filesystem::path& caseDir)
{
    const Dictionary schemes = Dictionary::readFile(caseDir / "system/sphSchemes");
    const double ratio = schemes.getOrDefault<double>("smoothingLengthRatio", 1.3);
    if (!(ratio > 0.5 && ratio < 4))
        throw FatalError(schemes.location("smoothingLengthRatio") +
                         ": keyword 'smoothingLengthRatio': expected h/dx in (0.5, 4), found " +
                         std::to_string(ratio));
    return ratio;
}

SolverSettings readSolverSettings(const std::filesystem::path& caseDir, scalar spacing,
                                  std::ostream& warnings)
{
    SolverSettings s;

    const Dictionary props = Dictionary::readFile(caseDir / "constant/physicalProperties");
    props.warnUnknownKeywords({"rho", "nu"}, warnings);
    s.model.rho0 = props.get<double>("rho");
    if (!(s.model.rho0 > 0))
        throw FatalError(props.location("rho") + ": keyword 'rho': expected a positive density");
    s.viscosity = readViscosity(props);

    const Dictionary gDict = Dictionary::readFile(caseDir / "constant/g");
    gDict.warnUnknownKeywords({"dimensions", "value"}, warnings);
    s.model.g = toVector(gDict.get<Eigen::Vector3d>("value"));

    const Dictionary schemes = Dictionary::readFile(caseDir / "system/sphSchemes");
    schemes.warnUnknownKeywords(
        {"kernel", "smoothingLengthRatio", "freeSurfaceDensityRatio", "pressureSource",
         "densitySourceWeight", "shifting", "wallCollision", "dryWallPressure",
         "surfacePressureGradient", "surfaceDensitySource", "freeSurfaceDetection",
         "freeSurfacePositionDivergence", "freeSurfaceGapDensityRatio", "wallVelocity"},
        warnings);
    s.pressureSource = schemes.getWordOrDefault(
        "pressureSource", {"densityInvariant", "mixed", "velocityDivergence"}, "densityInvariant");
    s.model.divergenceSource = s.pressureSource != "densityInvariant";
    // densityInvariant: the weight relaxes the density source (1, Shao &
    // Gotoh's, corrects the whole density error in one step); mixed: the
    // density term's weight beside div u*.
    s.model.densitySourceWeight =
        s.pressureSource == "velocityDivergence"
            ? 0.0
            : schemes.getOrDefault<double>("densitySourceWeight",
                                           s.pressureSource == "densityInvariant" ? 1.0 : 0.05);
    s.model.dryWallExtrapolation =
        schemes.getWordOrDefault("dryWallPressure", {"extrapolated", "zero"}, "extrapolated") ==
        "extrapolated";
    s.model.noSlipWalls =
        schemes.getWordOrDefault("wallVelocity", {"noSlip", "slip"}, "noSlip") == "noSlip";
    s.model.correctedSurfaceGradient =
        schemes.getWordOrDefault("surfacePressureGradient", {"symmetric", "corrected"},
                                 "symmetric") == "corrected";
    s.model.compressionOnlySurfaceSource =
        schemes.getWordOrDefault("surfaceDensitySource", {"full", "compressionOnly"}, "full") ==
        "compressionOnly";
    if (schemes.found("wallCollision"))
    {
        // wallCollision { minDistance 0.75; }  (in dx; the sub-dictionary switches it on)
        const Dictionary& wc = schemes.subDict("wallCollision");
        wc.warnUnknownKeywords({"minDistance"}, warnings);
        s.model.wallCollision.enabled = true;
        s.model.wallCollision.minDistance = wc.getOrDefault<double>("minDistance", 0.75);
        if (!(s.model.wallCollision.minDistance > 0.5 && s.model.wallCollision.minDistance < 1))
            throw FatalError(wc.location("minDistance") +
                             ": keyword 'minDistance': expected a value in (0.5, 1) (units of dx; "
                             "wall particles sit dx/2 behind the wall line)");
    }
    if (schemes.found("shifting"))
    {
        const Dictionary& sh = schemes.subDict("shifting");
        sh.warnUnknownKeywords({"type", "coefficient", "maxShift"}, warnings);
        s.model.shifting.enabled = sh.getWord("type", {"none", "fickian"}) == "fickian";
        s.model.shifting.coefficient = sh.getOrDefault<double>("coefficient", 0.05);
        s.model.shifting.maxShift = sh.getOrDefault<double>("maxShift", 0.2);
        if (!(s.model.shifting.coefficient > 0) || !(s.model.shifting.maxShift > 0))
            throw FatalError(sh.name() + ": expected coefficient > 0 and maxShift > 0");
    }
    if (!(s.model.densitySourceWeight >= 0 && s.model.densitySourceWeight <= 1) ||
        (s.pressureSource == "densityInvariant" && !(s.model.densitySourceWeight > 0)))
        throw FatalError(schemes.location("densitySourceWeight") +
                         ": keyword 'densitySourceWeight': expected a value in " +
                         (s.pressureSource == "densityInvariant" ? "(0, 1]" : "[0, 1]") +
                         " for pressureSource " + s.pressureSource);
    s.kernelName = schemes.getWordOrDefault("kernel", {"cubicSpline", "wendlandC2"}, "cubicSpline");
    s.smoothingLengthRatio = readSmoothingLengthRatio(caseDir);
    s.model.freeSurfaceRatio = schemes.getOrDefault<double>("freeSurfaceDensityRatio", 0.99);
    if (!(s.model.freeSurfaceRatio > 0 && s.model.freeSurfaceRatio < 1))
        throw FatalError(schemes.location("freeSurfaceDensityRatio") +
                         ": keyword 'freeSurfaceDensityRatio': expected a value in (0, 1)");
    if (schemes.getWordOrDefault("freeSurfaceDetection", {"density", "densityAndDivergence"},
                                 "density") != "densityAndDivergence")
    {
        for (const char* key : {"freeSurfacePositionDivergence", "freeSurfaceGapDensityRatio"})
            if (schemes.found(key))
                warnings << "--> FOAM Warning: " << schemes.location(key) << ": keyword '" << key
                         << "' is ignored: it applies to freeSurfaceDetection "
                            "densityAndDivergence only\n";
    }
    else
    {
        // div r is dim for a full support, about dim/2 at a flat surface;
        // Lee et al. (2008) take 1.5 in 2D.
        s.model.freeSurfaceDivergence =
            schemes.getOrDefault<double>("freeSurfacePositionDivergence", 0.75 * dim);
        if (!(s.model.freeSurfaceDivergence > 0 && s.model.freeSurfaceDivergence < dim))
            throw FatalError(schemes.location("freeSurfacePositionDivergence") +
                             ": keyword 'freeSurfacePositionDivergence': expected a value in (0, " +
                             std::to_string(dim) + ")");
        s.model.freeSurfaceGapRatio = schemes.getOrDefault<double>("freeSurfaceGapDensityRatio", 0);
        if (!(s.model.freeSurfaceGapRatio >= 0 &&
              s.model.freeSurfaceGapRatio <= s.model.freeSurfaceRatio))
            throw FatalError(schemes.location("freeSurfaceGapDensityRatio") +
                             ": keyword 'freeSurfaceGapDensityRatio': expected a value in [0, " +
                             std::to_string(s.model.freeSurfaceRatio) +
                             "] (freeSurfaceDensityRatio), found " +
                             std::to_string(s.model.freeSurfaceGapRatio));
    }

    if (!(spacing > 0))
        throw FatalError("the particle file holds no positive spacing (run particleSetup)");
    s.model.spacing = spacing;
    s.model.kernel = SmoothingKernel(SmoothingKernel::typeFromName(s.kernelName),
                                     s.smoothingLengthRatio * spacing);
    s.model.mass = latticeParticleMass(s.model.kernel, spacing, s.model.rho0);

    const Dictionary solution = Dictionary::readFile(caseDir / "system/sphSolution");
    solution.warnUnknownKeywords({"p"}, warnings);
    const Dictionary& p = solution.subDict("p");
    p.warnUnknownKeywords({"solver", "preconditioner", "tolerance", "relTol", "maxIter"}, warnings);
    PressureSolverControls& c = s.pressureSolver;
    c.solver = p.getWord("solver", {"PCG", "EigenPCG", "PBiCGStab", "CHOLMOD", "UMFPACK"});
    const std::string defaultPreconditioner = c.solver == "PBiCGStab"  ? "DILU"
                                              : c.solver == "EigenPCG" ? "incompleteCholesky"
                                                                       : "DIC";
    std::vector<std::string> preconditioners = Preconditioner::names(); // PCG's
    preconditioners.insert(preconditioners.end(), {"incompleteCholesky", "DILU"});
    c.preconditioner = p.getWordOrDefault("preconditioner", preconditioners, defaultPreconditioner);
    c.tolerance = p.getOrDefault<double>("tolerance", 1e-8);
    c.relTol = p.getOrDefault<double>("relTol", 0.0);
    c.maxIter = p.getOrDefault<int>("maxIter", 1000);
    if (!(c.tolerance > 0) || c.relTol < 0 || c.maxIter < 1)
        throw FatalError(p.name() + ": expected tolerance > 0, relTol >= 0 and maxIter >= 1");
    // Which preconditioners each Krylov solver takes (the direct ones take none).
    const std::vector<std::pair<std::string, std::vector<std::string>>> allowed{
        {"PCG", Preconditioner::names()},
        {"EigenPCG", {"none", "diagonal", "incompleteCholesky"}},
        {"PBiCGStab", {"none", "diagonal", "DILU"}}};
    for (const auto& [solverName, list] : allowed)
    {
        if (c.solver != solverName ||
            std::find(list.begin(), list.end(), c.preconditioner) != list.end())
            continue;
        std::string names;
        for (const std::string& n : list)
            names += (names.empty() ? "" : " ") + n;
        throw FatalError(p.location("preconditioner") +
                         ": keyword 'preconditioner': " + c.preconditioner + " does not go with " +
                         solverName + "; " + solverName + " takes (" + names + ")");
    }

    const auto setupFile = caseDir / "system/particleSetupDict";
    if (std::filesystem::exists(setupFile))
    {
        const Dictionary setup = Dictionary::readFile(setupFile);
        if (setup.isDict("domain"))
        {
            const Dictionary& d = setup.subDict("domain");
            DomainBounds b;
            b.min = toVector(d.get<Eigen::Vector3d>("min"));
            b.max = toVector(d.get<Eigen::Vector3d>("max"));
            s.domain = b;
        }
    }
    return s;
}

} // namespace isph
