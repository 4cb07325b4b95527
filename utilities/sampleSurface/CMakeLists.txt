isph_program(sampleSurface DIMENSION_FROM case SOURCES sampleSurface.cpp)
