placecover_add_layer(collision
  SOURCES acm.cpp acm_builder.cpp acm_cache.cpp collision_model.cpp collision_queries.cpp
    footprint.cpp
  DEPS placecover::robot placecover::geometry placecover::core Eigen3::Eigen
  PRIVATE_DEPS fcl)
