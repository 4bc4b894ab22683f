# identification_tests: captive programmes, records, the Ceres fit and its uncertainty,
# harmonic analysis. The synthetic truth comes from the fast model's virtual captive runs
# (freerun::rom), so the suite links it; the library itself does not.
file(GLOB identification_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
freerun_add_test(NAME identification_tests SOURCES ${identification_tests}
                 LIBS freerun::identification freerun::rom LABELS identification)
# the command-line tests run the freerun binary
target_compile_definitions(identification_tests PRIVATE FREERUN_BINARY="$<TARGET_FILE:freerun>")
add_dependencies(identification_tests freerun)
