# Benchmarks: built with the project, never run by the CI test step.
find_package(benchmark REQUIRED)
foreach(module rom identification cfd openfoam fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
