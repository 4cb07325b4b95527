#pragma once
// Tests that build a three-dimensional scene (the particle setup's tanks,
// cylinders and STL surfaces, a 3D lattice) skip themselves in a
// two-dimensional build, saying why; they run in the 3D build (etc/test3D).
#include "core/Types.hpp"

#include <gtest/gtest.h>

#define ISPH_THREE_DIMENSIONAL_SCENE(why)                                                          \
    do                                                                                             \
    {                                                                                              \
        if constexpr (::isph::dim != 3)                                                            \
            GTEST_SKIP() << "three-dimensional scene: " << (why);                                  \
    } while (false)
