# isphBenchmark: cost per step of the dam break at several resolutions and
# thread counts (a measurement program, not a test).
add_executable(isphBenchmark isphBenchmark.cpp)
target_link_libraries(isphBenchmark PRIVATE isph)
target_compile_options(isphBenchmark PRIVATE ${ISPH_WARNINGS})
target_compile_definitions(isphBenchmark PRIVATE ISPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
install(TARGETS isphBenchmark RUNTIME DESTINATION bin)
