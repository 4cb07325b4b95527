#pragma once
// The STL surfaces a 3D particleSetupDict names (fluid regions and walls of
// type stl; Shape3D.hpp) read into its spec, so that the generator, which
// touches no file, finds their triangles there.
#include "setup/ParticleSetupSpec.hpp"

#include <filesystem>

namespace isph
{

// Each stl shape's file, relative to caseDir (or absolute), into its mesh.
// A missing or unreadable file is a FatalError naming the file and the
// dictionary line that names it.
void readSetupSurfaces(ParticleSetupSpec& spec, const std::filesystem::path& caseDir);

} // namespace isph
