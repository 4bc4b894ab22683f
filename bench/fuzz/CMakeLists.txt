# Fuzz targets (libFuzzer; issue 27 item 6): the JSON case loaders, the captive-record CSV
# reader, the polyMesh and gmsh readers. Built only in a clang build with FREERUN_FUZZ=ON,
# which instruments every library (address and undefined-behaviour sanitizers); run by
# bench/fuzz/run.sh, never by the CI. The CI replays the seed corpus (bench/fuzz/corpus)
# through the same targets built with the normal compiler (tests/fuzz).
#
#   CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -DFREERUN_FUZZ=ON -DFREERUN_BUILD_TESTS=OFF
#   bench/fuzz/run.sh 300
set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
if(FREERUN_FUZZ)
  freerun_fuzz_targets(fuzz "-fsanitize=fuzzer")
endif()
