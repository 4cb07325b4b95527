#include "dynamics/SphModel.hpp"

namespace isph
{

scalar latticeParticleMass(const SmoothingKernel& kernel, scalar spacing, scalar rho0)
{
    return rho0 / kernel.latticeSums(spacing).W;
}

} // namespace isph
