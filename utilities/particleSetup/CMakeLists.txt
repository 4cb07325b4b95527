add_executable(particleSetup particleSetup.cpp)
target_link_libraries(particleSetup PRIVATE isph)
target_compile_options(particleSetup PRIVATE ${ISPH_WARNINGS})
install(TARGETS particleSetup RUNTIME DESTINATION bin)
