#include "io/ParticleFile.hpp"

#include "core/AtomicFile.hpp"
#include "core/FatalError.hpp"

#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <set>
#include <sstream>
#include <system_error>

namespace isph
{

namespace
{

// The names of the arrays this module writes itself; an extra scalar may not
// take one of them.
const std::set<std::string>& standardArrayNames()
{
    static const std::set<std::string> names{"U",  "p",      "rho",        "type",
                                             "id", "wallId", "freeSurface"};
    return names;
}

// Collects VTK's error and warning messages instead of letting them go to the
// terminal, so that they end up in the FatalError.
class MessageCollector : public vtkCommand
{
public:
    static MessageCollector* New() { return new MessageCollector; }

    void Execute(vtkObject*, unsigned long event, void* callData) override
    {
        if (event == vtkCommand::ErrorEvent)
        {
            ++errors;
        }
        if (callData != nullptr)
        {
            std::string message(static_cast<const char*>(callData));
            while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
            {
                message.pop_back();
            }
            if (!messages.empty())
            {
                messages += "; ";
            }
            messages += message;
        }
    }

    int errors = 0;
    std::string messages;
};

void observe(vtkObject* object, MessageCollector* collector)
{
    object->AddObserver(vtkCommand::ErrorEvent, collector);
    object->AddObserver(vtkCommand::WarningEvent, collector);
}

vtkSmartPointer<vtkDoubleArray> doubleArray(const char* name, const std::vector<double>& values)
{
    auto array = vtkSmartPointer<vtkDoubleArray>::New();
    array->SetName(name);
    array->SetNumberOfComponents(1);
    array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i)
    {
        array->SetValue(static_cast<vtkIdType>(i), values[i]);
    }
    return array;
}

vtkSmartPointer<vtkUnsignedCharArray> byteArray(const char* name,
                                                const std::vector<std::uint8_t>& values)
{
    auto array = vtkSmartPointer<vtkUnsignedCharArray>::New();
    array->SetName(name);
    array->SetNumberOfComponents(1);
    array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i)
    {
        array->SetValue(static_cast<vtkIdType>(i), values[i]);
    }
    return array;
}

vtkSmartPointer<vtkTypeInt64Array> int64Array(const char* name, const std::vector<label>& values)
{
    auto array = vtkSmartPointer<vtkTypeInt64Array>::New();
    array->SetName(name);
    array->SetNumberOfComponents(1);
    array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i)
    {
        array->SetValue(static_cast<vtkIdType>(i), values[i]);
    }
    return array;
}

vtkSmartPointer<vtkDoubleArray> fieldValue(const char* name, double value)
{
    auto array = vtkSmartPointer<vtkDoubleArray>::New();
    array->SetName(name);
    array->SetNumberOfComponents(1);
    array->SetNumberOfTuples(1);
    array->SetValue(0, value);
    return array;
}

vtkSmartPointer<vtkPolyData> toPolyData(const std::filesystem::path& file, const ParticleFile& data)
{
    const ParticleSet& particles = data.particles;
    particles.checkConsistent();
    const auto n = static_cast<vtkIdType>(particles.size());

    auto poly = vtkSmartPointer<vtkPolyData>::New();

    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
        const Vector& r = particles.position[static_cast<std::size_t>(i)];
        double xyz[3] = {0, 0, 0};
        for (int d = 0; d < dim; ++d)
        {
            xyz[d] = r[d];
        }
        points->SetPoint(i, xyz);
    }
    poly->SetPoints(points);

    // One vertex cell per particle: offsets 0..n, connectivity 0..n-1.
    vtkNew<vtkIdTypeArray> offsets;
    vtkNew<vtkIdTypeArray> connectivity;
    offsets->SetNumberOfValues(n + 1);
    connectivity->SetNumberOfValues(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
        offsets->SetValue(i, i);
        connectivity->SetValue(i, i);
    }
    offsets->SetValue(n, n);
    vtkNew<vtkCellArray> verts;
    verts->SetData(offsets, connectivity);
    poly->SetVerts(verts);

    vtkPointData* pd = poly->GetPointData();

    vtkNew<vtkDoubleArray> velocity;
    velocity->SetName("U");
    velocity->SetNumberOfComponents(3);
    velocity->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
        const Vector& u = particles.velocity[static_cast<std::size_t>(i)];
        for (int c = 0; c < 3; ++c)
        {
            velocity->SetComponent(i, c, c < dim ? u[c] : 0.0);
        }
    }
    pd->AddArray(velocity);
    pd->AddArray(doubleArray("p", particles.pressure));
    pd->AddArray(doubleArray("rho", particles.density));
    pd->AddArray(byteArray("type", particles.type));
    pd->AddArray(int64Array("id", particles.id));
    pd->AddArray(int64Array("wallId", particles.wallId));
    pd->AddArray(byteArray("freeSurface", particles.freeSurface));

    for (const auto& [name, values] : data.extraScalars)
    {
        if (name.empty() || standardArrayNames().count(name) != 0)
        {
            throw FatalError("cannot write '" + file.string() + "': extra scalar field '" + name +
                             "' has the name of a standard array");
        }
        if (values.size() != particles.size())
        {
            throw FatalError("cannot write '" + file.string() + "': extra scalar field '" + name +
                             "' has " + std::to_string(values.size()) + " values for " +
                             std::to_string(particles.size()) + " particles");
        }
        pd->AddArray(doubleArray(name.c_str(), values));
    }

    vtkFieldData* fd = poly->GetFieldData();
    fd->AddArray(fieldValue("TimeValue", data.time));
    fd->AddArray(fieldValue("spacing", particles.spacing));
    for (const auto& [name, value] : data.fieldScalars)
    {
        if (name == "TimeValue" || name == "spacing")
        {
            throw FatalError("cannot write '" + file.string() + "': field data '" + name +
                             "' is reserved");
        }
        fd->AddArray(fieldValue(name.c_str(), value));
    }
    return poly;
}

// Shortest decimal text that reads back as the same double.
std::string exactNumber(double value)
{
    char buffer[64];
    for (int precision = 15; precision <= 17; ++precision)
    {
        std::snprintf(buffer, sizeof(buffer), "%.*g", precision, value);
        if (std::strtod(buffer, nullptr) == value)
        {
            break;
        }
    }
    return buffer;
}

std::string jsonEscape(const std::string& text)
{
    std::string out;
    for (const char c : text)
    {
        switch (c)
        {
        case '"':
            out += "\\\"";
            break;
        case '\\':
            out += "\\\\";
            break;
        case '\n':
            out += "\\n";
            break;
        case '\t':
            out += "\\t";
            break;
        default:
            if (static_cast<unsigned char>(c) < 0x20)
            {
                char buffer[8];
                std::snprintf(buffer, sizeof(buffer), "\\u%04x", static_cast<unsigned char>(c));
                out += buffer;
            }
            else
            {
                out += c;
            }
        }
    }
    return out;
}

std::string xmlEscape(const std::string& text)
{
    std::string out;
    for (const char c : text)
    {
        switch (c)
        {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        case '\'':
            out += "&apos;";
            break;
        default:
            out += c;
        }
    }
    return out;
}

// A point array that must be there with n tuples and at least minComponents components.
vtkDataArray* requiredArray(vtkPointData* pd, const std::filesystem::path& file, const char* name,
                            vtkIdType n, int minComponents)
{
    vtkDataArray* array = pd->GetArray(name);
    if (array == nullptr)
    {
        throw FatalError("'" + file.string() + "': point array '" + name + "' is missing");
    }
    if (array->GetNumberOfTuples() != n || array->GetNumberOfComponents() < minComponents)
    {
        throw FatalError("'" + file.string() + "': point array '" + name + "' has " +
                         std::to_string(array->GetNumberOfTuples()) + " tuples of " +
                         std::to_string(array->GetNumberOfComponents()) + " components; expected " +
                         std::to_string(n) + " tuples of " + std::to_string(minComponents) +
                         (minComponents > 1 ? " or more" : "") + " components");
    }
    return array;
}

vtkDataArray* optionalArray(vtkPointData* pd, const std::filesystem::path& file, const char* name,
                            vtkIdType n)
{
    if (pd->GetArray(name) == nullptr)
    {
        return nullptr;
    }
    return requiredArray(pd, file, name, n, 1);
}

std::string nonFiniteText(double value)
{
    return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
}

// A NaN or infinity read from a file is reported where it is read, with the
// file, the array, the particle and its id: read silently it would surface
// steps later as a failed pressure solve or a particle lost from the domain.
// id: the particle's id, none while the id itself is being read;
// components: the array's, to name the component of a vector.
void requireFinite(const std::filesystem::path& file, const std::string& what, vtkIdType i,
                   std::optional<label> id, double value, int component = 0, int components = 1)
{
    if (std::isfinite(value))
    {
        return;
    }
    std::string message = "'" + file.string() + "': " + what + ": particle " + std::to_string(i);
    if (id)
    {
        message += " (id " + std::to_string(*id) + ")";
    }
    message += " has a non-finite value (" + nonFiniteText(value) + ")";
    if (components > 1)
    {
        message += " in component " +
                   (component < 3 ? std::string(1, "xyz"[component]) : std::to_string(component));
    }
    throw FatalError(message);
}

double fieldScalar(const std::filesystem::path& file, vtkFieldData* fd, const char* name)
{
    if (fd == nullptr)
    {
        return 0;
    }
    vtkDataArray* array = fd->GetArray(name);
    if (array == nullptr || array->GetNumberOfTuples() < 1 || array->GetNumberOfComponents() < 1)
    {
        return 0;
    }
    const double value = array->GetComponent(0, 0);
    if (!std::isfinite(value))
    {
        throw FatalError("'" + file.string() + "': field data '" + name +
                         "' has a non-finite value (" + nonFiniteText(value) + ")");
    }
    return value;
}

label toLabel(double value)
{
    return static_cast<label>(std::llround(value));
}

} // namespace

void writeParticleFile(const std::filesystem::path& file, const ParticleFile& data,
                       WriteFormat format)
{
    auto poly = toPolyData(file, data);

    if (file.has_parent_path())
    {
        std::error_code ec;
        std::filesystem::create_directories(file.parent_path(), ec);
        if (ec)
        {
            throw FatalError("cannot create folder '" + file.parent_path().string() + "' for '" +
                             file.string() + "': " + ec.message());
        }
    }

    const auto temporary = temporaryPathFor(file);
    vtkNew<MessageCollector> collector;
    vtkNew<vtkXMLPolyDataWriter> writer;
    observe(writer, collector);
    writer->SetFileName(temporary.string().c_str());
    writer->SetInputData(poly);
    writer->SetHeaderTypeToUInt64();
    if (format == WriteFormat::binary)
    {
        writer->SetDataModeToAppended();
        writer->EncodeAppendedDataOff();
        writer->SetCompressorTypeToZLib();
        // The fastest level: a solver writes often, and level 1 gives most of
        // zlib's size reduction on particle fields for a fraction of its time.
        writer->SetCompressionLevel(1);
    }
    else
    {
        writer->SetDataModeToAscii();
        writer->SetCompressorTypeToNone();
    }

    const int ok = writer->Write();
    if (ok != 1 || collector->errors > 0)
    {
        std::error_code ec;
        std::filesystem::remove(temporary, ec);
        throw FatalError(
            "cannot write particle file '" + file.string() + "'" +
            (collector->messages.empty() ? std::string() : ": " + collector->messages));
    }
    commitTemporary(temporary, file);
}

ParticleFile readParticleFile(const std::filesystem::path& file)
{
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
    {
        throw FatalError(
            "cannot read particle file '" + file.string() +
            "': " + (std::filesystem::exists(file, ec) ? "not a regular file" : "no such file"));
    }

    vtkNew<MessageCollector> collector;
    vtkNew<vtkXMLPolyDataReader> reader;
    observe(reader, collector);
    reader->SetReaderErrorObserver(collector);
    reader->SetParserErrorObserver(collector);
    if (!reader->CanReadFile(file.string().c_str()))
    {
        throw FatalError("cannot read particle file '" + file.string() +
                         "': not a VTK XML polydata (.vtp) file");
    }
    reader->SetFileName(file.string().c_str());
    reader->Update();
    vtkPolyData* poly = reader->GetOutput();
    if (collector->errors > 0 || poly == nullptr)
    {
        throw FatalError(
            "cannot read particle file '" + file.string() + "'" +
            (collector->messages.empty() ? std::string() : ": " + collector->messages));
    }

    const vtkIdType n = poly->GetNumberOfPoints();
    vtkPointData* pd = poly->GetPointData();

    vtkDataArray* velocity = requiredArray(pd, file, "U", n, dim);
    vtkDataArray* pressure = requiredArray(pd, file, "p", n, 1);
    vtkDataArray* density = requiredArray(pd, file, "rho", n, 1);
    vtkDataArray* type = requiredArray(pd, file, "type", n, 1);
    vtkDataArray* id = requiredArray(pd, file, "id", n, 1);
    vtkDataArray* wallId = optionalArray(pd, file, "wallId", n);
    vtkDataArray* freeSurface = optionalArray(pd, file, "freeSurface", n);

    ParticleFile data;
    ParticleSet& particles = data.particles;
    particles.resize(static_cast<std::size_t>(n));
    const int velocityComponents = velocity->GetNumberOfComponents();
    for (vtkIdType i = 0; i < n; ++i)
    {
        const auto k = static_cast<std::size_t>(i);
        // The id first: the messages about the other arrays name it.
        const double idValue = id->GetComponent(i, 0);
        requireFinite(file, "point array 'id'", i, std::nullopt, idValue);
        particles.id[k] = toLabel(idValue);
        const label pid = particles.id[k];

        // Every component is checked, also those a 2D build does not use (z):
        // a NaN there means the file is damaged all the same.
        double xyz[3];
        poly->GetPoint(i, xyz);
        for (int c = 0; c < 3; ++c)
        {
            requireFinite(file, "the positions (Points)", i, pid, xyz[c], c, 3);
        }
        for (int c = 0; c < velocityComponents; ++c)
        {
            requireFinite(file, "point array 'U'", i, pid, velocity->GetComponent(i, c), c,
                          velocityComponents);
        }
        for (int d = 0; d < dim; ++d)
        {
            particles.position[k][d] = xyz[d];
            particles.velocity[k][d] = velocity->GetComponent(i, d);
        }
        particles.pressure[k] = pressure->GetComponent(i, 0);
        requireFinite(file, "point array 'p'", i, pid, particles.pressure[k]);
        particles.density[k] = density->GetComponent(i, 0);
        requireFinite(file, "point array 'rho'", i, pid, particles.density[k]);
        const double t = type->GetComponent(i, 0);
        requireFinite(file, "point array 'type'", i, pid, t);
        if (t < 0 || t > 255 || t != std::floor(t))
        {
            throw FatalError("'" + file.string() + "': point array 'type' has the value " +
                             exactNumber(t) + " at point " + std::to_string(i) +
                             "; expected a particle type code (0 fluid, 1 wall, 2 dummy)");
        }
        particles.type[k] = static_cast<std::uint8_t>(t);
        particles.wallId[k] = -1;
        if (wallId != nullptr)
        {
            const double w = wallId->GetComponent(i, 0);
            requireFinite(file, "point array 'wallId'", i, pid, w);
            particles.wallId[k] = toLabel(w);
        }
        particles.freeSurface[k] = 0;
        if (freeSurface != nullptr)
        {
            const double f = freeSurface->GetComponent(i, 0);
            requireFinite(file, "point array 'freeSurface'", i, pid, f);
            particles.freeSurface[k] = f != 0 ? 1 : 0;
        }
    }

    for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
    {
        vtkDataArray* array = pd->GetArray(a);
        if (array == nullptr || array->GetName() == nullptr ||
            array->GetNumberOfComponents() != 1 || array->GetNumberOfTuples() != n)
        {
            continue;
        }
        const std::string name = array->GetName();
        if (name.empty() || standardArrayNames().count(name) != 0)
        {
            continue;
        }
        std::vector<double> values(static_cast<std::size_t>(n));
        for (vtkIdType i = 0; i < n; ++i)
        {
            const auto k = static_cast<std::size_t>(i);
            values[k] = array->GetComponent(i, 0);
            requireFinite(file, "point array '" + name + "'", i, particles.id[k], values[k]);
        }
        data.extraScalars[name] = std::move(values);
    }

    data.time = fieldScalar(file, poly->GetFieldData(), "TimeValue");
    particles.spacing = fieldScalar(file, poly->GetFieldData(), "spacing");
    if (vtkFieldData* fd = poly->GetFieldData())
    {
        for (int a = 0; a < fd->GetNumberOfArrays(); ++a)
        {
            vtkDataArray* array = fd->GetArray(a);
            if (array == nullptr || array->GetName() == nullptr ||
                array->GetNumberOfTuples() != 1 || array->GetNumberOfComponents() != 1)
            {
                continue;
            }
            const std::string name = array->GetName();
            if (name != "TimeValue" && name != "spacing")
            {
                data.fieldScalars[name] = fieldScalar(file, fd, name.c_str());
            }
        }
    }
    return data;
}

void writeTimeSeriesIndex(const std::filesystem::path& caseDir,
                          const std::vector<std::pair<double, std::string>>& entries)
{
    std::ostringstream series;
    series << "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [";
    for (std::size_t i = 0; i < entries.size(); ++i)
    {
        series << (i == 0 ? "\n" : ",\n") << "    { \"name\" : \"" << jsonEscape(entries[i].second)
               << "\", \"time\" : " << exactNumber(entries[i].first) << " }";
    }
    series << (entries.empty() ? "]\n}\n" : "\n  ]\n}\n");
    writeFileAtomically(caseDir / "particles.vtp.series", series.str());

    std::ostringstream pvd;
    pvd << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "  <Collection>\n";
    for (const auto& [time, name] : entries)
    {
        pvd << "    <DataSet timestep=\"" << exactNumber(time) << "\" group=\"\" part=\"0\" file=\""
            << xmlEscape(name) << "\"/>\n";
    }
    pvd << "  </Collection>\n</VTKFile>\n";
    writeFileAtomically(caseDir / "particles.pvd", pvd.str());
}

} // namespace isph
