# Google Benchmark binaries (built, never run by ctest).
foreach(dir robot collision reachability planner)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
