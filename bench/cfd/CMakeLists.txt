# bench_cfd: the moving-frame (captive) solver against the fixed-frame solver on the same
# mesh, and the captive runner end to end, on a small laminar 6:1 spheroid.
add_executable(bench_cfd captive_bench.cpp)
target_link_libraries(bench_cfd PRIVATE freerun::cfd benchmark::benchmark)
set_target_properties(bench_cfd PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
