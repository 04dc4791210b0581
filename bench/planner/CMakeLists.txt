add_executable(bench_motion motion_bench.cpp)
target_link_libraries(bench_motion PRIVATE placecover::motion placecover::collision
                                           placecover::robot benchmark::benchmark_main
                                           placecover_warnings)
target_compile_definitions(bench_motion PRIVATE PLACECOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
