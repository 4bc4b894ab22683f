# One folder per module; each folder registers its suites with freerun_add_test.
include(GoogleTest)
foreach(module core rom identification cfd cli openfoam docs fuzz kill)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
