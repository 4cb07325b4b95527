#include "io/ParticleFile.hpp"
#include "core/FatalError.hpp"

#include "TestDirectory.hpp"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <unistd.h>

using namespace isph;
namespace fs = std::filesystem;

namespace
{

using TempDir = isph::test::TestDirectory;

std::string readText(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

ParticleFile sampleData()
{
    ParticleFile data;
    data.time = 0.1 + 0.2; // not exactly representable in few digits
    data.particles.spacing = 0.0125;
    const int n = 7;
    for (int i = 0; i < n; ++i)
    {
        Vector r = Vector::Zero();
        Vector u = Vector::Zero();
        for (int d = 0; d < dim; ++d)
        {
            r[d] = 0.1 * i + d * 1.0 / 3.0;
            u[d] = -0.5 * i + d;
        }
        const auto t =
            i < 4 ? ParticleType::fluid : (i < 6 ? ParticleType::wall : ParticleType::dummy);
        data.particles.add(r, t, 100 + 3 * i, u, 1000.0 * i + 0.25, 998.2 + i, i == 6 ? 104 : -1);
        data.particles.freeSurface.back() = i % 2;
    }
    data.particles.id[2] = (label(1) << 40) + 5; // needs 64 bits
    data.extraScalars["p_dynamic"] = {1, 2, 3, 4, 5, 6, 7.5};
    data.extraScalars["vorticity"] = {-1e-9, 0, 1e9, 2, 3, 4, 5};
    return data;
}

void expectSame(const ParticleFile& a, const ParticleFile& b)
{
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(a.particles.spacing, b.particles.spacing);
    ASSERT_EQ(a.particles.size(), b.particles.size());
    for (std::size_t i = 0; i < a.particles.size(); ++i)
    {
        EXPECT_EQ(a.particles.position[i], b.particles.position[i]) << i;
        EXPECT_EQ(a.particles.velocity[i], b.particles.velocity[i]) << i;
        EXPECT_EQ(a.particles.pressure[i], b.particles.pressure[i]) << i;
        EXPECT_EQ(a.particles.density[i], b.particles.density[i]) << i;
        EXPECT_EQ(a.particles.type[i], b.particles.type[i]) << i;
        EXPECT_EQ(a.particles.id[i], b.particles.id[i]) << i;
        EXPECT_EQ(a.particles.wallId[i], b.particles.wallId[i]) << i;
        EXPECT_EQ(a.particles.freeSurface[i], b.particles.freeSurface[i]) << i;
    }
    EXPECT_EQ(a.extraScalars, b.extraScalars);
}

bool hasTemporaryFiles(const fs::path& dir)
{
    for (const auto& e : fs::recursive_directory_iterator(dir))
    {
        if (e.path().filename().string().find(".tmp") != std::string::npos)
        {
            return true;
        }
    }
    return false;
}

} // namespace

TEST(ParticleFile, RoundTripBinary)
{
    TempDir tmp;
    const auto file = tmp.path() / "0.3" / "particles.vtp"; // parent folder is created
    const ParticleFile data = sampleData();
    writeParticleFile(file, data, WriteFormat::binary);
    ASSERT_TRUE(fs::exists(file));
    expectSame(data, readParticleFile(file));
    const std::string text = readText(file);
    EXPECT_NE(text.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
    EXPECT_NE(text.find("<AppendedData encoding=\"raw\">"), std::string::npos);
    EXPECT_FALSE(hasTemporaryFiles(tmp.path()));
}

TEST(ParticleFile, RoundTripAscii)
{
    TempDir tmp;
    const auto file = tmp.path() / "particles.vtp";
    const ParticleFile data = sampleData();
    writeParticleFile(file, data, WriteFormat::ascii);
    expectSame(data, readParticleFile(file));
    const std::string text = readText(file);
    EXPECT_NE(text.find("format=\"ascii\""), std::string::npos);
    EXPECT_EQ(text.find("vtkZLibDataCompressor"), std::string::npos);
    EXPECT_FALSE(hasTemporaryFiles(tmp.path()));
}

TEST(ParticleFile, RewriteReplacesFileAtomically)
{
    TempDir tmp;
    const auto file = tmp.path() / "particles.vtp";
    ParticleFile data = sampleData();
    writeParticleFile(file, data);
    data.particles.pressure[0] = -42;
    data.extraScalars.erase("vorticity");
    writeParticleFile(file, data);
    expectSame(data, readParticleFile(file));
    EXPECT_FALSE(hasTemporaryFiles(tmp.path()));
}

TEST(ParticleFile, EmptySetRoundTrips)
{
    TempDir tmp;
    const auto file = tmp.path() / "particles.vtp";
    ParticleFile data;
    data.time = 2;
    writeParticleFile(file, data);
    const ParticleFile back = readParticleFile(file);
    EXPECT_EQ(back.particles.size(), 0u);
    EXPECT_EQ(back.time, 2);
}

TEST(ParticleFile, OpensInVtkReaderAsParaViewDoes)
{
    TempDir tmp;
    const auto file = tmp.path() / "particles.vtp";
    const ParticleFile data = sampleData();
    writeParticleFile(file, data);

    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(file.string().c_str());
    reader->Update();
    vtkPolyData* poly = reader->GetOutput();
    const auto n = static_cast<vtkIdType>(data.particles.size());
    ASSERT_EQ(poly->GetNumberOfPoints(), n);
    ASSERT_EQ(poly->GetNumberOfVerts(), n);
    ASSERT_EQ(poly->GetNumberOfCells(), n);
    for (vtkIdType c = 0; c < n; ++c)
    {
        EXPECT_EQ(poly->GetCellType(c), VTK_VERTEX);
    }
    double xyz[3];
    poly->GetPoint(3, xyz);
    EXPECT_EQ(xyz[0], data.particles.position[3][0]);
    if (dim == 2)
    {
        EXPECT_EQ(xyz[2], 0.0);
    }
    vtkPointData* pd = poly->GetPointData();
    for (const char* name :
         {"U", "p", "rho", "type", "id", "wallId", "freeSurface", "p_dynamic", "vorticity"})
    {
        ASSERT_NE(pd->GetArray(name), nullptr) << name;
        EXPECT_EQ(pd->GetArray(name)->GetNumberOfTuples(), n) << name;
    }
    EXPECT_EQ(pd->GetArray("U")->GetNumberOfComponents(), 3);
    EXPECT_EQ(pd->GetArray("type")->GetDataType(), VTK_UNSIGNED_CHAR);
    EXPECT_EQ(pd->GetArray("freeSurface")->GetDataType(), VTK_UNSIGNED_CHAR);
    EXPECT_EQ(pd->GetArray("id")->GetDataTypeSize(), 8);
    EXPECT_EQ(pd->GetArray("wallId")->GetDataTypeSize(), 8);
    EXPECT_EQ(pd->GetArray("p")->GetDataType(), VTK_DOUBLE);
    vtkDataArray* time = poly->GetFieldData()->GetArray("TimeValue");
    ASSERT_NE(time, nullptr);
    EXPECT_EQ(time->GetNumberOfTuples(), 1);
    EXPECT_EQ(time->GetComponent(0, 0), data.time);
    ASSERT_NE(poly->GetFieldData()->GetArray("spacing"), nullptr);
}

TEST(ParticleFile, MissingFileNamesIt)
{
    TempDir tmp;
    const auto file = tmp.path() / "nothere" / "particles.vtp";
    try
    {
        readParticleFile(file);
        FAIL() << "expected FatalError";
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    }
}

TEST(ParticleFile, GarbageFileIsAnError)
{
    TempDir tmp;
    const auto file = tmp.path() / "particles.vtp";
    std::ofstream(file) << "not a vtk file\n";
    try
    {
        readParticleFile(file);
        FAIL() << "expected FatalError";
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    }
}

TEST(ParticleFile, MissingArrayNamesFileAndArray)
{
    TempDir tmp;
    const auto file = tmp.path() / "particles.vtp";
    writeParticleFile(file, sampleData(), WriteFormat::ascii);
    // Rename the array "rho" as if someone edited the file in ParaView.
    std::string text = readText(file);
    const auto at = text.find("Name=\"rho\"");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 10, "Name=\"RHO\"");
    std::ofstream(file, std::ios::trunc) << text;
    try
    {
        readParticleFile(file);
        FAIL() << "expected FatalError";
    }
    catch (const FatalError& e)
    {
        const std::string message = e.what();
        EXPECT_NE(message.find(file.string()), std::string::npos) << message;
        EXPECT_NE(message.find("'rho'"), std::string::npos) << message;
    }
}

namespace
{
// The message of the FatalError reading file throws ("(no error)" if none).
std::string readError(const fs::path& file)
{
    try
    {
        readParticleFile(file);
    }
    catch (const FatalError& e)
    {
        return e.what();
    }
    return "(no error)";
}
} // namespace

TEST(ParticleFile, NonFiniteValueNamesFileArrayParticleAndId)
{
    // Today's reader took these silently: a NaN in U surfaced steps later as
    // a failed pressure solve.  sampleData's particle i has the id 100 + 3 i.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    struct Spoilt
    {
        std::function<void(ParticleFile&)> spoil;
        std::string expected;
    };
    const std::vector<Spoilt> cases = {
        {[&](ParticleFile& f) { f.particles.velocity[5][dim - 1] = nan; },
         std::string("point array 'U': particle 5 (id 115) has a non-finite value (nan) in "
                     "component ") +
             (dim == 2 ? "y" : "z")},
        {[&](ParticleFile& f) { f.particles.position[3][0] = inf; },
         "the positions (Points): particle 3 (id 109) has a non-finite value (inf) in component x"},
        {[&](ParticleFile& f) { f.particles.pressure[0] = -inf; },
         "point array 'p': particle 0 (id 100) has a non-finite value (-inf)"},
        {[&](ParticleFile& f) { f.particles.density[6] = nan; },
         "point array 'rho': particle 6 (id 118) has a non-finite value (nan)"},
        {[&](ParticleFile& f) { f.extraScalars["p_dynamic"][4] = nan; },
         "point array 'p_dynamic': particle 4 (id 112) has a non-finite value (nan)"},
        {[&](ParticleFile& f) { f.time = nan; },
         "field data 'TimeValue' has a non-finite value (nan)"},
        {[&](ParticleFile& f) { f.fieldScalars["deltaT"] = inf; },
         "field data 'deltaT' has a non-finite value (inf)"},
    };
    TempDir tmp;
    for (const WriteFormat format : {WriteFormat::binary, WriteFormat::ascii})
    {
        for (const Spoilt& c : cases)
        {
            // VTK's ascii reader parses "nan" but not "inf": such a file fails
            // in VTK already (a read error naming the file), before any check.
            if (format == WriteFormat::ascii && c.expected.find("(nan)") == std::string::npos)
            {
                continue;
            }
            const auto file = tmp.path() / "0" / "particles.vtp";
            ParticleFile data = sampleData();
            c.spoil(data);
            writeParticleFile(file, data, format);
            const std::string message = readError(file);
            EXPECT_NE(message.find("'" + file.string() + "': " + c.expected), std::string::npos)
                << "expected '" << c.expected << "' in:\n"
                << message;
        }
    }
}

TEST(ParticleFile, OptionalArraysDefault)
{
    TempDir tmp;
    const auto file = tmp.path() / "particles.vtp";
    writeParticleFile(file, sampleData(), WriteFormat::ascii);
    std::string text = readText(file);
    for (const char* name : {"Name=\"wallId\"", "Name=\"freeSurface\""})
    {
        const auto at = text.find(name);
        ASSERT_NE(at, std::string::npos);
        text.replace(at, std::string(name).size(), "Name=\"other\"");
    }
    std::ofstream(file, std::ios::trunc) << text;
    const ParticleFile back = readParticleFile(file);
    for (std::size_t i = 0; i < back.particles.size(); ++i)
    {
        EXPECT_EQ(back.particles.wallId[i], -1);
        EXPECT_EQ(back.particles.freeSurface[i], 0);
    }
}

TEST(ParticleFile, ExtraScalarWithWrongLengthIsAnError)
{
    TempDir tmp;
    ParticleFile data = sampleData();
    data.extraScalars["short"] = {1, 2};
    EXPECT_THROW(writeParticleFile(tmp.path() / "particles.vtp", data), FatalError);
    EXPECT_FALSE(fs::exists(tmp.path() / "particles.vtp"));
    EXPECT_FALSE(hasTemporaryFiles(tmp.path()));
}

TEST(ParticleFile, SeriesIndexListsEveryTime)
{
    TempDir tmp;
    const std::vector<std::pair<double, std::string>> entries{
        {0, "0/particles.vtp"}, {0.05, "0.05/particles.vtp"}, {0.1 + 0.2, "0.3/particles.vtp"}};
    writeTimeSeriesIndex(tmp.path(), entries);

    const std::string series = readText(tmp.path() / "particles.vtp.series");
    EXPECT_NE(series.find("\"file-series-version\" : \"1.0\""), std::string::npos) << series;
    EXPECT_NE(series.find("\"files\" : ["), std::string::npos) << series;
    EXPECT_NE(series.find("{ \"name\" : \"0/particles.vtp\", \"time\" : 0 }"), std::string::npos)
        << series;
    EXPECT_NE(series.find("\"name\" : \"0.05/particles.vtp\", \"time\" : 0.05 }"),
              std::string::npos)
        << series;
    // Full precision: 0.1 + 0.2 is not 0.3.
    EXPECT_NE(series.find("\"time\" : 0.30000000000000004"), std::string::npos) << series;
    // JSON shape: braces and brackets balance, entries separated by commas.
    int braces = 0, brackets = 0, commas = 0;
    for (char c : series)
    {
        braces += c == '{' ? 1 : c == '}' ? -1 : 0;
        brackets += c == '[' ? 1 : c == ']' ? -1 : 0;
        commas += c == ',';
        EXPECT_GE(braces, 0);
        EXPECT_GE(brackets, 0);
    }
    EXPECT_EQ(braces, 0);
    EXPECT_EQ(brackets, 0);
    EXPECT_EQ(commas, 1 + 3 + 2); // after the version, in each entry, between entries
    EXPECT_EQ(series.find(",\n  ]"), std::string::npos) << "trailing comma";

    const std::string pvd = readText(tmp.path() / "particles.pvd");
    EXPECT_NE(pvd.find("<VTKFile type=\"Collection\""), std::string::npos) << pvd;
    for (const char* expected : {"timestep=\"0\"", "file=\"0/particles.vtp\"", "timestep=\"0.05\"",
                                 "file=\"0.05/particles.vtp\"", "timestep=\"0.30000000000000004\"",
                                 "file=\"0.3/particles.vtp\""})
    {
        EXPECT_NE(pvd.find(expected), std::string::npos) << expected << "\n" << pvd;
    }
    std::size_t dataSets = 0;
    for (auto at = pvd.find("<DataSet"); at != std::string::npos; at = pvd.find("<DataSet", at + 1))
    {
        ++dataSets;
    }
    EXPECT_EQ(dataSets, entries.size());
    EXPECT_FALSE(hasTemporaryFiles(tmp.path()));
}

TEST(ParticleFile, EmptySeriesIsValid)
{
    TempDir tmp;
    writeTimeSeriesIndex(tmp.path(), {});
    const std::string series = readText(tmp.path() / "particles.vtp.series");
    EXPECT_NE(series.find("\"files\" : []"), std::string::npos) << series;
}

TEST(ParticleFile, UnwritablePlaceNamesTheFile)
{
    TempDir tmp;
    std::ofstream(tmp.path() / "blocker") << "a file where a folder should be\n";
    const auto file = tmp.path() / "blocker" / "particles.vtp";
    try
    {
        writeParticleFile(file, sampleData());
        FAIL() << "expected FatalError";
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    }
}
