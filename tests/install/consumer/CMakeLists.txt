# A stand-alone consumer of an installed placecover (tests/install/run_install_test.cmake).
# Needs nothing from the source tree but the robot config passed on its command line.
cmake_minimum_required(VERSION 3.25)
project(placecover_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(placecover 0.1 CONFIG REQUIRED)
# The test passes every layer the build made (comma-separated); by default the basic ones.
set(PLACECOVER_EXPECTED_LAYERS "core,robot,io" CACHE STRING "Layers that must be exported")
string(REPLACE "," ";" _layers "${PLACECOVER_EXPECTED_LAYERS}")
foreach(layer placecover ${_layers})
  if(NOT TARGET placecover::${layer})
    message(FATAL_ERROR "find_package(placecover) did not define placecover::${layer}")
  endif()
endforeach()

add_executable(placecover_consumer main.cpp)
target_compile_options(placecover_consumer PRIVATE -Wall -Wextra -Werror)
target_link_libraries(placecover_consumer PRIVATE placecover::placecover)
