#pragma once
// Tests that build a two-dimensional scene (the particle setup's polylines
// and boxes, a 2D lattice, a bound measured in 2D) skip themselves in a
// three-dimensional build (-DISPH_DIM=3), saying why, so that the rest of
// the suite runs there: the list of tests using this macro is what a 3D
// scene still has to be written for.
#include "core/Types.hpp"

#include <gtest/gtest.h>

#define ISPH_TWO_DIMENSIONAL_SCENE(why)                                                             \
    do                                                                                             \
    {                                                                                              \
        if constexpr (::isph::dim != 2)                                                            \
            GTEST_SKIP() << "two-dimensional scene: " << (why);                                    \
    } while (false)
