file(GLOB PLACECOVER_MOTION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
placecover_add_test(test_motion SOURCES ${PLACECOVER_MOTION_TESTS} DEPS placecover::motion
                    placecover::collision placecover::robot)
