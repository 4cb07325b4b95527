cmake_minimum_required(VERSION 3.18)
project(isphFoam VERSION 0.1.0 LANGUAGES C CXX)

# ---------------------------------------------------------------------------
# Build types: Release (default) for production runs, Debug, and Sanitize
# (address + undefined behaviour) for running the test suite under checks.
# ---------------------------------------------------------------------------
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set_property(CACHE CMAKE_BUILD_TYPE PROPERTY STRINGS Release Debug RelWithDebInfo Sanitize)
# -fno-sanitize-recover: undefined behaviour stops the program, so that a test
# that meets it fails instead of printing a line nobody reads.
set(CMAKE_CXX_FLAGS_SANITIZE
    "-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all"
    CACHE STRING "Flags for the Sanitize build type" FORCE)
set(CMAKE_EXE_LINKER_FLAGS_SANITIZE "-fsanitize=address,undefined" CACHE STRING "" FORCE)
set(CMAKE_SHARED_LINKER_FLAGS_SANITIZE "-fsanitize=address,undefined" CACHE STRING "" FORCE)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# The programs run 2D and 3D cases (each holds both builds of the library:
# src/CMakeLists.txt).  ISPH_DIM is the dimension the unit tests are built
# for: 2 here, 3 in etc/test3D's build folder.
set(ISPH_DIM 2 CACHE STRING "Dimension of the unit tests' build (2 or 3)")

# Programs go to one bin/ folder: <source>/bin for the default Release build
# (the README and the tutorials' Allrun scripts use it), <build>/bin otherwise
# so that a Sanitize build does not replace the production programs.
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  set(ISPH_BIN_DIR "${PROJECT_SOURCE_DIR}/bin" CACHE PATH "Where programs are written")
else()
  set(ISPH_BIN_DIR "${PROJECT_BINARY_DIR}/bin" CACHE PATH "Where programs are written")
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${ISPH_BIN_DIR}")

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")

# ---------------------------------------------------------------------------
# Dependencies, all from Debian's packages (etc/installDependencies installs
# them).  Each failure names the package to install.
# ---------------------------------------------------------------------------
find_package(Eigen3 3.3 NO_MODULE QUIET)
if(NOT Eigen3_FOUND)
  message(FATAL_ERROR "Eigen3 not found: install the Debian package libeigen3-dev (or run etc/installDependencies)")
endif()
find_package(OpenMP QUIET)
if(NOT OpenMP_CXX_FOUND)
  message(FATAL_ERROR "OpenMP not found: install the Debian package libomp-dev or use g++ (or run etc/installDependencies)")
endif()
find_package(GSL QUIET)
if(NOT GSL_FOUND)
  message(FATAL_ERROR "GSL not found: install the Debian package libgsl-dev (or run etc/installDependencies)")
endif()
find_package(SuiteSparse REQUIRED)
find_package(ZLIB QUIET)
find_package(VTK 9 QUIET COMPONENTS CommonCore CommonDataModel IOXML IOGeometry)
if(NOT VTK_FOUND)
  message(FATAL_ERROR "VTK 9 (CommonCore, CommonDataModel, IOXML) not found: install the Debian package libvtk9-dev (or run etc/installDependencies)")
endif()

set(ISPH_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)

add_subdirectory(src)
add_subdirectory(solver)
add_subdirectory(utilities)
add_subdirectory(benchmark)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest QUIET)
  if(NOT GTest_FOUND)
    message(FATAL_ERROR "GoogleTest not found: install the Debian package libgtest-dev (or run etc/installDependencies)")
  endif()
  add_subdirectory(tests)
endif()

# ---------------------------------------------------------------------------
# Install: cmake --install <build> --prefix <P> gives the layout of a source
# tree, so that . <P>/etc/bashrc works the same way:
#   <P>/bin         the programs (each program's install(TARGETS) rule)
#   <P>/etc         bashrc, RunFunctions, caseDicts/ (the #includeEtc presets,
#                   found as <program>/../etc) and the rest of etc/
#   <P>/tutorials   each tutorial's input only: Allrun, Allclean, README.md,
#                   constant/, system/, plot/, validation/ (no time folders,
#                   logs, postProcessing/, *.series or *.pvd of a run made in
#                   the source tree)
# ---------------------------------------------------------------------------
install(DIRECTORY etc/ DESTINATION etc USE_SOURCE_PERMISSIONS
        PATTERN "*.orig" EXCLUDE PATTERN "*~" EXCLUDE)
file(GLOB ISPH_TUTORIALS LIST_DIRECTORIES true CONFIGURE_DEPENDS
     RELATIVE "${PROJECT_SOURCE_DIR}/tutorials" "${PROJECT_SOURCE_DIR}/tutorials/*")
foreach(tutorial ${ISPH_TUTORIALS})
  set(from "${PROJECT_SOURCE_DIR}/tutorials/${tutorial}")
  if(NOT IS_DIRECTORY "${from}")
    continue()
  endif()
  foreach(script Allrun Allclean)
    if(EXISTS "${from}/${script}")
      install(PROGRAMS "${from}/${script}" DESTINATION "tutorials/${tutorial}")
    endif()
  endforeach()
  if(EXISTS "${from}/README.md")
    install(FILES "${from}/README.md" DESTINATION "tutorials/${tutorial}")
  endif()
  foreach(input constant system plot validation)
    if(IS_DIRECTORY "${from}/${input}")
      install(DIRECTORY "${from}/${input}" DESTINATION "tutorials/${tutorial}"
              USE_SOURCE_PERMISSIONS PATTERN "*.orig" EXCLUDE PATTERN "*~" EXCLUDE)
    endif()
  endforeach()
endforeach()
