# Helpers shared by every folder: warnings, the version stamp, test registration.

# Warnings for every freerun target.
function(freerun_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-unused-parameter)
endfunction()

# freerun::version: a tiny library whose one source is regenerated at every build
# from `git describe`, so each result can name the exact code that produced it.
function(freerun_version_target)
  set(out ${CMAKE_BINARY_DIR}/generated/version.cpp)
  add_custom_target(freerun_version_stamp
    COMMAND ${CMAKE_COMMAND} -DOUT=${out} -DSRC=${PROJECT_SOURCE_DIR}
            -DPROJECT_VERSION=${PROJECT_VERSION}
            -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
    BYPRODUCTS ${out}
    COMMENT "freerun version stamp")
  add_library(freerun_version STATIC ${out})
  add_dependencies(freerun_version freerun_version_stamp)
  target_include_directories(freerun_version PUBLIC ${PROJECT_SOURCE_DIR}/include)
  add_library(freerun::version ALIAS freerun_version)
endfunction()

# freerun_add_test(NAME name SOURCES a.cpp b.cpp LIBS freerun::rom ... [LABELS l])
# One executable per suite, discovered test by test by CTest.
function(freerun_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${T_NAME} PRIVATE FREERUN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${T_NAME} PRIVATE ${PROJECT_SOURCE_DIR})  # tests/support/
  freerun_warnings(${T_NAME})
  # one OpenMP thread per test: ctest runs tests side by side on the cores, and OpenMP
  # threads on top of that oversubscribe the machine (5x slower CFD tests were seen)
  gtest_discover_tests(${T_NAME} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       PROPERTIES LABELS "${T_LABELS}" ENVIRONMENT "OMP_NUM_THREADS=1"
                       DISCOVERY_TIMEOUT 60)
endfunction()

# The fuzz targets of bench/fuzz, with `suffix` and the extra link options: the libFuzzer
# executables (bench/fuzz) or the seed-corpus replays built with the normal compiler
# (tests/fuzz, with bench/fuzz/replay_main.cpp as their main).
function(freerun_fuzz_targets suffix link_option)
  set(d ${PROJECT_SOURCE_DIR}/bench/fuzz)
  set(main "")
  if(suffix STREQUAL "replay")
    set(main ${d}/replay_main.cpp)
  endif()
  # the mesh readers and what they build on, without the solver
  add_library(freerun_mesh_io_${suffix} STATIC ${PROJECT_SOURCE_DIR}/cfd/mesh/mesh_io.cpp
              ${PROJECT_SOURCE_DIR}/cfd/mesh/mesh.cpp ${PROJECT_SOURCE_DIR}/cfd/mesh/mesh_builder.cpp)
  target_include_directories(freerun_mesh_io_${suffix} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(freerun_mesh_io_${suffix} PUBLIC freerun::core)
  foreach(t json_loaders record_csv polymesh gmsh)
    add_executable(fuzz_${t}_${suffix} ${d}/fuzz_${t}.cpp ${main})
    target_include_directories(fuzz_${t}_${suffix} PRIVATE ${PROJECT_SOURCE_DIR})
    if(link_option)
      target_link_options(fuzz_${t}_${suffix} PRIVATE ${link_option})
    endif()
  endforeach()
  target_link_libraries(fuzz_json_loaders_${suffix} PRIVATE freerun::core freerun::identification freerun::rom)
  target_link_libraries(fuzz_record_csv_${suffix} PRIVATE freerun::core freerun::identification)
  target_link_libraries(fuzz_polymesh_${suffix} PRIVATE freerun_mesh_io_${suffix})
  target_link_libraries(fuzz_gmsh_${suffix} PRIVATE freerun_mesh_io_${suffix})
endfunction()
