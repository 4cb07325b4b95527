add_executable(sampleLeadingEdge sampleLeadingEdge.cpp)
target_link_libraries(sampleLeadingEdge PRIVATE isph)
target_compile_options(sampleLeadingEdge PRIVATE ${ISPH_WARNINGS})
install(TARGETS sampleLeadingEdge RUNTIME DESTINATION bin)
