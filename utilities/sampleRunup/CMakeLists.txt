isph_program(sampleRunup DIMENSION_FROM case SOURCES sampleRunup.cpp)
