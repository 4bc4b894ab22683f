file(GLOB core_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
freerun_add_test(NAME core_tests SOURCES ${core_tests} LIBS freerun::core LABELS core)
