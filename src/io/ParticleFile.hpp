#pragma once
// VTK XML polydata (.vtp) particle files: one point and one vertex cell per
// particle, fields as point data, the time as field data "TimeValue", the
// initial spacing as field data "spacing", the case's dimension (2 or 3) as
// field data "dimension".  Every write is atomic.
#include "particles/ParticleSet.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace isph
{

enum class WriteFormat
{
    ascii,
    binary // zlib-compressed appended data
};

struct ParticleFile
{
    ParticleSet particles;
    double time = 0;
    // Further scalar point arrays (utilities add e.g. p_dynamic); kept on
    // read and written back so that a utility never loses a field.
    std::map<std::string, std::vector<double>> extraScalars;
    // Further one-value field data (the solver keeps its time-step state here
    // so that a restart continues the same run).
    std::map<std::string, double> fieldScalars;
};

// Point arrays written: U (3 components, z = 0 in 2D), p, rho, type (UInt8),
// id (Int64), wallId (Int64), freeSurface (UInt8), then each extra scalar.
void writeParticleFile(const std::filesystem::path& file, const ParticleFile& data,
                       WriteFormat format = WriteFormat::binary);

// Reads a file written by writeParticleFile (or edited in ParaView as long as
// the arrays are there); FatalError naming the file and the missing/odd array.
// A file of the other dimension than the build's is a FatalError saying so
// (a file without "dimension" is 2D).
ParticleFile readParticleFile(const std::filesystem::path& file);

// The file's dimension, 2 or 3 (field data "dimension"; 2 without it), for
// choosing the build that reads it (case/CaseDimension.hpp).
int particleFileDimension(const std::filesystem::path& file);

// The case's time-series index: "<caseDir>/particles.vtp.series" (the JSON
// format ParaView 5.5+ opens as one animated source) and "<caseDir>/particles.pvd",
// each rewritten atomically.  Entries: (time, file path relative to caseDir).
void writeTimeSeriesIndex(const std::filesystem::path& caseDir,
                          const std::vector<std::pair<double, std::string>>& entries);

} // namespace isph
