#include "io/ParticleFile.hpp"

#include "core/AtomicFile.hpp"
#include "core/FatalError.hpp"
#include "io/VtkMessageCollector.hpp"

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
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <new>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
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
    fd->AddArray(fieldValue("dimension", dim));
    for (const auto& [name, value] : data.fieldScalars)
    {
        if (name == "TimeValue" || name == "spacing" || name == "dimension")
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

// ---------------------------------------------------------------------------
// What a file declares, checked against its size before VTK reads it.  VTK's
// XML reader allocates what the XML and the binary headers declare before it
// reads the data: arrays of NumberOfPoints x NumberOfComponents values, and
// for compressed binary data the blocks each header names.  A damaged file
// of a few bytes can so ask for terabytes.  A file holds at most about 1100
// bytes of data per byte (zlib's limit is 1032:1, LZ4's 255:1), so whatever
// declares more than that is damaged: FatalError before anything is allocated.
// ---------------------------------------------------------------------------

constexpr std::uint64_t maxExpansion = 1100;

std::uint64_t saturatingProduct(std::uint64_t a, std::uint64_t b)
{
    if (a != 0 && b > UINT64_MAX / a)
    {
        return UINT64_MAX;
    }
    return a * b;
}

std::uint64_t saturatingSum(std::uint64_t a, std::uint64_t b)
{
    return b > UINT64_MAX - a ? UINT64_MAX : a + b;
}

// A non-negative integer attribute; `fallback` when absent or not one (VTK
// then reports it, or uses its own default).
std::uint64_t countAttribute(vtkXMLDataElement* e, const char* name, std::uint64_t fallback)
{
    const char* text = e->GetAttribute(name);
    if (text == nullptr)
    {
        return fallback;
    }
    while (*text == ' ')
    {
        ++text;
    }
    if (*text < '0' || *text > '9')
    {
        return fallback;
    }
    errno = 0;
    char* end = nullptr;
    const unsigned long long value = std::strtoull(text, &end, 10);
    return errno == ERANGE ? UINT64_MAX : static_cast<std::uint64_t>(value);
}

// The array types VTK's XML reader knows; it dereferences the null array it
// makes of any other type (VTK 9.1), so the check rejects them first.
bool knownType(const char* type)
{
    static const std::set<std::string> known{"Int8",    "UInt8",  "Char",  "Int16",  "UInt16",
                                             "Int32",   "UInt32", "Int64", "UInt64", "Float32",
                                             "Float64", "String", "Bit",   "IdType"};
    return type != nullptr && known.count(type) != 0;
}

std::uint64_t wordSizeOf(const char* type)
{
    if (type == nullptr)
    {
        return 8;
    }
    const std::string t(type);
    if (t == "Int8" || t == "UInt8" || t == "Char" || t == "Bit" || t == "String")
    {
        return 1;
    }
    if (t == "Int16" || t == "UInt16")
    {
        return 2;
    }
    if (t == "Int32" || t == "UInt32" || t == "Float32")
    {
        return 4;
    }
    return 8;
}

bool isName(vtkXMLDataElement* e, const char* name)
{
    return e != nullptr && e->GetName() != nullptr && std::strcmp(e->GetName(), name) == 0;
}

class DeclaredSizes
{
public:
    DeclaredSizes(const std::filesystem::path& file, std::uint64_t fileSize,
                  vtkXMLDataParser* parser)
        : file_(file), fileSize_(fileSize), in_(file, std::ios::binary), parser_(parser)
    {
        budget_ = saturatingSum(saturatingProduct(fileSize, maxExpansion), 1 << 20);
    }

    void check()
    {
        vtkXMLDataElement* root = parser_ != nullptr ? parser_->GetRootElement() : nullptr;
        if (root == nullptr)
        {
            return; // VTK has reported why
        }
        const char* order = root->GetAttribute("byte_order");
        bigEndian_ = order != nullptr && std::strcmp(order, "BigEndian") == 0;
        const char* header = root->GetAttribute("header_type");
        headerWord_ = header != nullptr && std::strcmp(header, "UInt64") == 0 ? 8 : 4;
        const char* compressor = root->GetAttribute("compressor");
        compressed_ = compressor != nullptr && *compressor != '\0';
        for (int i = 0; i < root->GetNumberOfNestedElements(); ++i)
        {
            vtkXMLDataElement* e = root->GetNestedElement(i);
            if (isName(e, "AppendedData"))
            {
                const char* encoding = e->GetAttribute("encoding");
                appendedBase64_ = encoding == nullptr || std::strcmp(encoding, "raw") != 0;
            }
        }
        for (int i = 0; i < root->GetNumberOfNestedElements(); ++i)
        {
            vtkXMLDataElement* data = root->GetNestedElement(i);
            if (!isName(data, "PolyData"))
            {
                continue;
            }
            std::uint64_t points = 0;
            std::uint64_t cells = 0;
            for (int j = 0; j < data->GetNumberOfNestedElements(); ++j)
            {
                vtkXMLDataElement* piece = data->GetNestedElement(j);
                if (isName(piece, "Piece"))
                {
                    points = saturatingSum(points, countAttribute(piece, "NumberOfPoints", 0));
                    for (const char* kind :
                         {"NumberOfVerts", "NumberOfLines", "NumberOfStrips", "NumberOfPolys"})
                    {
                        cells = saturatingSum(cells, countAttribute(piece, kind, 0));
                    }
                }
            }
            // Every array as if it had the whole output's tuples: VTK sizes
            // the output's arrays by the sum over the pieces.
            for (int j = 0; j < data->GetNumberOfNestedElements(); ++j)
            {
                vtkXMLDataElement* part = data->GetNestedElement(j);
                if (isName(part, "FieldData"))
                {
                    arrays(part, std::nullopt);
                }
                else if (isName(part, "Piece"))
                {
                    for (int k = 0; k < part->GetNumberOfNestedElements(); ++k)
                    {
                        vtkXMLDataElement* group = part->GetNestedElement(k);
                        if (isName(group, "PointData") || isName(group, "Points"))
                        {
                            arrays(group, points);
                        }
                        else if (isName(group, "CellData"))
                        {
                            arrays(group, cells);
                        }
                        else if (isName(group, "FieldData"))
                        {
                            arrays(group, std::nullopt);
                        }
                        else
                        {
                            // Verts, Lines, Strips, Polys: offsets have a
                            // tuple a cell; the connectivity's length is data.
                            arrays(group, cells);
                        }
                    }
                }
            }
            if (saturatingProduct(points, 3) > budget_)
            {
                fail("declares " + std::to_string(points) + " points");
            }
        }
    }

private:
    [[noreturn]] void damaged(const std::string& what) const
    {
        throw FatalError("cannot read particle file '" + file_.string() + "': " + what +
                         " (the file is damaged)");
    }

    [[noreturn]] void fail(const std::string& what) const
    {
        throw FatalError("cannot read particle file '" + file_.string() + "': it " + what +
                         ", more than a file of " + std::to_string(fileSize_) +
                         " bytes can hold (the file is damaged)");
    }

    // tuples: the group's (points or cells), or none for field data, whose
    // arrays say NumberOfTuples.
    void arrays(vtkXMLDataElement* group, std::optional<std::uint64_t> tuples)
    {
        for (int i = 0; i < group->GetNumberOfNestedElements(); ++i)
        {
            vtkXMLDataElement* a = group->GetNestedElement(i);
            const char* name = a->GetAttribute("Name");
            const std::string label = "array '" + std::string(name != nullptr ? name : "") + "'";
            // VTK (9.1) dereferences the null array it makes of anything else.
            if (!isName(a, "DataArray") && !isName(a, "Array"))
            {
                damaged(std::string("its ") + group->GetName() + " holds an element <" +
                        (a->GetName() != nullptr ? a->GetName() : "") + ">, not a <DataArray>");
            }
            if (!knownType(a->GetAttribute("type")))
            {
                const char* type = a->GetAttribute("type");
                damaged("its " + label + " has the type '" + (type != nullptr ? type : "") +
                        "', not one of VTK's (Float64, Int64, UInt8, ...)");
            }
            const std::uint64_t components =
                std::max<std::uint64_t>(1, countAttribute(a, "NumberOfComponents", 1));
            // Points have 3 components; VTK (9.1) leaks on any other number.
            if (isName(group, "Points") && components != 3)
            {
                damaged("its Points array has " + std::to_string(components) +
                        " components, not 3");
            }
            const bool connectivity = name != nullptr && std::strcmp(name, "connectivity") == 0;
            if (!connectivity)
            {
                const std::uint64_t n = tuples ? *tuples : countAttribute(a, "NumberOfTuples", 0);
                const std::uint64_t bytes = saturatingProduct(saturatingProduct(n, components),
                                                              wordSizeOf(a->GetAttribute("type")));
                declared_ = saturatingSum(declared_, bytes);
                if (bytes > budget_ || declared_ > budget_)
                {
                    fail("declares " + label + " of " + std::to_string(n) + " tuples of " +
                         std::to_string(components) + " components (" +
                         (declared_ == UINT64_MAX ? std::string("more than 2^64")
                                                  : std::to_string(declared_)) +
                         " bytes of arrays in all)");
                }
            }
            if (compressed_)
            {
                compressionHeader(a, label);
            }
        }
    }

    // The header of compressed binary data: the number of blocks, the block
    // size, the last block's size, then each block's compressed size.
    void compressionHeader(vtkXMLDataElement* a, const std::string& label)
    {
        // Where VTK (9.1) reads the data: appended when the array has an
        // offset attribute (whatever its format says, and from the file's
        // start when there is no AppendedData), else inline, binary only for
        // format "binary"; the offset read as a stream reads it.
        std::int64_t position = 0;
        bool base64 = true;
        std::int64_t offset = 0;
        const char* offsetText = a->GetAttribute("offset");
        std::istringstream offsetStream(offsetText != nullptr ? offsetText : "");
        if (offsetText != nullptr && (offsetStream >> offset))
        {
            const std::int64_t start =
                std::max<std::int64_t>(0, parser_->GetAppendedDataPosition());
            if ((offset < 0 && -offset > start) ||
                (offset > 0 && static_cast<std::uint64_t>(offset) >= fileSize_))
            {
                return; // VTK cannot seek there
            }
            position = start + offset;
            base64 = appendedBase64_;
        }
        else
        {
            const char* format = a->GetAttribute("format");
            if (format == nullptr || std::strcmp(format, "binary") != 0)
            {
                return; // ascii
            }
            // Inline: after the tag's '>' and white space, as VTK looks for it.
            in_.clear();
            in_.seekg(a->GetXMLByteIndex());
            char c = 0;
            while (in_.get(c) && c != '>')
            {
            }
            while (in_.get(c) && std::isspace(static_cast<unsigned char>(c)))
            {
            }
            if (!in_)
            {
                return;
            }
            position = static_cast<std::int64_t>(in_.tellg()) - 1;
        }
        if (position < 0 || static_cast<std::uint64_t>(position) >= fileSize_)
        {
            return;
        }
        std::vector<std::uint64_t> words;
        if (!readWords(position, 3, base64, words))
        {
            return; // too short: VTK reports it
        }
        const std::uint64_t blocks = words[0];
        const std::uint64_t blockSize = words[1];
        const std::uint64_t lastSize = words[2];
        // VTK (9.1) sums the blocks to (blocks - 1) x blockSize + lastSize,
        // negative for no block or a last block longer than a block, and then
        // reads a block that is not there.
        if ((blocks == 0 && lastSize != 0) || lastSize > blockSize)
        {
            damaged("its " + label + " has a compression header of " + std::to_string(blocks) +
                    " blocks of " + std::to_string(blockSize) + " bytes, the last of " +
                    std::to_string(lastSize));
        }
        const std::uint64_t left = fileSize_ - static_cast<std::uint64_t>(position);
        const std::uint64_t headerBytes = saturatingProduct(saturatingSum(blocks, 3), headerWord_);
        if ((base64 ? saturatingProduct(headerBytes / 3, 4) : headerBytes) > left)
        {
            fail("declares " + label + " in " + std::to_string(blocks) + " compressed blocks");
        }
        if (!readWords(position, static_cast<std::size_t>(blocks + 3), base64, words))
        {
            return;
        }
        std::uint64_t total = 0;
        for (std::uint64_t b = 0; b < blocks; ++b)
        {
            const std::uint64_t compressedSize = words[3 + b];
            total = saturatingSum(total, compressedSize);
            const bool last = b + 1 == blocks && lastSize != 0;
            const std::uint64_t size = last ? lastSize : blockSize;
            if (compressedSize > left || total > left ||
                size > saturatingSum(saturatingProduct(compressedSize, maxExpansion), 1024))
            {
                fail("declares " + label + " with a compressed block of " +
                     std::to_string(compressedSize) + " bytes holding " + std::to_string(size));
            }
        }
    }

    // `count` header words at `position`, raw or base64 (VTK encodes the
    // header as one base64 run); false when the file is too short or the
    // text is not base64.
    bool readWords(std::int64_t position, std::size_t count, bool base64,
                   std::vector<std::uint64_t>& words)
    {
        const std::size_t bytes = count * headerWord_;
        std::string raw;
        in_.clear();
        in_.seekg(position);
        if (base64)
        {
            const std::size_t chars = (bytes + 2) / 3 * 4;
            std::string text(chars, '\0');
            if (!in_.read(text.data(), static_cast<std::streamsize>(chars)))
            {
                return false;
            }
            for (std::size_t i = 0; i < chars; i += 4)
            {
                std::uint32_t group = 0;
                int pad = 0;
                for (std::size_t k = 0; k < 4; ++k)
                {
                    const char c = text[i + k];
                    int v = 0;
                    if (c >= 'A' && c <= 'Z')
                        v = c - 'A';
                    else if (c >= 'a' && c <= 'z')
                        v = c - 'a' + 26;
                    else if (c >= '0' && c <= '9')
                        v = c - '0' + 52;
                    else if (c == '+')
                        v = 62;
                    else if (c == '/')
                        v = 63;
                    else if (c == '=')
                        ++pad;
                    else
                        return false;
                    group = (group << 6) | static_cast<std::uint32_t>(v);
                }
                for (int k = 0; k < 3 - pad; ++k)
                {
                    raw += static_cast<char>((group >> (16 - 8 * k)) & 0xff);
                }
            }
            if (raw.size() < bytes)
            {
                return false;
            }
        }
        else
        {
            raw.assign(bytes, '\0');
            if (!in_.read(raw.data(), static_cast<std::streamsize>(bytes)))
            {
                return false;
            }
        }
        words.assign(count, 0);
        for (std::size_t w = 0; w < count; ++w)
        {
            std::uint64_t value = 0;
            for (std::size_t k = 0; k < headerWord_; ++k)
            {
                const std::size_t byte = bigEndian_ ? k : headerWord_ - 1 - k;
                value = (value << 8) | static_cast<unsigned char>(raw[w * headerWord_ + byte]);
            }
            words[w] = value;
        }
        return true;
    }

    const std::filesystem::path& file_;
    std::uint64_t fileSize_;
    std::ifstream in_;
    vtkXMLDataParser* parser_;
    std::uint64_t budget_ = 0;
    std::uint64_t declared_ = 0;
    bool bigEndian_ = false;
    std::size_t headerWord_ = 4;
    bool compressed_ = false;
    bool appendedBase64_ = true;
};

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
    vtkNew<VtkMessageCollector> collector;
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

namespace
{
// The file's polydata, read with every check of its structure and sizes; the
// arrays are the caller's to check.
vtkSmartPointer<vtkPolyData> readCheckedPolyData(const std::filesystem::path& file)
{
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
    {
        throw FatalError(
            "cannot read particle file '" + file.string() +
            "': " + (std::filesystem::exists(file, ec) ? "not a regular file" : "no such file"));
    }

    vtkNew<VtkMessageCollector> collector;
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
    const auto readFailed = [&file](const char* why)
    {
        return FatalError("cannot read particle file '" + file.string() + "': " + why +
                          " (the file is damaged)");
    };
    try
    {
        // The XML parsed on its own first and its sizes checked: the reader
        // reads arrays already while it gathers its information (field data
        // such as TimeValue), so the check comes before the reader runs.
        {
            vtkNew<VtkMessageCollector> ignored; // the reader reports the same
            vtkNew<vtkXMLDataParser> parser;
            observe(parser, ignored);
            std::ifstream xml(file, std::ios::binary);
            parser->SetStream(&xml);
            if (parser->Parse() != 0)
            {
                const std::uint64_t size = std::filesystem::file_size(file, ec);
                DeclaredSizes(file, ec ? 0 : size, parser).check();
            }
        }
        reader->Update();
    }
    catch (const std::bad_alloc&)
    {
        throw readFailed("its sizes ask for more memory than there is");
    }
    catch (const std::length_error&)
    {
        throw readFailed("its sizes ask for more memory than there is");
    }
    vtkSmartPointer<vtkPolyData> poly = reader->GetOutput();
    if (collector->errors > 0 || poly == nullptr)
    {
        throw FatalError(
            "cannot read particle file '" + file.string() + "'" +
            (collector->messages.empty() ? std::string() : ": " + collector->messages));
    }
    return poly;
}

// Field data "dimension": 2 when absent (every file before 3D cases).
int fileDimension(const std::filesystem::path& file, vtkFieldData* fd)
{
    if (fd == nullptr || fd->GetArray("dimension") == nullptr)
        return 2;
    const double value = fieldScalar(file, fd, "dimension");
    if (value != 2 && value != 3)
        throw FatalError("cannot read particle file '" + file.string() +
                         "': field data 'dimension' is " + std::to_string(value) +
                         ", expected 2 or 3");
    return static_cast<int>(value);
}
} // namespace

int particleFileDimension(const std::filesystem::path& file)
{
    const vtkSmartPointer<vtkPolyData> poly = readCheckedPolyData(file);
    return fileDimension(file, poly->GetFieldData());
}

ParticleFile readParticleFile(const std::filesystem::path& file)
{
    const vtkSmartPointer<vtkPolyData> poly = readCheckedPolyData(file);
    const int fileDim = fileDimension(file, poly->GetFieldData());
    if (fileDim != dim)
    {
        throw FatalError(
            "particle file '" + file.string() + "' holds a " + std::to_string(fileDim) +
            "D case and this is the " + std::to_string(dim) +
            "D build of the program: the case's " + "system/particleSetupDict says 'dimension " +
            std::to_string(dim) + "' (or does not say 3) while its particles were made in " +
            std::to_string(fileDim) + "D; run particleSetup again or correct " + "the keyword");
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
            if (name != "TimeValue" && name != "spacing" && name != "dimension")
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
