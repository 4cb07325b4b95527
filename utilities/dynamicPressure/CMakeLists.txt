isph_program(dynamicPressure DIMENSION_FROM case SOURCES dynamicPressure.cpp)
