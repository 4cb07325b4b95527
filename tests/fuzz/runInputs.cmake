# Runs a fuzz target once on every file below DIRS (a ;-list of folders):
# the regression inputs and the seeds.  Used by the fuzz.<target>.inputs tests.
#   cmake -DFUZZER=<binary> -DDIRS=<dir;dir...> -P runInputs.cmake
set(inputs "")
foreach(dir IN LISTS DIRS)
  file(GLOB_RECURSE found LIST_DIRECTORIES false "${dir}/*")
  list(APPEND inputs ${found})
endforeach()
list(FILTER inputs EXCLUDE REGEX "/README[^/]*$")
list(LENGTH inputs count)
if(count EQUAL 0)
  message(STATUS "no inputs in ${DIRS}")
  return()
endif()
message(STATUS "${count} inputs")
execute_process(COMMAND "${FUZZER}" -rss_limit_mb=2048 -timeout=30 ${inputs}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${FUZZER} failed (${rc}) on one of the inputs above")
endif()
