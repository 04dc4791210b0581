file(GLOB PLACECOVER_REACHABILITY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
placecover_add_test(test_reachability SOURCES ${PLACECOVER_REACHABILITY_TESTS}
                    DEPS placecover::reachability placecover::io)
