#pragma once
// The probes function object (type probes):
//   wallProbes
//   {
//       type            probes;
//       fields          (p);           // p, U
//       probeLocations  ((1.61 0.003 0) (1.61 0.03 0));
//   }
// samples the fields at every step (postProcessing/ProbeSampler: the
// kernel-weighted average of the fluid within 2h; a dry probe reads 0) and
// writes them in OpenFOAM's probe layout to
// postProcessing/<name>/<startTime>/<field>: a header with the locations,
// then one line a step, "time value value ...".  A restart (a later start
// time) writes a file of its own under its start time, as OpenFOAM does;
// readProbeSeries joins them.  A run started again from the same time
// replaces that file's rows from the start time on.  Every line is flushed:
// a killed run keeps what it sampled.
#include "case/FunctionObject.hpp"
#include "postProcessing/ProbeSampler.hpp"

#include <fstream>
#include <map>

namespace isph
{

class Probes final : public FunctionObject
{
public:
    // `dict`: the entry's sub-dictionary; its name (the entry's keyword) names the output folder.
    Probes(const std::string& name, const Dictionary& dict, const FunctionObjectContext& c);

    void execute(double t, const ParticleSet& particles) override;

    // The fields a probe can sample.
    static const std::vector<std::string>& fieldNames();

private:
    std::string name_;
    std::vector<std::string> fields_;
    ProbeSampler sampler_;
    scalar mass_;
    std::map<std::string, std::ofstream> files_;
};

// One probe file's series: the times and, per time, one value per probe (a
// vector field's components one after another).
struct ProbeSeries
{
    std::vector<Vector> locations;
    std::vector<double> time;
    std::vector<std::vector<double>> values;
};

// postProcessing/<name>/<start>/<field> of every start time, joined in time
// order (a later start's rows replace an earlier one's from its start on).
ProbeSeries readProbeSeries(const std::filesystem::path& caseDir, const std::string& name,
                            const std::string& field);

} // namespace isph
