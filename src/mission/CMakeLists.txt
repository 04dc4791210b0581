placecover_add_layer(mission
  SOURCES motion_model.cpp base_planner.cpp mission.cpp plane_bound.cpp
  DEPS placecover::coverage placecover::constraints placecover::collision placecover::robot
    placecover::core TBB::tbb
  PRIVATE_DEPS ompl::ompl)
