# Two targets: placecover::io (robot config, YAML helpers; no planner dependency, so the
# KDL oracle test can use it without OMPL in the process) and placecover::io_plan (scenario,
# planner runs, solution JSON, evaluation, report data).
placecover_add_layer(io
  SOURCES yaml_util.cpp robot_config.cpp
  DEPS placecover::robot yaml-cpp)
placecover_add_layer(io_plan
  SOURCES scenario.cpp scenario_run.cpp config_json.cpp solution_json.cpp report.cpp report_json.cpp
          report_robot.cpp evaluation.cpp bound.cpp trajectory_export.cpp
  DEPS placecover::io placecover::pipeline placecover::placement placecover::collision
       nlohmann_json::nlohmann_json
  PRIVATE_DEPS PkgConfig::TINYXML2)
