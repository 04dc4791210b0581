// Edge planning (RRTConnect + shortcutting + dense re-validation) on the motion test scenes.
// Counters are means per edge; "Time" is the wall time of one plan() call.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <filesystem>

#include "../../tests/motion/motion_scenes.hpp"
#include "placecover/motion/edge_planner.hpp"

namespace {

using namespace placecover;  // NOLINT(google-build-using-namespace)

struct Totals {
  double failed = 0, samples = 0, state_checks = 0, motion_checks = 0;
  double plan = 0, shorten = 0, revalidate = 0, tool = 0, joint = 0;

  void add(const motion::EdgeResult& r) {
    failed += r.solved() ? 0.0 : 1.0;
    samples += static_cast<double>(r.samples);
    state_checks += static_cast<double>(r.validity_checks);
    motion_checks += static_cast<double>(r.motion_checks);
    plan += r.planning_time;
    shorten += r.simplification_time;
    revalidate += r.revalidation_time;
    tool += r.tool_path_length;
    joint += r.joint_path_length;
  }

  void report(benchmark::State& state) const {
    const double n = static_cast<double>(state.iterations());
    state.counters["failed"] = failed / n;
    state.counters["samples"] = samples / n;
    state.counters["state_chk"] = state_checks / n;
    state.counters["motion_chk"] = motion_checks / n;
    state.counters["plan_ms"] = 1e3 * plan / n;
    state.counters["shorten_ms"] = 1e3 * shorten / n;
    state.counters["reval_ms"] = 1e3 * revalidate / n;
    state.counters["tool_m"] = tool / n;
    state.counters["joint_rad"] = joint / n;
  }
};

// Plans a -> b with a new seed per iteration.
void runEdges(benchmark::State& state, const std::shared_ptr<const constraints::StateValidator>& v,
              const motion::EdgePlannerSettings& settings, const Eigen::VectorXd& a,
              const Eigen::VectorXd& b) {
  motion::EdgePlanner planner(v, settings);
  std::uint64_t seed = 0;
  Totals totals;
  for (auto _ : state) {
    const motion::EdgeResult r = planner.plan(a, b, Eigen::Isometry3d::Identity(), seed++);
    totals.add(r);
    benchmark::DoNotOptimize(r.waypoints.data());
  }
  totals.report(state);
}

// Arg: 1 = shorten (default settings), 0 = the raw RRTConnect path.
void BM_EdgePlanarBlock(benchmark::State& state) {
  motion::EdgePlannerSettings s;
  s.shorten = state.range(0) != 0;
  runEdges(state, motion_testing::blockScene(), s, motion_testing::blockStart(),
           motion_testing::blockGoal());
}
BENCHMARK(BM_EdgePlanarBlock)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_EdgePlanarNarrow(benchmark::State& state) {
  motion::EdgePlannerSettings s;
  s.shorten = state.range(0) != 0;
  runEdges(state, motion_testing::narrowScene(), s, motion_testing::blockStart(),
           motion_testing::blockGoal());
}
BENCHMARK(BM_EdgePlanarNarrow)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_EdgePlanarDirect(benchmark::State& state) {
  runEdges(state, motion_testing::blockScene(), {}, motion_testing::blockStart(),
           Eigen::Vector3d(-0.6, 0.5, -0.5));
}
BENCHMARK(BM_EdgePlanarDirect)->Unit(benchmark::kMicrosecond);

void BM_EdgePandaWall(benchmark::State& state) {
  const auto models = motion_testing::modelsDir(std::filesystem::path(PLACECOVER_SOURCE_DIR) /
                                                ".." / "shared" / "models");
  if (models.empty()) {
    state.SkipWithError("SKIPPED: Panda model missing (set PLACECOVER_MODELS_DIR)");
    return;
  }
  motion::EdgePlannerSettings s;
  s.time_limit = 5.0;
  s.shorten = state.range(0) != 0;
  runEdges(state, motion_testing::pandaScene(models), s, motion_testing::pandaLeft(),
           motion_testing::pandaRight());
}
BENCHMARK(BM_EdgePandaWall)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
