file(GLOB PLACECOVER_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(placecover ${PLACECOVER_APP_SOURCES})
target_link_libraries(placecover PRIVATE placecover::placecover CLI11::CLI11 placecover_warnings)
set_target_properties(placecover PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
