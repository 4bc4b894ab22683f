# bench/openfoam: OpenFOAM beside freerun's own solver (issues 4 and 8).
#   simplefoam_vs_freerun.sh   SUBOFF straight tow, simpleFoam vs freerun cfd run (issue 4)
#   crosscheck.sh              the cross-code cases of results/openfoam-crosscheck (issue 8)
#   native_captive             a captive programme on the native engine (cfd/captive_runner),
#                              as crosscheck.sh ran it (now also freerun cfd captive --engine native)
if(TARGET freerun::cfd)
  add_executable(native_captive native_captive.cpp)
  target_link_libraries(native_captive PRIVATE freerun::cfd freerun::identification)
  set_target_properties(native_captive PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endif()
add_executable(compare_records compare_records.cpp)
target_link_libraries(compare_records PRIVATE freerun::identification)
set_target_properties(compare_records PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
