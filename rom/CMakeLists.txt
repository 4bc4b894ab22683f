# freerun::rom
file(GLOB rom_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(rom_sources)
  add_library(freerun_rom STATIC ${rom_sources})
else()
  add_library(freerun_rom INTERFACE)
endif()
add_library(freerun::rom ALIAS freerun_rom)
