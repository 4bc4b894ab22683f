file(GLOB rom_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
freerun_add_test(NAME rom_tests SOURCES ${rom_tests} LIBS freerun::rom LABELS rom)
