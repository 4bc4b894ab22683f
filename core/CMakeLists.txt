# freerun::core: frames, vehicle, hydrostatics, control planes, autopilot, propulsion,
# the hydrodynamic term table, manoeuvres, metrics, trajectories, case I/O.
file(GLOB core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(freerun_core STATIC ${core_sources})
add_library(freerun::core ALIAS freerun_core)
target_include_directories(freerun_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(freerun_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json freerun::version
                      Threads::Threads)
freerun_warnings(freerun_core)
