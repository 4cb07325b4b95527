isph_program(particlesToCsv DIMENSION_FROM case SOURCES particlesToCsv.cpp)
