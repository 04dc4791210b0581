# Collision-layer microbenchmarks (self, validity, 100k-triangle environment). Built, never run by
# ctest. Models dir: env PLACECOVER_MODELS_DIR, default <source>/../shared/models.
add_executable(bench_collision collision_bench.cpp)
target_link_libraries(bench_collision PRIVATE placecover::constraints placecover::collision placecover::io
                                              benchmark::benchmark placecover_warnings)
target_compile_definitions(bench_collision PRIVATE PLACECOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
