add_executable(bench_motion motion_bench.cpp)
target_link_libraries(bench_motion PRIVATE placecover::motion placecover::collision
                                           placecover::robot benchmark::benchmark_main
                                           placecover_warnings)
target_compile_definitions(bench_motion PRIVATE PLACECOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# End-to-end runner (a plain executable: whole planner runs, per-phase times).
add_executable(bench_e2e e2e_runner.cpp)
target_link_libraries(bench_e2e PRIVATE placecover::io_plan placecover_warnings)
target_compile_definitions(bench_e2e PRIVATE PLACECOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Execution time of planned trajectories against the trapezoidal baseline (a plain executable
# reading solution.json files).
add_executable(bench_timing timing_compare.cpp)
target_link_libraries(bench_timing PRIVATE placecover::motion nlohmann_json::nlohmann_json
                                           placecover_warnings)

# Base travel of the mission's order against nearest-neighbour and Euclidean 2-opt orders on the
# same planned legs (issue 24; a plain executable: bench_mission SCENARIO.yaml solution.json).
add_executable(bench_mission mission_compare.cpp)
target_link_libraries(bench_mission PRIVATE placecover::io_plan placecover::mission
                                            nlohmann_json::nlohmann_json placecover_warnings)

# Objective time against objective placements on one scenario (issue 24; a plain executable:
# bench_mission_objective SCENARIO.yaml [SEED]).
add_executable(bench_mission_objective mission_objective.cpp)
target_link_libraries(bench_mission_objective PRIVATE placecover::io_plan placecover_warnings)
# Independent check of exported trajectories (issue 23 targets; a plain executable:
# trajectory_check SCENARIO.yaml DIR/solution.json EXPORT.csv, the CSV of `placecover export
# --dt 0.001`). ctest cli.trajectory_check runs it on small copies of the bundled scenarios.
add_executable(trajectory_check trajectory_check.cpp)
target_link_libraries(trajectory_check PRIVATE placecover::io_plan TBB::tbb
                                               nlohmann_json::nlohmann_json placecover_warnings)
