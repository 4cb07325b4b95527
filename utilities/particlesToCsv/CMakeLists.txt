add_executable(particlesToCsv particlesToCsv.cpp)
target_link_libraries(particlesToCsv PRIVATE isph)
target_compile_options(particlesToCsv PRIVATE ${ISPH_WARNINGS})
install(TARGETS particlesToCsv RUNTIME DESTINATION bin)
