file(GLOB PLACECOVER_COVERAGE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# The fake-strategy tests are their own binary (they need neither io nor OMPL planning).
list(FILTER PLACECOVER_COVERAGE_TESTS EXCLUDE REGEX "_fake_test\\.cpp$")
placecover_add_test(test_coverage SOURCES ${PLACECOVER_COVERAGE_TESTS}
                    DEPS placecover::coverage placecover::io TBB::tbb)
placecover_add_test(test_coverage_fake SOURCES coverage_planner_fake_test.cpp
                    DEPS placecover::coverage TBB::tbb)
