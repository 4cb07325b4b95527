#pragma once
// SPH smoothing kernels with support radius 2h.  One small value class with
// the kernel chosen at run time: a switch per evaluation costs less than a
// virtual call in the pair loops and keeps every sweep kernel-agnostic.
#include "core/BranchFree.hpp"
#include "core/Types.hpp"

#include <cmath>
#include <string>

namespace isph
{

class SmoothingKernel
{
public:
    enum class Type
    {
        cubicSpline, // Monaghan & Lattanzio (1985), the reference paper's kernel
        wendlandC2   // Wendland (1995) C2, free of the pairing instability
    };

    SmoothingKernel(Type type, scalar h);

    // This kernel with its derivative scaled so that on the regular lattice
    // of spacing dx, each particle standing for the volume 1 / sum_b W_ab
    // (latticeParticleMass's), the gradient of a linear field is exact:
    // -sum_b V_b (r_a - r_b) (x) grad W_ab = I.  Unscaled it is I times a
    // factor of the kernel, h/dx and the dimension: 1.0106 for the cubic
    // spline at h/dx = 1.3 in 2D, 0.9962 in 3D (tests/unit/KernelTest.cpp).
    // The Laplacian carries the same factor, so the particles move nearly
    // alike either way (not scaled: the dummies' hydrostatic extrapolation,
    // the detector's thresholds on div r), but the pressure that moves them
    // is 1 / factor of the field: on the lattice, still water's pressure
    // comes out 1.05 % low in 2D and 0.38 % high in 3D, a 3D run 1.4 %
    // above its 2D section.  W is unchanged: the derivative differs from
    // W's by the factor.
    SmoothingKernel latticeNormalisedGradient(scalar spacing) const;

    // Over the regular lattice of spacing dx within reach of a point of it:
    // sum_b W(r_b), and one diagonal entry of -sum_b r_b (x) grad W (the
    // others are equal by symmetry), sum_b x_b^2 (-dW/dr / r).
    struct LatticeSums
    {
        scalar W = 0;
        scalar moment = 0;
    };
    LatticeSums latticeSums(scalar spacing) const;

    // The factor the derivatives carry (1 unless latticeNormalisedGradient).
    scalar gradientScale() const { return gradientScale_; }

    // "cubicSpline" | "wendlandC2"; FatalError otherwise (naming the allowed).
    static Type typeFromName(const std::string& name);
    static std::string name(Type type);

    Type type() const { return type_; }
    scalar h() const { return h_; }
    scalar radius() const { return 2 * h_; }

    // The kernel and its derivatives are written without branches on r:
    // each piece is evaluated and one is selected, and beyond the support
    // the outer piece's factor max(0, .) makes the value exactly zero.  In
    // a flowing particle cloud which piece a pair falls in is random, and a
    // branch on it is mispredicted (the dam break's density sweep ran three
    // times slower at t = 0.32 s than on the start lattice with the same
    // instructions).  Inside the support the values
    // are those of the piecewise formulas to the last bit.
    scalar W(scalar r) const
    {
        const scalar q = r * invH_;
        if (type_ == Type::cubicSpline)
        {
            const scalar s = branchFree::atLeast(2 - q, 0);
            const scalar inner = sigma_ * (1 - 1.5 * q * q + 0.75 * q * q * q);
            const scalar outer = sigma_ * 0.25 * s * s * s;
            return branchFree::selectBelow(q, 1, inner, outer);
        }
        const scalar s = branchFree::atLeast(1 - 0.5 * q, 0);
        return sigma_ * s * s * s * s * (2 * q + 1);
    }

    scalar dWdr(scalar r) const
    {
        const scalar q = r * invH_;
        if (type_ == Type::cubicSpline)
        {
            const scalar s = branchFree::atLeast(2 - q, 0);
            const scalar inner = sigmaGrad_ * invH_ * (-3 * q + 2.25 * q * q);
            const scalar outer = -sigmaGrad_ * invH_ * 0.75 * s * s;
            return branchFree::selectBelow(q, 1, inner, outer);
        }
        const scalar s = branchFree::atLeast(1 - 0.5 * q, 0);
        return -sigmaGrad_ * invH_ * 5 * q * s * s * s;
    }

    // dW/dr / r, so that grad_a W_ab = gradientFactor(r) r_ab.  Written in q
    // without the division by r where the kernel allows (the cubic spline's
    // inner part, all of Wendland C2): the pair sweeps are bound by their
    // divisions and square roots.  Finite at r = 0 for Wendland C2 and the
    // cubic spline's inner part; callers skip r = 0 all the same.
    scalar gradientFactor(scalar r) const
    {
        const scalar q = r * invH_;
        const scalar c = sigmaGrad_ * invH_ * invH_;
        if (type_ == Type::cubicSpline)
        {
            const scalar s = branchFree::atLeast(2 - q, 0);
            const scalar inner = c * (-3 + 2.25 * q);
            // q < 1 selects the inner piece: the outer one divides by
            // max(q, 1) so that it is finite at q = 0 too.
            const scalar outer = -c * 0.75 * s * s / branchFree::atLeast(q, 1);
            return branchFree::selectBelow(q, 1, inner, outer);
        }
        const scalar s = branchFree::atLeast(1 - 0.5 * q, 0);
        return -c * 5 * s * s * s;
    }

    // grad_a W_ab for r_ab = r_a - r_b at distance r > 0.
    Vector gradW(const Vector& rab, scalar r) const
    {
        return r > 0 ? Vector(rab * gradientFactor(r)) : Vector(Vector::Zero());
    }

private:
    Type type_;
    scalar h_;
    scalar invH_;
    scalar sigma_; // dimension-dependent normalisation
    scalar gradientScale_ = 1;
    scalar sigmaGrad_; // sigma_ gradientScale_, the derivatives' factor
};

} // namespace isph
