# bench_cfd: the moving-frame (captive) solver against the fixed-frame solver on the same
# mesh, and the captive runner end to end, on a small laminar 6:1 spheroid.
add_executable(bench_cfd captive_bench.cpp)
target_link_libraries(bench_cfd PRIVATE freerun::cfd benchmark::benchmark)
set_target_properties(bench_cfd PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

# bench_cfd_pressure: pressure-equation linear solvers on the SUBOFF medium case (issue 4)
add_executable(bench_cfd_pressure pressure_solver_bench.cpp)
target_link_libraries(bench_cfd_pressure PRIVATE freerun::cfd)
target_compile_definitions(bench_cfd_pressure PRIVATE FREERUN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(bench_cfd_pressure PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

# bench_cfd_turbulence: SSG/LRR-omega against k-omega SST on one case, per cell-iteration and
# per converged run (issue 28)
add_executable(bench_cfd_turbulence turbulence_model_bench.cpp)
target_link_libraries(bench_cfd_turbulence PRIVATE freerun::cfd)
set_target_properties(bench_cfd_turbulence PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

# bench_cfd_polymesh: cell-iterations per CPU second and memory per cell on a snappyHexMesh
# polyMesh against the structured SUBOFF hull mesh, in one command (issue 23)
add_executable(bench_cfd_polymesh polymesh_bench.cpp)
target_link_libraries(bench_cfd_polymesh PRIVATE freerun::cfd)
target_compile_definitions(bench_cfd_polymesh PRIVATE FREERUN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(bench_cfd_polymesh PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
