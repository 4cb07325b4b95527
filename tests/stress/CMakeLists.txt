# The stability stress suite (issue #7): tests/stress/stabilityReport runs
# small stiff and extreme cases, each a copy of a tutorial with named settings
# changed, checks each against its pass criteria and writes docs/stability.md.
#
# jitterParticles (the disorder cases' helper) is always built, into the
# programs' folder.  The tests take seconds to a minute each (the 3D ones,
# freeDrop3D and closedTankImpact3D, a few minutes), so they are not in the
# default suite: registered only with -DISPH_STRESS=ON, label "stress":
#
#   cmake -S . -B build -DISPH_STRESS=ON && cmake --build build && ctest --test-dir build -L stress
#
# One test per case, stress.<case>.  The fine case (dx = 0.005, 80 000
# particles) is registered too but skipped unless ISPH_STRESS_LARGE=1 is in
# ctest's environment.
add_executable(jitterParticles jitterParticles.cpp)
target_link_libraries(jitterParticles PRIVATE isph)

option(ISPH_STRESS "register the stability stress suite (ctest -L stress)" OFF)
if(NOT ISPH_STRESS)
  return()
endif()
find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(ISPH_STRESS_SCRIPT "${CMAKE_CURRENT_SOURCE_DIR}/stabilityReport")
execute_process(COMMAND "${Python3_EXECUTABLE}" "${ISPH_STRESS_SCRIPT}" --list
                OUTPUT_VARIABLE stress_cases OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE stress_list_rc)
if(NOT stress_list_rc EQUAL 0)
  message(FATAL_ERROR "tests/stress/stabilityReport --list failed")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${ISPH_STRESS_SCRIPT}")
string(REPLACE "\n" ";" stress_cases "${stress_cases}")
foreach(name ${stress_cases})
  add_test(NAME stress.${name}
           COMMAND "${Python3_EXECUTABLE}" "${ISPH_STRESS_SCRIPT}" --bin "${ISPH_BIN_DIR}"
                   --work "${CMAKE_CURRENT_BINARY_DIR}/runs" --cases ${name} --no-report)
  set_tests_properties(stress.${name} PROPERTIES LABELS stress TIMEOUT 3600
                       ENVIRONMENT OMP_NUM_THREADS=1 SKIP_RETURN_CODE 77)
endforeach()
