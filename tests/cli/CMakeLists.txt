# End-to-end tests of the freerun command: exit codes, files written (or not), messages.
add_executable(cli_tests cli_test.cpp progress_test.cpp schema_test.cpp)
target_link_libraries(cli_tests PRIVATE freerun::core GTest::gtest GTest::gtest_main)
target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(cli_tests PRIVATE FREERUN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           FREERUN_BINARY="$<TARGET_FILE:freerun>")
add_dependencies(cli_tests freerun)
gtest_discover_tests(cli_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTIES LABELS cli)

# The bad-input corpus (tests/cli/data/bad-input): one test per case, exit 2, nothing written.
add_executable(bad_input_tests bad_input_test.cpp)
target_link_libraries(bad_input_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_include_directories(bad_input_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bad_input_tests PRIVATE FREERUN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           FREERUN_BINARY="$<TARGET_FILE:freerun>")
add_dependencies(bad_input_tests freerun)
gtest_discover_tests(bad_input_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTIES LABELS "cli;bad-input")

# The pipeline's CFD stages end to end (needs the CFD solver in the freerun binary).
if(TARGET freerun::cfd)
  freerun_add_test(NAME cli_cfd_tests SOURCES pipeline_cfd_test.cpp propeller_cli_test.cpp LIBS freerun::core LABELS "cli;cfd")
  target_compile_definitions(cli_cfd_tests PRIVATE FREERUN_BINARY="$<TARGET_FILE:freerun>")
  add_dependencies(cli_cfd_tests freerun)
endif()
