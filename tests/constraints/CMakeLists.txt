placecover_add_test(test_constraints
  SOURCES constraints_test.cpp
  DEPS placecover::constraints)
