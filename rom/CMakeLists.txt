# freerun::rom: the coefficient force model, CVODE integration, sweeps, Monte Carlo,
# refinement, virtual captive runs (which use identification's programme and record types).
file(GLOB rom_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(freerun_rom STATIC ${rom_sources})
add_library(freerun::rom ALIAS freerun_rom)
target_include_directories(freerun_rom PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(freerun_rom PUBLIC freerun::core freerun::identification Ceres::ceres SUNDIALS::cvodes SUNDIALS::arkode SUNDIALS::nvecserial
                      SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixdense)
freerun_warnings(freerun_rom)
