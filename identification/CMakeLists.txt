# freerun::identification
file(GLOB identification_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(identification_sources)
  add_library(freerun_identification STATIC ${identification_sources})
else()
  add_library(freerun_identification INTERFACE)
endif()
add_library(freerun::identification ALIAS freerun_identification)
