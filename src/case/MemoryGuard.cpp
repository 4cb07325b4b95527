#include "case/MemoryGuard.hpp"

#include "core/FatalError.hpp"
#include "setup/ParticleBudget.hpp"

#include <fstream>
#include <sstream>

namespace isph
{

void checkMemoryFor(std::size_t particles, double availableBytes, const std::string& file)
{
    const double needed = static_cast<double>(particles) * solverBytesPerParticle;
    if (!(availableBytes > 0) || needed <= availableBytes)
        return;
    std::ostringstream m;
    m.precision(3);
    m << file << ": " << particles << " particles need about " << needed / 1e9
      << " GB in isphFoam (about " << solverBytesPerParticle << " bytes a particle), more than the "
      << availableBytes / 1e9
      << " GB this machine has available (MemAvailable, /proc/meminfo): coarsen the spacing in "
         "system/particleSetupDict or run on a larger machine";
    throw FatalError(m.str());
}

double availableMemoryBytes()
{
    std::ifstream in("/proc/meminfo");
    std::string key;
    double value = 0;
    std::string unit;
    while (in >> key >> value >> unit)
    {
        if (key == "MemAvailable:")
            return value * 1024;
    }
    return 0;
}

} // namespace isph
