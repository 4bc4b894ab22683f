# bench_identification: the full BB2 term set fitted from the standard programme
# (110 records, 122 080 samples at the programme's 100 Hz), on one core.
add_executable(bench_identification fit_bench.cpp)
target_link_libraries(bench_identification PRIVATE freerun::identification freerun::rom benchmark::benchmark)
target_compile_definitions(bench_identification PRIVATE FREERUN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(bench_identification PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
