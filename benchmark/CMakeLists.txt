# isphBenchmark: cost per step of a tutorial's case (the dam break by
# default; a 3D case in 3D) at several resolutions and thread counts (a
# measurement program, not a test).
isph_program(isphBenchmark DIMENSION_FROM case SOURCES isphBenchmark.cpp)
foreach(variant isph isph3)
  target_compile_definitions(isphBenchmark_${variant} PRIVATE ISPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
