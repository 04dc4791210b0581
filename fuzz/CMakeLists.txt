# libFuzzer harnesses of the input parsers (fuzz/README.md; scripts/fuzz.sh configures, builds
# and runs them). Added by the top-level CMakeLists.txt when PLACECOVER_FUZZ is ON, which needs
# clang and instruments every project target with -fsanitize=fuzzer-no-link plus the sanitizers
# of PLACECOVER_SANITIZE (default address,undefined; cmake/PlacecoverSanitize.cmake).
add_library(placecover_fuzz_support STATIC fuzz_support.cpp)
target_link_libraries(placecover_fuzz_support PUBLIC placecover::geometry placecover::core
                      PRIVATE nlohmann_json::nlohmann_json placecover_warnings)
target_compile_definitions(placecover_fuzz_support PRIVATE
                           PLACECOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# placecover_add_fuzzer(NAME SOURCES ... DEPS ...): the harness fuzz_NAME (libFuzzer's main).
function(placecover_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(fuzz_${name} ${ARG_SOURCES})
  target_link_libraries(fuzz_${name} PRIVATE placecover_fuzz_support ${ARG_DEPS}
                                             placecover_warnings)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set_property(GLOBAL APPEND PROPERTY PLACECOVER_FUZZERS fuzz_${name})
endfunction()

placecover_add_fuzzer(scenario SOURCES scenario_fuzzer.cpp DEPS placecover::io_plan)
placecover_add_fuzzer(robot SOURCES robot_fuzzer.cpp robot_support.cpp DEPS placecover::io)
placecover_add_fuzzer(urdf SOURCES urdf_fuzzer.cpp robot_support.cpp DEPS placecover::robot)
placecover_add_fuzzer(mesh SOURCES mesh_fuzzer.cpp DEPS placecover::geometry)
placecover_add_fuzzer(map SOURCES map_fuzzer.cpp DEPS placecover::reachability PkgConfig::ZSTD)
placecover_add_fuzzer(report SOURCES report_fuzzer.cpp DEPS placecover::io_plan)

# Seed conversion for fuzz_map (not a fuzzer).
add_executable(fuzz_map_seeds map_seeds.cpp)
target_link_libraries(fuzz_map_seeds PRIVATE placecover::core PkgConfig::ZSTD placecover_warnings)

# Every harness and the seed tool: `cmake --build build-fuzz --target placecover_fuzzers`.
get_property(_placecover_fuzzers GLOBAL PROPERTY PLACECOVER_FUZZERS)
add_custom_target(placecover_fuzzers DEPENDS ${_placecover_fuzzers} fuzz_map_seeds)
