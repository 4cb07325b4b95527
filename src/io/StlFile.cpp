#include "io/StlFile.hpp"

#include "core/FatalError.hpp"
#include "io/VtkMessageCollector.hpp"

#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>

#include <string>
#include <system_error>

namespace isph
{

TriangleMesh readStlFile(const std::filesystem::path& file)
{
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
    {
        throw FatalError(
            "cannot read STL file '" + file.string() +
            "': " + (std::filesystem::exists(file, ec) ? "not a regular file" : "no such file"));
    }
    vtkNew<VtkMessageCollector> collector;
    vtkNew<vtkSTLReader> reader;
    observe(reader, collector);
    reader->SetFileName(file.string().c_str());
    reader->MergingOn();
    reader->Update();
    vtkPolyData* surface = reader->GetOutput();
    const auto fail = [&](const std::string& what)
    {
        throw FatalError(
            "cannot read STL file '" + file.string() + "': " + what +
            (collector->messages.empty() ? std::string() : " (" + collector->messages + ")"));
    };
    if (collector->errors > 0 || surface == nullptr || surface->GetPolys() == nullptr)
    {
        fail("not a readable STL file");
    }
    TriangleMesh mesh;
    vtkPoints* points = surface->GetPoints();
    const vtkIdType vertexCount = points ? points->GetNumberOfPoints() : 0;
    mesh.vertices.reserve(static_cast<std::size_t>(vertexCount));
    for (vtkIdType i = 0; i < vertexCount; ++i)
    {
        double x[3];
        points->GetPoint(i, x);
        mesh.vertices.emplace_back(x[0], x[1], x[2]);
    }
    vtkCellArray* polys = surface->GetPolys();
    vtkNew<vtkIdList> corners;
    polys->InitTraversal();
    while (polys->GetNextCell(corners))
    {
        if (corners->GetNumberOfIds() != 3)
        {
            fail("a facet with " + std::to_string(corners->GetNumberOfIds()) + " corners");
        }
        mesh.triangles.push_back({static_cast<int>(corners->GetId(0)),
                                  static_cast<int>(corners->GetId(1)),
                                  static_cast<int>(corners->GetId(2))});
    }
    if (mesh.triangles.empty())
    {
        fail("it holds no triangle");
    }
    return mesh;
}

} // namespace isph
