# libFuzzer targets (issue #17): the dictionary parser and the VTK XML
# particle-file reader, built with clang's -fsanitize=fuzzer,address,undefined
# in a build folder of their own (tests/CMakeLists.txt adds this folder only
# with -DISPH_FUZZ=ON):
#
#   etc/installFuzzDependencies
#   cmake -S . -B build-fuzz -DISPH_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
#         -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang
#   cmake --build build-fuzz --parallel 2 --target dictionaryFuzzer particleFileFuzzer
#   ctest --test-dir build-fuzz -L fuzz
#
#   dictionaryFuzzer     Dictionary::readString and typed look-ups (DictionaryFuzzCase.hpp);
#                        seeds: tutorials/*/system, tutorials/*/constant, etc/caseDicts
#   particleFileFuzzer   readParticleFile on the input written to a file
#                        (ParticleFileFuzzCase.hpp); seeds: corpus/vtp (particleSetup
#                        on a coarse damBreak, ascii and binary)
#
# Tests (label "fuzz"):
#   fuzz.<target>          fuzzes for ISPH_FUZZ_SECONDS (default 60) on one core;
#                          every crash, leak, timeout or out-of-memory input is
#                          written to tests/fuzz/regressions/<target>/ in the
#                          source tree, to commit with its fix
#   fuzz.<target>.inputs   runs every file of regressions/<target>/ and the seeds once
# The unit test FuzzRegression.* (tests/unit/FuzzRegressionTest.cpp) runs the
# same regression inputs through the same code in the default build.

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR
    "ISPH_FUZZ=ON needs clang++ for libFuzzer (found ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER}): "
    "configure a build folder of its own with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang "
    "(etc/installFuzzDependencies installs clang, libFuzzer and clang's OpenMP)")
endif()
if(ISPH_BIN_DIR STREQUAL "${PROJECT_SOURCE_DIR}/bin")
  message(FATAL_ERROR
    "ISPH_FUZZ=ON: this build would write its sanitized programs into ${PROJECT_SOURCE_DIR}/bin "
    "(the Release build's folder); configure with -DCMAKE_BUILD_TYPE=RelWithDebInfo")
endif()

set(ISPH_FUZZ_SANITIZERS "-fsanitize=address,undefined" "-fno-sanitize-recover=all")
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer,address,undefined")
set(CMAKE_REQUIRED_LINK_OPTIONS "-fsanitize=fuzzer,address,undefined")
check_cxx_source_compiles([[
#include <cstddef>
#include <cstdint>
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }
]] ISPH_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(NOT ISPH_HAVE_LIBFUZZER)
  message(FATAL_ERROR
    "ISPH_FUZZ=ON: ${CMAKE_CXX_COMPILER} cannot link -fsanitize=fuzzer,address,undefined: "
    "install libFuzzer and the sanitizer runtimes (Debian package libclang-rt-dev, "
    "or run etc/installFuzzDependencies)")
endif()

# The modules the targets reach are compiled with coverage instrumentation
# and the sanitizers, so that libFuzzer sees the parser's and the reader's
# branches; whatever links them (also the other programs and tests of this
# build folder) links the sanitizer runtimes.  VTK itself is Debian's build:
# not instrumented.
foreach(module core dictionary particles io)
  target_compile_options(isph_${module} PRIVATE
    -fsanitize=fuzzer-no-link ${ISPH_FUZZ_SANITIZERS} -fno-omit-frame-pointer -g)
  target_link_options(isph_${module} INTERFACE ${ISPH_FUZZ_SANITIZERS})
endforeach()

set(ISPH_FUZZ_SECONDS 60 CACHE STRING "How long each fuzz.<target> test fuzzes, in seconds")
set(regressions "${CMAKE_CURRENT_SOURCE_DIR}/regressions")

file(GLOB dictionarySeeds LIST_DIRECTORIES true
     "${PROJECT_SOURCE_DIR}/tutorials/*/system" "${PROJECT_SOURCE_DIR}/tutorials/*/constant")
list(APPEND dictionarySeeds "${PROJECT_SOURCE_DIR}/etc/caseDicts")
set(particleFileSeeds "${CMAKE_CURRENT_SOURCE_DIR}/corpus/vtp")

function(isph_fuzz_target target)
  cmake_parse_arguments(F "" "" "LINKS;SEEDS" ${ARGN})
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE ${F_LINKS})
  target_compile_options(${target} PRIVATE
    -fsanitize=fuzzer ${ISPH_FUZZ_SANITIZERS} -fno-omit-frame-pointer -g ${ISPH_WARNINGS})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer ${ISPH_FUZZ_SANITIZERS})
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")

  # The growing corpus lives in the build folder; the seeds are read from
  # the source tree and never written.
  set(work "${CMAKE_CURRENT_BINARY_DIR}/corpus/${target}")
  file(MAKE_DIRECTORY "${work}" "${regressions}/${target}")
  set(environment "OMP_NUM_THREADS=1" "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
  add_test(NAME fuzz.${target}
           COMMAND ${target} -max_total_time=${ISPH_FUZZ_SECONDS} -rss_limit_mb=2048 -timeout=10
                   -print_final_stats=1 -artifact_prefix=${regressions}/${target}/
                   ${work} ${F_SEEDS})
  math(EXPR limit "${ISPH_FUZZ_SECONDS} + 300")
  set_tests_properties(fuzz.${target} PROPERTIES LABELS fuzz TIMEOUT ${limit}
                       ENVIRONMENT "${environment}")
  add_test(NAME fuzz.${target}.inputs
           COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${target}>
                   "-DDIRS=${regressions}/${target};${F_SEEDS}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/runInputs.cmake)
  set_tests_properties(fuzz.${target}.inputs PROPERTIES LABELS fuzz TIMEOUT 600
                       ENVIRONMENT "${environment}")
endfunction()

isph_fuzz_target(dictionaryFuzzer LINKS isph_dictionary SEEDS ${dictionarySeeds})
isph_fuzz_target(particleFileFuzzer LINKS isph_io ${VTK_LIBRARIES} SEEDS ${particleFileSeeds})
