placecover_add_layer(constraints
  SOURCES stability.cpp state_validator.cpp
  DEPS placecover::collision placecover::robot placecover::geometry placecover::core
       Eigen3::Eigen)
