file(GLOB PLACECOVER_IO_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
placecover_add_test(test_io SOURCES ${PLACECOVER_IO_TESTS}
                    DEPS placecover::io placecover::io_plan placecover::collision)
