add_executable(bench_cfd_pressure pressure_solver_bench.cpp)
target_link_libraries(bench_cfd_pressure PRIVATE freerun::cfd)
target_compile_definitions(bench_cfd_pressure PRIVATE FREERUN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(bench_cfd_pressure PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
