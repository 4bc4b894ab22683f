# End-to-end tests of the freerun command: exit codes, files written (or not), messages.
add_executable(cli_tests cli_test.cpp)
target_link_libraries(cli_tests PRIVATE freerun::core GTest::gtest GTest::gtest_main)
target_compile_definitions(cli_tests PRIVATE FREERUN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           FREERUN_BINARY="$<TARGET_FILE:freerun>")
add_dependencies(cli_tests freerun)
gtest_discover_tests(cli_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTIES LABELS cli)
