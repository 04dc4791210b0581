placecover_add_test(test_pipeline SOURCES pipeline_test.cpp DEPS placecover::io_plan TBB::tbb)
