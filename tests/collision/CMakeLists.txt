placecover_add_test(test_collision
  SOURCES collision_test.cpp acm_test.cpp padding_test.cpp
  DEPS placecover::collision)
