# The composition root: Problem + PlannerConfig -> prepared world and query -> Solution, the
# bound, the evaluation, the no-coverage diagnosis, and the strategy registry. Every file
# in strategies/ is one registered strategy (see strategies.def).
file(GLOB PLACECOVER_STRATEGY_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/strategies/*.cpp)
placecover_add_layer(pipeline
  SOURCES config.cpp settings.cpp registry.cpp problem.cpp bound.cpp diagnose.cpp evaluation.cpp
          timing.cpp export.cpp mission_search.cpp raster.cpp ${PLACECOVER_STRATEGY_SOURCES}
  DEPS placecover::placement)
