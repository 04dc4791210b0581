# Robot-layer microbenchmarks (FK, Jacobian, manipulability, IK). Built, never run by ctest.
add_executable(bench_robot robot_bench.cpp)
target_link_libraries(bench_robot PRIVATE placecover::robot placecover::io benchmark::benchmark
                                          placecover_warnings)
target_compile_definitions(bench_robot PRIVATE PLACECOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
