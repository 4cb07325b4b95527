#include "case/Probes.hpp"

#include "case/TimeName.hpp"
#include "core/FatalError.hpp"
#include "dictionary/Dictionary.hpp"
#include "dictionary/ModelCoefficients.hpp"
#include "dynamics/SphModel.hpp"
#include "particles/ParticleSet.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace isph
{

namespace fs = std::filesystem;

namespace
{
// Digits of a row's time: consecutive steps (1e-5 s apart in a 10 s run)
// stay distinct.
constexpr int timeDigits = 12;

std::string locationText(const Vector& r)
{
    std::ostringstream s;
    s << "(";
    for (int d = 0; d < 3; ++d)
        s << (d ? " " : "") << (d < dim ? r[d] : 0.0);
    s << ")";
    return s.str();
}

std::vector<Vector> readLocations(const Dictionary& dict, const FunctionObjectContext& c,
                                  const std::string& name)
{
    const auto points = dict.get<std::vector<Eigen::Vector3d>>("probeLocations");
    if (points.empty())
        throw FatalError(dict.location("probeLocations") + ": keyword 'probeLocations' of " + name +
                         ": expected at least one point ((x y z) ...)");
    std::vector<Vector> out;
    for (std::size_t i = 0; i < points.size(); ++i)
    {
        Vector r;
        for (int d = 0; d < dim; ++d)
            r[d] = points[i][d];
        const std::string where = dict.location("probeLocations") +
                                  ": keyword 'probeLocations' of " + name + ": probe " +
                                  std::to_string(i) + " " + locationText(r);
        if (!r.allFinite())
            throw FatalError(where + " is not a finite point");
        if (c.domain && ((r.array() < c.domain->first.array()).any() ||
                         (r.array() > c.domain->second.array()).any()))
            throw FatalError(where + " lies outside the domain " + locationText(c.domain->first) +
                             " - " + locationText(c.domain->second) +
                             " (system/particleSetupDict)");
        if (c.wallBehind)
        {
            const std::string wall = c.wallBehind(r);
            if (!wall.empty())
                throw FatalError(where + " lies inside the solid behind " + wall +
                                 ": a wall sensor sits on the wall's face");
        }
        out.push_back(r);
    }
    return out;
}

} // namespace

const std::vector<std::string>& Probes::fieldNames()
{
    static const std::vector<std::string> names{"p", "U"};
    return names;
}

Probes::Probes(const std::string& name, const Dictionary& dict, const FunctionObjectContext& c)
    : name_(name), sampler_(readLocations(dict, c, name), c.model.kernel), mass_(c.model.mass)
{
    fields_ = dict.get<std::vector<std::string>>("fields");
    if (fields_.empty())
        throw FatalError(dict.location("fields") + ": keyword 'fields' of " + name +
                         ": expected a list of fields, e.g. (p)");
    for (const std::string& f : fields_)
    {
        if (std::find(fieldNames().begin(), fieldNames().end(), f) == fieldNames().end())
            throw FatalError(dict.location("fields") + ": keyword 'fields' of " + name +
                             ": unknown field '" + f + "': a probe samples (p U)");
    }
    rejectUnknownCoefficients(dict, "function object probes", {"fields", "probeLocations"});

    const fs::path dir = c.caseDir / "postProcessing" / name_ / c.startTimeName;
    fs::create_directories(dir);
    const std::vector<Vector>& points = sampler_.points();
    for (const std::string& f : fields_)
    {
        const fs::path file = dir / f;
        const std::string kept = fs::exists(file) ? rowsBefore(file, c.startTime) : "";
        std::ofstream out(file, std::ios::trunc);
        if (!out)
            throw FatalError("cannot write " + file.string());
        if (!kept.empty())
            out << kept;
        else
        {
            for (std::size_t i = 0; i < points.size(); ++i)
                out << "# Probe " << i << " " << locationText(points[i]) << "\n";
            out << "#" << std::setw(timeDigits + 7) << "Probe";
            for (std::size_t i = 0; i < points.size(); ++i)
                out << std::setw(timeDigits + 8) << i;
            out << "\n#" << std::setw(timeDigits + 7) << "Time"
                << "\n";
        }
        out.flush();
        files_.emplace(f, std::move(out));
    }
}

void Probes::execute(double t, const ParticleSet& particles)
{
    const ProbeValues v = sampler_.sample(particles, mass_);
    for (auto& [field, out] : files_)
    {
        out << std::setprecision(timeDigits) << std::setw(timeDigits + 8) << t
            << std::setprecision(8);
        for (std::size_t i = 0; i < v.p.size(); ++i)
        {
            if (field == "p")
                out << std::setw(16) << v.p[i];
            else
            {
                out << "  (";
                for (int d = 0; d < 3; ++d)
                    out << (d ? " " : "") << (d < dim ? v.U[i][d] : 0.0);
                out << ")";
            }
        }
        out << "\n";
        out.flush();
    }
}

ProbeSeries readProbeSeries(const fs::path& caseDir, const std::string& name,
                            const std::string& field)
{
    const fs::path root = caseDir / "postProcessing" / name;
    if (!fs::is_directory(root))
        throw FatalError("no probes " + root.string() +
                         " (the run's controlDict has no "
                         "functions { " +
                         name + " { type probes; ... } })");
    std::vector<std::pair<double, fs::path>> starts;
    for (const fs::directory_entry& e : fs::directory_iterator(root))
    {
        if (!e.is_directory() || !fs::exists(e.path() / field))
            continue;
        try
        {
            std::size_t used = 0;
            const double t = std::stod(e.path().filename().string(), &used);
            if (used == e.path().filename().string().size())
                starts.emplace_back(t, e.path() / field);
        }
        catch (const std::exception&)
        {
        }
    }
    std::sort(starts.begin(), starts.end());
    ProbeSeries series;
    for (const auto& [start, file] : starts)
    {
        // A later start replaces the rows from its start time on.
        while (!series.time.empty() && series.time.back() >= start - 1e-12)
        {
            series.time.pop_back();
            series.values.pop_back();
        }
        std::ifstream in(file);
        std::string line;
        std::vector<Vector> locations;
        while (std::getline(in, line))
        {
            if (line.rfind("# Probe ", 0) == 0)
            {
                const auto open = line.find('(');
                std::istringstream s(line.substr(open + 1));
                Eigen::Vector3d r;
                s >> r[0] >> r[1] >> r[2];
                Vector v;
                for (int d = 0; d < dim; ++d)
                    v[d] = r[d];
                locations.push_back(v);
                continue;
            }
            if (line.empty() || line[0] == '#')
                continue;
            for (char& ch : line)
                if (ch == '(' || ch == ')')
                    ch = ' ';
            std::istringstream s(line);
            double t = 0;
            s >> t;
            std::vector<double> row;
            double x = 0;
            while (s >> x)
                row.push_back(x);
            series.time.push_back(t);
            series.values.push_back(std::move(row));
        }
        if (series.locations.empty())
            series.locations = locations;
    }
    return series;
}

} // namespace isph
