add_executable(sampleSurface sampleSurface.cpp)
target_link_libraries(sampleSurface PRIVATE isph)
target_compile_options(sampleSurface PRIVATE ${ISPH_WARNINGS})
install(TARGETS sampleSurface RUNTIME DESTINATION bin)
