file(GLOB PLACECOVER_IO_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
placecover_add_test(test_io SOURCES ${PLACECOVER_IO_TESTS}
                    DEPS placecover::io placecover::io_plan placecover::collision)
# io only parses and formats: no algorithm header or call in src/io (tests/io/io_layer_check.cmake).
add_test(NAME io_layer_check
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/io_layer_check.cmake)
