file(GLOB PLACECOVER_PLACEMENT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# The fake-strategy tests are their own binary (no scenario files, no OMPL planning).
list(FILTER PLACECOVER_PLACEMENT_TESTS EXCLUDE REGEX "_fake_test\\.cpp$")
placecover_add_test(test_placement SOURCES ${PLACECOVER_PLACEMENT_TESTS}
                    DEPS placecover::io_plan TBB::tbb)
placecover_add_test(test_placement_fake SOURCES combined_fake_test.cpp verified_fake_test.cpp
                    DEPS placecover::placement TBB::tbb)
