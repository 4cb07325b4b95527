#pragma once
// isphFoam refuses a case whose memory it cannot hold, before it allocates
// the solver's fields: the estimate (setup/ParticleBudget.hpp's bytes per
// particle in the solver, measured on the dam break) against the memory the
// machine has available (/proc/meminfo MemAvailable).
#include <cstddef>
#include <string>

namespace isph
{

// FatalError naming both figures and `file` (the particle file) when
// particles x solverBytesPerParticle exceeds availableBytes; availableBytes 0
// (unknown) passes.
void checkMemoryFor(std::size_t particles, double availableBytes, const std::string& file);

// MemAvailable of /proc/meminfo in bytes, 0 when it cannot be read.
double availableMemoryBytes();

} // namespace isph
