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
set(ISPH_MODULES "")
function(isph_module name)
  cmake_parse_arguments(M "" "" "USES;LINKS;PRIVATE_LINKS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp")
  add_library(isph_${name} STATIC ${sources})
  target_include_directories(isph_${name} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_definitions(isph_${name} PUBLIC ISPH_DIM=${ISPH_DIM})
  target_compile_options(isph_${name} PRIVATE ${ISPH_WARNINGS})
  set(uses "")
  foreach(u IN LISTS M_USES)
    list(APPEND uses isph_${u})
  endforeach()
  target_link_libraries(isph_${name} PUBLIC ${uses} ${M_LINKS} PRIVATE ${M_PRIVATE_LINKS})
  set(ISPH_MODULES ${ISPH_MODULES} ${name} PARENT_SCOPE)
  set(ISPH_USES_${name} "${M_USES}" PARENT_SCOPE)
endfunction()

isph_module(core LINKS Eigen3::Eigen OpenMP::OpenMP_CXX)
isph_module(dictionary USES core)
target_compile_definitions(isph_dictionary PRIVATE ISPH_SOURCE_ETC_DIR="${PROJECT_SOURCE_DIR}/etc")
isph_module(particles USES core)
isph_module(kernels USES core dictionary)
isph_module(neighbourhood USES core particles)
isph_module(io USES core particles PRIVATE_LINKS ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS isph_io MODULES ${VTK_LIBRARIES})
isph_module(postProcessing USES core particles kernels neighbourhood)
isph_module(setup USES core dictionary particles kernels PRIVATE_LINKS GSL::gsl)
isph_module(pressure USES core dictionary particles neighbourhood kernels
            PRIVATE_LINKS SuiteSparse::UMFPACK SuiteSparse::CHOLMOD)
isph_module(dynamics USES core dictionary particles kernels neighbourhood pressure)
isph_module(case USES core dictionary particles kernels neighbourhood io postProcessing setup pressure dynamics)
isph_module(driver USES core particles io pressure dynamics case)

# libisph: every module, for the programs.
add_library(isph INTERFACE)
foreach(m IN LISTS ISPH_MODULES)
  target_link_libraries(isph INTERFACE isph_${m})
endforeach()

# The declared uses, for the Layering test (tests/layering.cmake).
set(layering "")
foreach(m IN LISTS ISPH_MODULES)
  string(APPEND layering "set(USES_${m} \"${ISPH_USES_${m}}\")\n")
endforeach()
string(APPEND layering "set(MODULES \"${ISPH_MODULES}\")\n")
file(WRITE "${PROJECT_BINARY_DIR}/isphModules.cmake" "${layering}")
