# The library every program links, one static library a module, each with
# the modules it may use (declared once, here).  A module that calls into a
# module it does not declare fails to link, and the test Layering checks
# every #include against the same list.  Physics modules never touch files;
# only io/, case/ and dictionary/ do.
#
#   core            types, errors, atomic files
#   dictionary      OpenFOAM-format parser, run-time selection tables
#   particles       the particle set, domain bounds
#   kernels         smoothing kernels and the kernel model
#   neighbourhood   cell grid, pair lists
#   io              VTK particle files, series index
#   postProcessing  surge front, surface elevation, dynamic pressure
#   setup           particle generation (particleSetup)
#   pressure        Poisson assembly and the solvers behind one interface
#   dynamics        the projection's pieces and the scheme's models
#   case            command line, controlDict, time directories, case output, settings
#   driver          the time step around the projection (isphFoam, isphBenchmark)
#
# Every module is built twice, once a dimension: isph_<module> for 2D cases
# (namespace isph, ISPH_DIM=2) and isph3_<module> for 3D cases (ISPH_DIM=3,
# and the compile definition isph=isph3, which renames the namespace in
# every translation unit built for 3D).  The code is dimension-generic with
# the dimension a compile-time constant (core/Types.hpp): the sweeps stay
# fixed-size Eigen arithmetic, and one program holds both builds without a
# symbol in common.  isph_program (below) makes a program of the two.
set(ISPH_MODULES "")
function(isph_module name)
  cmake_parse_arguments(M "" "" "USES;LINKS;PRIVATE_LINKS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp")
  foreach(variant isph isph3)
    add_library(${variant}_${name} STATIC ${sources})
    target_include_directories(${variant}_${name} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
    if(variant STREQUAL "isph")
      target_compile_definitions(${variant}_${name} PUBLIC ISPH_DIM=2)
    else()
      target_compile_definitions(${variant}_${name} PUBLIC ISPH_DIM=3 isph=isph3)
    endif()
    target_compile_options(${variant}_${name} PRIVATE ${ISPH_WARNINGS})
    set(uses "")
    foreach(u IN LISTS M_USES)
      list(APPEND uses ${variant}_${u})
    endforeach()
    target_link_libraries(${variant}_${name} PUBLIC ${uses} ${M_LINKS} PRIVATE ${M_PRIVATE_LINKS})
  endforeach()
  set(ISPH_MODULES ${ISPH_MODULES} ${name} PARENT_SCOPE)
  set(ISPH_USES_${name} "${M_USES}" PARENT_SCOPE)
endfunction()

isph_module(core LINKS Eigen3::Eigen OpenMP::OpenMP_CXX)
isph_module(dictionary USES core)
foreach(variant isph isph3)
  target_compile_definitions(${variant}_dictionary PRIVATE ISPH_SOURCE_ETC_DIR="${PROJECT_SOURCE_DIR}/etc")
endforeach()
isph_module(particles USES core)
isph_module(kernels USES core dictionary)
isph_module(neighbourhood USES core particles)
isph_module(io USES core particles PRIVATE_LINKS ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS isph_io isph3_io MODULES ${VTK_LIBRARIES})
isph_module(postProcessing USES core particles kernels neighbourhood)
isph_module(setup USES core dictionary particles kernels PRIVATE_LINKS GSL::gsl)
isph_module(pressure USES core dictionary particles neighbourhood kernels
            PRIVATE_LINKS SuiteSparse::UMFPACK SuiteSparse::CHOLMOD)
isph_module(dynamics USES core dictionary particles kernels neighbourhood pressure)
isph_module(case USES core dictionary particles kernels neighbourhood io postProcessing setup pressure dynamics)
isph_module(driver USES core particles io pressure dynamics case)

# libisph: every module, for the programs; isph for 2D, isph3 for 3D.
add_library(isph INTERFACE)
add_library(isph3 INTERFACE)
foreach(m IN LISTS ISPH_MODULES)
  target_link_libraries(isph INTERFACE isph_${m})
  target_link_libraries(isph3 INTERFACE isph3_${m})
endforeach()

# isph_program(<name> DIMENSION_FROM setupDict|case SOURCES <files>...)
# One program for 2D and 3D cases.  Its sources define
# isph::programMain(argc, argv) in place of main(); they are compiled once
# for each dimension, and a generated main() picks the one the case needs
# (case/CaseDimension.hpp): from system/particleSetupDict's 'dimension'
# (setupDict: particleSetup) or from the case's particle files (case: the
# solver and the utilities that read them).
function(isph_program name)
  cmake_parse_arguments(P "" "DIMENSION_FROM" "SOURCES" ${ARGN})
  if(P_DIMENSION_FROM STREQUAL "setupDict")
    set(ISPH_DIMENSION_SOURCE "isph::DimensionSource::setupDict")
  elseif(P_DIMENSION_FROM STREQUAL "case")
    set(ISPH_DIMENSION_SOURCE "isph::DimensionSource::caseFiles")
  else()
    message(FATAL_ERROR "isph_program(${name}): DIMENSION_FROM must be setupDict or case")
  endif()
  foreach(variant isph isph3)
    add_library(${name}_${variant} STATIC ${P_SOURCES})
    target_link_libraries(${name}_${variant} PRIVATE ${variant})
    target_compile_options(${name}_${variant} PRIVATE ${ISPH_WARNINGS})
  endforeach()
  set(ISPH_PROGRAM_NAME ${name})
  configure_file("${PROJECT_SOURCE_DIR}/src/case/programMain.cpp.in"
                 "${CMAKE_CURRENT_BINARY_DIR}/${name}Main.cpp" @ONLY)
  add_executable(${name} "${CMAKE_CURRENT_BINARY_DIR}/${name}Main.cpp")
  target_link_libraries(${name} PRIVATE ${name}_isph ${name}_isph3 isph)
  target_compile_options(${name} PRIVATE ${ISPH_WARNINGS})
  install(TARGETS ${name} RUNTIME DESTINATION bin)
endfunction()

# The declared uses, for the Layering test (tests/layering.cmake).
set(layering "")
foreach(m IN LISTS ISPH_MODULES)
  string(APPEND layering "set(USES_${m} \"${ISPH_USES_${m}}\")\n")
endforeach()
string(APPEND layering "set(MODULES \"${ISPH_MODULES}\")\n")
file(WRITE "${PROJECT_BINARY_DIR}/isphModules.cmake" "${layering}")
