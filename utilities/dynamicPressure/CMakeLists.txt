add_executable(dynamicPressure dynamicPressure.cpp)
target_link_libraries(dynamicPressure PRIVATE isph)
target_compile_options(dynamicPressure PRIVATE ${ISPH_WARNINGS})
install(TARGETS dynamicPressure RUNTIME DESTINATION bin)
