file(GLOB PLACECOVER_ROBOT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
placecover_add_test(test_robot SOURCES ${PLACECOVER_ROBOT_TESTS} DEPS placecover::robot placecover::io)
