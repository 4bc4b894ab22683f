# The short kill and concurrency test (tests/kill/kill_test.py; 20 trials each outside CI).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME kill_short COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/kill_test.py
           $<TARGET_FILE:freerun> --trials 2 --only simulate,sweep,captive)
  set_tests_properties(kill_short PROPERTIES LABELS "cli;kill" TIMEOUT 300)
endif()
