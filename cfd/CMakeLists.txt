# freerun::cfd: the URANS finite-volume solver, in floors that include only downwards:
#   mesh/      the mesh, its builders, readers and quality checks, surface generators
#   numerics/  fields, finite-volume operators and matrices, linear solvers, the
#              incompressible flow (SIMPLE/PISO, moving frame), force integration
#   models/    turbulence (SST, SSG/LRR-omega), actuator disk and surfaces, trip wire
#   drivers/   the case file, steady/unsteady runs, the captive runner, free runs, GCI
# openfoam/ (its own library, freerun::openfoam) stands on all four.
file(GLOB cfd_sources CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/mesh/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/numerics/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/models/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/drivers/*.cpp)
add_library(freerun_cfd STATIC ${cfd_sources})
add_library(freerun::cfd ALIAS freerun_cfd)
target_include_directories(freerun_cfd PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(freerun_cfd PUBLIC freerun::core freerun::identification Eigen3::Eigen nlohmann_json::nlohmann_json
                      OpenMP::OpenMP_CXX)
target_compile_options(freerun_cfd PRIVATE -O3)
freerun_warnings(freerun_cfd)

# hypre BoomerAMG for the pressure equation (Debian libhypre-dev, built with MPI)
option(FREERUN_WITH_HYPRE "Use hypre BoomerAMG (linear solver type amg) if found" ON)
if(FREERUN_WITH_HYPRE)
  find_package(MPI COMPONENTS CXX)
  find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre)
  find_library(HYPRE_LIBRARY NAMES HYPRE)
  if(MPI_CXX_FOUND AND HYPRE_INCLUDE_DIR AND HYPRE_LIBRARY)
    target_compile_definitions(freerun_cfd PUBLIC FREERUN_HAVE_HYPRE)
    target_include_directories(freerun_cfd PRIVATE ${HYPRE_INCLUDE_DIR})
    target_link_libraries(freerun_cfd PUBLIC ${HYPRE_LIBRARY} MPI::MPI_CXX)
    message(STATUS "freerun cfd: hypre ${HYPRE_LIBRARY} (linear solver amg)")
  else()
    message(STATUS "freerun cfd: hypre or MPI not found, no amg linear solver")
  endif()
endif()
