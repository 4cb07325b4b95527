#pragma once
#include <cstdint>

namespace isph
{

// The same codes everywhere: in memory, in the VTK files (point array "type")
// and in every utility.
//  fluid: moves, solves the pressure equation unless on the free surface;
//  wall:  fixed, one layer on the boundary, an unknown of the pressure equation;
//  dummy: fixed, outer layers that complete the kernel support of the wall;
//         takes the pressure of the wall particle it belongs to (wallId).
enum class ParticleType : std::uint8_t
{
    fluid = 0,
    wall = 1,
    dummy = 2
};

inline bool isFluid(std::uint8_t t)
{
    return t == static_cast<std::uint8_t>(ParticleType::fluid);
}

} // namespace isph
