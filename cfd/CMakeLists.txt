# freerun::cfd
file(GLOB cfd_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(cfd_sources)
  add_library(freerun_cfd STATIC ${cfd_sources})
else()
  add_library(freerun_cfd INTERFACE)
endif()
add_library(freerun::cfd ALIAS freerun_cfd)
