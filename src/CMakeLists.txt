# One folder per layer; each defines placecover::<layer>. Dependencies point down only.
add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(robot)
foreach(layer collision constraints reachability motion coverage placement io)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

add_library(placecover_all INTERFACE)
add_library(placecover::placecover ALIAS placecover_all)
foreach(layer core geometry robot collision constraints reachability motion coverage placement io
              io_plan)
  if(TARGET placecover_${layer})
    target_link_libraries(placecover_all INTERFACE placecover::${layer})
  endif()
endforeach()
