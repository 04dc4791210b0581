add_executable(bench_reachability reachability_bench.cpp)
target_link_libraries(bench_reachability PRIVATE placecover::reachability placecover::io
                                                 benchmark::benchmark placecover_warnings)
target_compile_definitions(bench_reachability PRIVATE PLACECOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
