file(GLOB PLACECOVER_COVERAGE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
placecover_add_test(test_coverage SOURCES ${PLACECOVER_COVERAGE_TESTS}
                    DEPS placecover::coverage placecover::io TBB::tbb)
