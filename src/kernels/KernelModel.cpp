#include "kernels/KernelModel.hpp"

#include "dictionary/ModelTable.hpp"

#include <memory>

namespace isph
{

namespace
{
std::unique_ptr<KernelModel> kernelOf(SmoothingKernel::Type type, scalar defaultRatio,
                                      const ModelCoefficients& c)
{
    auto k = std::make_unique<KernelModel>();
    k->type = type;
    k->smoothingLengthRatio = c.get<double>("smoothingLengthRatio", defaultRatio);
    // Below 0.5 dx a particle sees no neighbour; above 4 dx every sum runs
    // over hundreds of pairs for no gain in accuracy.
    c.require(k->smoothingLengthRatio > 0.5 && k->smoothingLengthRatio < 4, "smoothingLengthRatio",
              "h/dx in (0.5, 4)", k->smoothingLengthRatio);
    k->latticeNormalisedGradient =
        c.getWord("gradient", {"plain", "latticeNormalised"}, "plain") == "latticeNormalised";
    return k;
}

const ModelTable<KernelModel>& kernelTable()
{
    using T = SmoothingKernel::Type;
    static const ModelTable<KernelModel> table("kernel", "cubicSpline",
                                               {{"cubicSpline", [](const ModelCoefficients& c)
                                                 { return kernelOf(T::cubicSpline, 1.3, c); }},
                                                {"wendlandC2", [](const ModelCoefficients& c)
                                                 { return kernelOf(T::wendlandC2, 1.5, c); }}});
    return table;
}
} // namespace

KernelModel readKernelModel(const Dictionary& sphSchemes)
{
    return *kernelTable().New(sphSchemes);
}

} // namespace isph
