# openfoam_tests: the OpenFOAM v1912 backend (issue 8). Tests that run OpenFOAM skip
# (GTEST_SKIP, with the reason) when it is not installed; the others need no OpenFOAM.
file(GLOB openfoam_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
freerun_add_test(NAME openfoam_tests SOURCES ${openfoam_tests} LIBS freerun::openfoam LABELS openfoam)
target_compile_definitions(openfoam_tests PRIVATE FREERUN_BINARY="$<TARGET_FILE:freerun>")
add_dependencies(openfoam_tests freerun)
