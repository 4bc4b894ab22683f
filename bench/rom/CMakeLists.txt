add_executable(bench_rom turning_circle_bench.cpp)
target_link_libraries(bench_rom PRIVATE freerun::rom)
target_compile_definitions(bench_rom PRIVATE FREERUN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(bench_rom PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
