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

# The 3D cases: the same runner built for 3D (the library's isph3 build), so
# that a test reads a 3D case's particle files as the 3D programs do.
add_executable(caseTests3D CaseRunner.cpp HydrostaticTank3DTest.cpp)
target_link_libraries(caseTests3D PRIVATE isph3 GTest::gtest GTest::gtest_main)
target_compile_definitions(caseTests3D PRIVATE
  ISPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ISPH_BIN_DIR="${ISPH_BIN_DIR}"
  ISPH_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch3D")
set_target_properties(caseTests3D PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(caseTests3D isphFoam particleSetup particlesToCsv)
gtest_discover_tests(caseTests3D TEST_FILTER "-*Target.*"
                     PROPERTIES LABELS solver ENVIRONMENT OMP_NUM_THREADS=1 DISCOVERY_TIMEOUT 60)
gtest_discover_tests(caseTests3D TEST_FILTER "*Target.*" TEST_PREFIX "validation."
                     PROPERTIES LABELS validation ENVIRONMENT OMP_NUM_THREADS=1
                     DISCOVERY_TIMEOUT 60 TIMEOUT 1800)
