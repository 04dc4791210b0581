placecover_add_layer(coverage
  SOURCES guard_sampler.cpp tour_solver.cpp coverage_planner.cpp birrt_edge_solver.cpp
          guard_graph.cpp edge_cost.cpp swept_coverage.cpp raster.cpp
  DEPS placecover::motion placecover::constraints TBB::tbb
  PRIVATE_DEPS Boost::headers)
