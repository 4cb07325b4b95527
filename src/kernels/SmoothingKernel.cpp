#include "kernels/SmoothingKernel.hpp"

#include "core/FatalError.hpp"

#include <cmath>

namespace isph
{

namespace
{
scalar normalisation(SmoothingKernel::Type type, scalar h)
{
    const scalar hd = std::pow(h, dim);
    if (type == SmoothingKernel::Type::cubicSpline)
    {
        return (dim == 2 ? 10.0 / (7.0 * M_PI) : 1.0 / M_PI) / hd;
    }
    return (dim == 2 ? 7.0 / (4.0 * M_PI) : 21.0 / (16.0 * M_PI)) / hd;
}
} // namespace

SmoothingKernel::SmoothingKernel(Type type, scalar h)
    : type_(type), h_(h), invH_(1 / h), sigma_(normalisation(type, h)), sigmaGrad_(sigma_)
{
    if (!(h > 0))
    {
        throw FatalError("smoothing length must be positive, got " + std::to_string(h));
    }
}

SmoothingKernel::LatticeSums SmoothingKernel::latticeSums(scalar spacing) const
{
    const int reach = static_cast<int>(std::ceil(radius() / spacing)) + 1;
    const int width = 2 * reach + 1;
    int total = 1;
    for (int d = 0; d < dim; ++d)
        total *= width;
    LatticeSums sums;
    for (int k = 0; k < total; ++k)
    {
        int code = k;
        Vector r;
        for (int d = 0; d < dim; ++d)
        {
            r[d] = spacing * ((code % width) - reach);
            code /= width;
        }
        const scalar distance = r.norm();
        sums.W += W(distance);
        if (distance > 0)
            sums.moment -= r[0] * r[0] * dWdr(distance) / distance;
    }
    return sums;
}

SmoothingKernel SmoothingKernel::latticeNormalisedGradient(scalar spacing) const
{
    // Each lattice point stands for the volume 1 / sum W (the lattice mass's).
    const LatticeSums sums = latticeSums(spacing);
    SmoothingKernel scaled = *this;
    scaled.gradientScale_ = gradientScale_ * sums.W / sums.moment;
    scaled.sigmaGrad_ = sigma_ * scaled.gradientScale_;
    return scaled;
}

SmoothingKernel::Type SmoothingKernel::typeFromName(const std::string& name)
{
    if (name == "cubicSpline")
        return Type::cubicSpline;
    if (name == "wendlandC2")
        return Type::wendlandC2;
    throw FatalError("unknown kernel '" + name + "': expected one of (cubicSpline wendlandC2)");
}

std::string SmoothingKernel::name(Type type)
{
    return type == Type::cubicSpline ? "cubicSpline" : "wendlandC2";
}

} // namespace isph
