# freerun::identification: captive test definitions and records, the Ceres fit of the
# hydrodynamic coefficients with their covariance, harmonic analysis of PMM runs, reports.
# Depends on the core library only (DESIGN.md "Layout": it reads records, not solver
# internals); rom/ and cfd/ depend on it for the programme and record types.
file(GLOB identification_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(freerun_identification STATIC ${identification_sources})
add_library(freerun::identification ALIAS freerun_identification)
target_include_directories(freerun_identification PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(freerun_identification PUBLIC freerun::core Ceres::ceres)
freerun_warnings(freerun_identification)
