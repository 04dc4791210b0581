// Objective time against objective placements (issue 24): one scenario planned in mode best with
// both objectives (same seed), the mission figures of each and the search's trade-off (best total
// mission time per number of placements).
// Usage: bench_mission_objective SCENARIO.yaml [SEED]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "placecover/io/scenario.hpp"
#include "placecover/io/scenario_run.hpp"
#include "placecover/pipeline/config.hpp"
#include "placecover/pipeline/problem.hpp"

namespace pc = placecover;

namespace {

pc::placement::Solution planWith(const char* file, int seed, const std::string& objective) {
  pc::io::Scenario scenario = pc::io::loadScenario(file);
  pc::pipeline::applyMode(scenario.config, "best", scenario.given);
  scenario.mission.given = true;
  scenario.mission.objective = objective;
  const pc::io::PreparedScenario prepared = pc::io::prepareScenario(scenario, seed);
  return pc::pipeline::plan(prepared, prepared.config);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: bench_mission_objective SCENARIO.yaml [SEED]\n");
    return 2;
  }
  const int seed = argc > 2 ? std::atoi(argv[2]) : 1;
  double totals[2] = {0.0, 0.0};
  int k = 0;
  for (const std::string objective : {"placements", "time"}) {
    const pc::placement::Solution sol = planWith(argv[1], seed, objective);
    const auto& m = sol.mission;
    totals[k++] = m.total_time_s;
    std::printf(
        "%-10s placements %zu, coverage %.4f, setup %.1f s, travel %.1f s, arm %.1f s, total "
        "%.1f s, complete %d, planning %.1f s, mission step %.1f s, moves %d (kept %d)\n",
        objective.c_str(), sol.partials.size(), sol.coverage(), m.setup_time_s,
        m.base_travel_time_s, m.arm_time_s, m.total_time_s, m.complete ? 1 : 0, sol.total_s,
        m.planning_s, m.search_moves, m.search_accepted);
    if (objective == "time") {
      std::printf("pareto:");
      for (const auto& [n, t] : m.pareto) std::printf(" (%d, %.1f s)", n, t);
      std::printf("\n");
    }
  }
  std::printf("time / placements total: %.3f\n", totals[1] / totals[0]);
  return 0;
}
