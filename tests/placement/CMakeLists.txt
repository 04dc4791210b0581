file(GLOB PLACECOVER_PLACEMENT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
placecover_add_test(test_placement SOURCES ${PLACECOVER_PLACEMENT_TESTS}
                    DEPS placecover::io_plan TBB::tbb)
