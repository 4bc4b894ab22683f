# freerun::cfd: the URANS finite-volume solver (issue 4).
file(GLOB cfd_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(freerun_cfd STATIC ${cfd_sources})
add_library(freerun::cfd ALIAS freerun_cfd)
target_include_directories(freerun_cfd PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(freerun_cfd PUBLIC freerun::core freerun::identification Eigen3::Eigen nlohmann_json::nlohmann_json
                      OpenMP::OpenMP_CXX)
target_compile_options(freerun_cfd PRIVATE -O3)
freerun_warnings(freerun_cfd)
