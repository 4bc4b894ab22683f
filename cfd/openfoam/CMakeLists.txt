# freerun::openfoam: the OpenFOAM v1912 backend of the CFD captive campaign (issue 8).
# Writes cases (polyMesh from freerun's mesher, dictionaries with literal numbers), runs
# them as child processes (serial or mpirun), reads the forces back into captive records.
# Needs no OpenFOAM at build time: OpenFOAM is found at run time (foam_environment.hpp).
file(GLOB openfoam_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(freerun_openfoam STATIC ${openfoam_sources})
add_library(freerun::openfoam ALIAS freerun_openfoam)
target_include_directories(freerun_openfoam PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(freerun_openfoam PUBLIC freerun::cfd freerun::identification freerun::core)
freerun_warnings(freerun_openfoam)
