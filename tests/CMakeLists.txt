# Unit tests: one GoogleTest program per module file in tests/unit, each test
# case registered with ctest (label "unit").  Validation runs live in
# tests/validation with the label "validation" and are not in the default suite.
include(GoogleTest)
file(GLOB ISPH_UNIT_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp")
add_executable(unitTests ${ISPH_UNIT_TESTS})
if(ISPH_DIM STREQUAL "3")
  set(ISPH_UNIT_TEST_LIBRARY isph3)
else()
  set(ISPH_UNIT_TEST_LIBRARY isph)
endif()
target_link_libraries(unitTests PRIVATE ${ISPH_UNIT_TEST_LIBRARY} GTest::gtest GTest::gtest_main ${VTK_LIBRARIES})
target_compile_definitions(unitTests PRIVATE
  ISPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ISPH_BIN_DIR="${ISPH_BIN_DIR}")
set_target_properties(unitTests PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
# One thread per test process: ctest runs two at once on two cores, and
# OpenMP threads that wait for a descheduled partner slow every test down.
gtest_discover_tests(unitTests PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1
                     DISCOVERY_TIMEOUT 60)

# The module layering of src/CMakeLists.txt, checked on the sources.
add_test(NAME Layering.ModulesIncludeOnlyWhatTheyDeclare
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR}/src
                 -DMODULES_FILE=${PROJECT_BINARY_DIR}/isphModules.cmake
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layering.cmake)
set_tests_properties(Layering.ModulesIncludeOnlyWhatTheyDeclare PROPERTIES LABELS unit)

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/cases/CMakeLists.txt")
  add_subdirectory(cases)
endif()

# The install (cmake --install) and a tutorial run from it (label "solver").
add_subdirectory(install)
add_subdirectory(validation)
add_subdirectory(studies)
add_subdirectory(stress)

# libFuzzer targets for the dictionary parser and the particle-file reader
# (label "fuzz"), only in a clang build folder of their own: see
# tests/fuzz/CMakeLists.txt.
option(ISPH_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang++)" OFF)
if(ISPH_FUZZ)
  add_subdirectory(fuzz)
endif()

# benchmark/report in its quick mode, so that the script that writes
# benchmark/measurements.md keeps working (its numbers are not checked: a
# timing is measured by the benchmark, never asserted by a test).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME BenchmarkReport.QuickRunWritesEveryTable
         COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE}
                 -DREPORT=${PROJECT_SOURCE_DIR}/benchmark/report -DBIN=${ISPH_BIN_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/benchmarkReport
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/benchmarkReport.cmake)
set_tests_properties(BenchmarkReport.QuickRunWritesEveryTable PROPERTIES LABELS benchmark
                     TIMEOUT 600)
