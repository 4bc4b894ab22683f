# End-to-end tests of the freerun command: exit codes, files written (or not), messages.
add_executable(cli_tests cli_test.cpp progress_test.cpp schema_test.cpp)
target_link_libraries(cli_tests PRIVATE freerun::core GTest::gtest GTest::gtest_main)
target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(cli_tests PRIVATE FREERUN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           FREERUN_BINARY="$<TARGET_FILE:freerun>")
add_dependencies(cli_tests freerun)
gtest_discover_tests(cli_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTIES LABELS cli)

# The pipeline's CFD stages end to end (needs the CFD solver in the freerun binary).
if(TARGET freerun::cfd)
  freerun_add_test(NAME cli_cfd_tests SOURCES pipeline_cfd_test.cpp propeller_cli_test.cpp LIBS freerun::core LABELS "cli;cfd")
  target_compile_definitions(cli_cfd_tests PRIVATE FREERUN_BINARY="$<TARGET_FILE:freerun>")
  add_dependencies(cli_cfd_tests freerun)
endif()
