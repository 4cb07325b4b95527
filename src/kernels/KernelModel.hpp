#pragma once
// The kernel family of system/sphSchemes:
//   kernel { type cubicSpline; smoothingLengthRatio 1.3; gradient latticeNormalised; }
// h = smoothingLengthRatio dx.  gradient: `plain` (the default, the
// reference paper's) is W's derivative; `latticeNormalised` scales it so
// that the start lattice differentiates a linear field exactly (see
// SmoothingKernel::latticeNormalisedGradient).  The one place that reads the smoothing
// length: the solver, particleSetup (dummy layers) and the utilities take it
// from here.
#include "kernels/SmoothingKernel.hpp"

namespace isph
{

class Dictionary;

struct KernelModel
{
    SmoothingKernel::Type type = SmoothingKernel::Type::cubicSpline;
    scalar smoothingLengthRatio = 1.3; // h/dx
    bool latticeNormalisedGradient = false;

    std::string name() const { return SmoothingKernel::name(type); }
    SmoothingKernel at(scalar spacing) const
    {
        const SmoothingKernel kernel(type, smoothingLengthRatio * spacing);
        return latticeNormalisedGradient ? kernel.latticeNormalisedGradient(spacing) : kernel;
    }
};

// The kernel `sphSchemes` (the parsed system/sphSchemes) selects; types
// cubicSpline (h/dx 1.3 by default, the reference paper's) and wendlandC2
// (1.5 by default); h/dx must lie in (0.5, 4).
KernelModel readKernelModel(const Dictionary& sphSchemes);

} // namespace isph
