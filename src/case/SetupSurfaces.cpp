#include "case/SetupSurfaces.hpp"

#include "core/FatalError.hpp"
#include "io/StlFile.hpp"

namespace isph
{

namespace
{
void readSurface(Shape3D& shape, const GeometrySource& source, const std::filesystem::path& caseDir)
{
    if (shape.kind != Shape3D::Kind::stl)
    {
        return;
    }
    const std::filesystem::path file = std::filesystem::path(shape.file).is_absolute()
                                           ? std::filesystem::path(shape.file)
                                           : caseDir / shape.file;
    try
    {
        shape.mesh = readStlFile(file);
    }
    catch (const FatalError& e)
    {
        throw FatalError(shape.fileOrigin + ": keyword 'file' of " + source.name + ": " + e.what());
    }
}
} // namespace

void readSetupSurfaces(ParticleSetupSpec& spec, const std::filesystem::path& caseDir)
{
    for (FluidRegion& region : spec.fluid)
    {
        readSurface(region.shape3D, region.source, caseDir);
    }
    for (WallSpec& wall : spec.walls)
    {
        readSurface(wall.shape3D, wall.source, caseDir);
    }
}

} // namespace isph
