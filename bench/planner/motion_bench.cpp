// Edge planning (RRTConnect + shortening + dense re-validation) on the motion test scenes.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <filesystem>

#include "../../tests/motion/motion_scenes.hpp"
#include "placecover/motion/edge_planner.hpp"

namespace {

using namespace placecover;  // NOLINT(google-build-using-namespace)

void reportEdge(benchmark::State& state, double failed, double samples, double checks,
                double plan, double simplify, double revalidate, double length) {
  const double n = static_cast<double>(state.iterations());
  state.counters["failed"] = failed / n;
  state.counters["samples"] = samples / n;
  state.counters["checks"] = checks / n;
  state.counters["plan_ms"] = 1e3 * plan / n;
  state.counters["simplify_ms"] = 1e3 * simplify / n;
  state.counters["revalidate_ms"] = 1e3 * revalidate / n;
  state.counters["tool_m"] = length / n;
}

void runEdges(benchmark::State& state, const std::shared_ptr<const constraints::StateValidator>& v,
              const motion::EdgePlannerSettings& settings, const Eigen::VectorXd& a,
              const Eigen::VectorXd& b) {
  motion::EdgePlanner planner(v, settings);
  std::uint64_t seed = 0;
  double failed = 0, samples = 0, checks = 0, plan = 0, simplify = 0, revalidate = 0, length = 0;
  for (auto _ : state) {
    const motion::EdgeResult r = planner.plan(a, b, Eigen::Isometry3d::Identity(), seed++);
    failed += r.solved() ? 0.0 : 1.0;
    samples += static_cast<double>(r.samples);
    checks += static_cast<double>(r.validity_checks + r.motion_checks);
    plan += r.planning_time;
    simplify += r.simplification_time;
    revalidate += r.revalidation_time;
    length += r.tool_path_length;
    benchmark::DoNotOptimize(r.waypoints.data());
  }
  reportEdge(state, failed, samples, checks, plan, simplify, revalidate, length);
}

// Arg: 1 = shorten (default settings), 0 = raw RRTConnect path.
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
  s.shortcut.max_attempts = static_cast<int>(state.range(1));
  s.shortcut.max_failures = static_cast<int>(state.range(2));
  s.shortcut.reduce_vertices = state.range(3) != 0;
  runEdges(state, motion_testing::narrowScene(), s, motion_testing::blockStart(),
           motion_testing::blockGoal());
}
BENCHMARK(BM_EdgePlanarNarrow)->ArgsProduct({{1}, {25, 50, 100}, {10, 30}, {0, 1}})->Unit(benchmark::kMillisecond);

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
  s.shortcut.max_attempts = static_cast<int>(state.range(1));
  s.shortcut.max_failures = static_cast<int>(state.range(2));
  s.shortcut.reduce_vertices = state.range(3) != 0;
  runEdges(state, motion_testing::pandaScene(models), s, motion_testing::pandaLeft(),
           motion_testing::pandaRight());
}
BENCHMARK(BM_EdgePandaWall)->ArgsProduct({{1}, {25, 50, 100}, {10, 30}, {0, 1}})->Unit(benchmark::kMillisecond);

}  // namespace
