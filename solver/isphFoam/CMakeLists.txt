isph_program(isphFoam DIMENSION_FROM case SOURCES isphFoam.cpp RunLog.cpp)
