#pragma once
// Test scenes for the wall forces: the Wendland C2 model (h = 1.5 dx, the
// lattice-consistent mass) and a lattice block of fluid against a left wall
// and on a floor, in any dimension.
#include "core/Types.hpp"
#include "dynamics/SphModel.hpp"
#include "particles/ParticleSet.hpp"

#include <array>

namespace isph::test
{

inline SphModel wendlandModel(scalar dx)
{
    SphModel m;
    m.spacing = dx;
    m.rho0 = 1000;
    m.kernel = SmoothingKernel(SmoothingKernel::Type::wendlandC2, 1.5 * dx);
    m.mass = latticeParticleMass(m.kernel, dx, m.rho0);
    return m;
}

// A lattice block of fluid, n[0] x n[1] (x n[2]) particles of spacing dx
// from the origin, on a floor (y < 0) and against a left wall (x < 0), each
// `layers` deep and reaching `layers` past the fluid elsewhere; the layer
// next to the fluid is wall, the rest dummy.  Any dimension.
inline ParticleSet tankBlock(scalar dx, const std::array<int, 3>& n, int layers, const SphModel& m)
{
    ParticleSet p;
    p.spacing = dx;
    std::array<int, 3> lo{-layers, -layers, 0}, hi{n[0] + layers, n[1] + layers, 1};
    if (dim == 3)
    {
        lo[2] = -layers;
        hi[2] = n[2] + layers;
    }
    label id = 0;
    for (int k = lo[2]; k < hi[2]; ++k)
        for (int j = lo[1]; j < hi[1]; ++j)
            for (int i = lo[0]; i < hi[0]; ++i)
            {
                const bool fluid =
                    i >= 0 && j >= 0 && i < n[0] && j < n[1] && (dim == 2 || (k >= 0 && k < n[2]));
                const bool solid = (i < 0 || j < 0) && j < n[1];
                if (!fluid && !solid)
                    continue;
                Vector r = Vector::Zero();
                r[0] = (i + 0.5) * dx;
                r[1] = (j + 0.5) * dx;
                if (dim == 3)
                    r[dim - 1] = (k + 0.5) * dx;
                const bool wall = solid && (i == -1 || j == -1);
                p.add(r,
                      fluid  ? ParticleType::fluid
                      : wall ? ParticleType::wall
                             : ParticleType::dummy,
                      id++, Vector::Zero(), 0, m.rho0);
            }
    return p;
}

} // namespace isph::test
