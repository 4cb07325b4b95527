# Whole-program tests: each copies a tutorial into a scratch folder, changes
# only the named settings, runs particleSetup and isphFoam (and a utility,
# Allclean) as a user would, and checks what they wrote.  One thread each, since ctest runs two at once
# on CI's two cores.
add_executable(caseTests CaseRunner.cpp SolverCaseTest.cpp HydrostaticTankTest.cpp WallForceCaseTest.cpp
  SchemeRegressionTest.cpp RunManagementCaseTest.cpp MomentumBudgetCaseTest.cpp)
target_link_libraries(caseTests PRIVATE isph GTest::gtest GTest::gtest_main)
target_compile_definitions(caseTests PRIVATE
  ISPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ISPH_BIN_DIR="${ISPH_BIN_DIR}"
  ISPH_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
set_target_properties(caseTests PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(caseTests isphFoam particleSetup particlesToCsv)
gtest_discover_tests(caseTests TEST_FILTER "-*Target.*"
                     PROPERTIES LABELS solver ENVIRONMENT OMP_NUM_THREADS=1 DISCOVERY_TIMEOUT 60)
# Targets the method does not meet yet (see each test's comment): validation only
# (none at present; a test suite named *Target goes there).
gtest_discover_tests(caseTests TEST_FILTER "*Target.*" TEST_PREFIX "validation."
                     PROPERTIES LABELS validation ENVIRONMENT OMP_NUM_THREADS=1
                     DISCOVERY_TIMEOUT 60)
