file(GLOB cfd_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
freerun_add_test(NAME cfd_tests SOURCES ${cfd_tests} LIBS freerun::cfd LABELS cfd)
