add_executable(isphFoam isphFoam.cpp RunLog.cpp)
target_link_libraries(isphFoam PRIVATE isph)
target_compile_options(isphFoam PRIVATE ${ISPH_WARNINGS})
install(TARGETS isphFoam RUNTIME DESTINATION bin)
