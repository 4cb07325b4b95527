add_executable(sampleRunup sampleRunup.cpp)
target_link_libraries(sampleRunup PRIVATE isph)
target_compile_options(sampleRunup PRIVATE ${ISPH_WARNINGS})
install(TARGETS sampleRunup RUNTIME DESTINATION bin)
