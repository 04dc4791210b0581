file(GLOB PLACECOVER_PIPELINE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
placecover_add_test(test_pipeline SOURCES ${PLACECOVER_PIPELINE_TESTS}
                    DEPS placecover::io_plan TBB::tbb)
