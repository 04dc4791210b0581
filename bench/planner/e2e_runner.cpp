// End-to-end benchmark runner: plans the bundled paper scenarios a few times and prints the
// per-phase times (the reachability map comes from the cache; its build time is printed once).
// Usage: bench_e2e [RUNS] [SCENARIO.yaml ...]   (default: 3 runs of both paper scenarios; the
// scale scenarios are bench/scale/conveyor_{2x,4x}.yaml). PLACECOVER_MODE=paper|best overrides
// the scenarios' algorithm.mode.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "placecover/io/evaluation.hpp"
#include "placecover/io/scenario_run.hpp"

int main(int argc, char** argv) {
  namespace io = placecover::io;
  namespace pipeline = placecover::pipeline;
  const int runs = argc > 1 ? std::atoi(argv[1]) : 3;
  std::vector<std::string> files;
  for (int i = 2; i < argc; ++i) files.emplace_back(argv[i]);
  if (files.empty()) {
    files = {PLACECOVER_SOURCE_DIR "/scenarios/manlift_facade/scenario.yaml",
             PLACECOVER_SOURCE_DIR "/scenarios/humanoid_conveyor/scenario.yaml"};
  }
  try {
    for (const auto& file : files) {
      io::Scenario scenario = io::loadScenario(file);
      if (const char* mode = std::getenv("PLACECOVER_MODE"))
        pipeline::applyMode(scenario.config, mode, scenario.given);
      const auto base = io::prepareScenario(scenario, scenario.config.seed);
      std::printf("%s: setup %.2f s, map %s in %.2f s\n", scenario.name.c_str(),
                  base.prepare_seconds, pipeline::toString(base.map_origin), base.map_seconds);
      pipeline::EvaluateSettings es;
      es.runs = runs;
      es.first_seed = scenario.config.seed;
      const auto summary =
          io::summaryToJson(scenario, pipeline::evaluate(base, base.problem, base.config, es), "");
      std::printf("%s, %d runs (mean +- std):\n", scenario.name.c_str(), runs);
      for (const char* key : {"runtime_total_s", "runtime_reachability_s", "runtime_verification_s",
                              "runtime_guard_sampling_s", "runtime_trajectory_planning_s",
                              "runtime_tsp_s", "partial_solutions", "guards", "path_length_m",
                              "coverage", "edges_planned", "edges_all_pairs", "pairs_checked"}) {
        std::printf("  %-30s %10.4f +- %.4f\n", key, summary["metrics"][key]["mean"].get<double>(),
                    summary["metrics"][key]["std"].get<double>());
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_e2e: %s\n", e.what());
    return 2;
  }
  return 0;
}
