// Reachability map benchmarks (docs/benchmarks.md, "Reachability map"): build throughput with
// self-collision checks on 2 threads, time to 99 % of the final voxels, map size, query costs.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "placecover/collision/collision_model.hpp"
#include "placecover/core/rng.hpp"
#include "placecover/io/robot_config.hpp"
#include "placecover/reachability/map_build.hpp"
#include "placecover/reachability/map_file.hpp"

namespace pc = placecover;
namespace rm = placecover::reachability;

namespace {

struct Robot {
  std::shared_ptr<const pc::collision::CollisionModel> collision;
  double resolution = 0.05;
};

// The robot config robots/NAME/robot.yaml as a collision model (null when missing).
const Robot* robot(const std::string& name) {
  static std::map<std::string, Robot> cache;
  if (auto it = cache.find(name); it != cache.end()) return &it->second;
  const auto path = std::filesystem::path(PLACECOVER_SOURCE_DIR) / "robots" / name / "robot.yaml";
  if (!std::filesystem::exists(path)) return nullptr;
  pc::collision::CollisionSettings cs;
  cs.use_cache = false;
  Robot r;
  r.collision = std::make_shared<const pc::collision::CollisionModel>(
      pc::io::loadRobotConfig(path), std::vector<pc::collision::EnvironmentMesh>{}, cs);
  r.resolution = name == "manlift" ? 0.5 : 0.05;
  return &cache.emplace(name, std::move(r)).first->second;
}

rm::BuildSettings settingsFor(const Robot& r, std::uint64_t samples) {
  rm::BuildSettings s;
  s.resolution = r.resolution;
  s.samples = samples;
  s.threads = 2;
  return s;
}

// A map built once per robot for the query benchmarks.
const rm::ReachabilityMap* queryMap(const std::string& name) {
  static std::map<std::string, rm::ReachabilityMap> maps;
  if (auto it = maps.find(name); it != maps.end()) return &it->second;
  const Robot* r = robot(name);
  if (r == nullptr) return nullptr;
  return &maps.emplace(name, rm::buildMap(*r->collision, settingsFor(*r, 1000000))).first->second;
}

// Random points in the map's box, about half of them in reached voxels.
std::vector<Eigen::Vector3d> queryPoints(const rm::ReachabilityMap& map, std::size_t n) {
  pc::Rng rng(17);
  const Eigen::Vector3d lo = map.grid().minCorner(), hi = map.grid().maxCorner();
  std::vector<Eigen::Vector3d> p(n);
  for (auto& x : p) {
    x = Eigen::Vector3d(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()),
                        rng.uniform(lo.z(), hi.z()));
  }
  return p;
}

void BM_BuildSamples(benchmark::State& state, const std::string& name) {
  const Robot* r = robot(name);
  if (r == nullptr) return state.SkipWithError("robot config missing");
  const auto samples = static_cast<std::uint64_t>(state.range(0));
  rm::BuildReport report;
  for (auto _ : state) {
    auto map = rm::buildMap(*r->collision, settingsFor(*r, samples), {}, &report);
    benchmark::DoNotOptimize(map.numFilled());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["self_colliding_%"] = 100.0 * report.self_colliding / report.samples;
}
BENCHMARK_CAPTURE(BM_BuildSamples, humanoid, std::string("humanoid"))
    ->Arg(500000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);
BENCHMARK_CAPTURE(BM_BuildSamples, manlift, std::string("manlift"))
    ->Arg(500000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

// One long build: when does the filled-voxel count reach 99 % of its final value; map sizes.
void BM_BuildTo99(benchmark::State& state, const std::string& name) {
  const Robot* r = robot(name);
  if (r == nullptr) return state.SkipWithError("robot config missing");
  rm::BuildReport report;
  rm::ReachabilityMap map;
  for (auto _ : state) {
    map = rm::buildMap(*r->collision, settingsFor(*r, static_cast<std::uint64_t>(state.range(0))),
                       {}, &report);
  }
  const int k = report.checkpointReaching(0.99);
  state.counters["seconds_to_99%"] = report.checkpoint_seconds[static_cast<std::size_t>(k)];
  state.counters["samples_to_99%"] =
      static_cast<double>(report.growth[static_cast<std::size_t>(k)].samples);
  state.counters["filled_voxels"] = static_cast<double>(map.numFilled());
  state.counters["memory_bytes"] = static_cast<double>(map.memoryBytes());
  state.counters["file_bytes"] = static_cast<double>(rm::serializeMap(map).size());
  state.counters["samples_per_s"] = report.samplesPerSecond();
}
BENCHMARK_CAPTURE(BM_BuildTo99, humanoid, std::string("humanoid"))
    ->Arg(4000000)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_BuildTo99, manlift, std::string("manlift"))
    ->Arg(8000000)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

void BM_PointQuery(benchmark::State& state, const std::string& name) {
  const rm::ReachabilityMap* map = queryMap(name);
  if (map == nullptr) return state.SkipWithError("robot config missing");
  const auto p = queryPoints(*map, 4096);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(map->quality(p[i]));
    i = (i + 1) & 4095U;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_PointQuery, humanoid, std::string("humanoid"));
BENCHMARK_CAPTURE(BM_PointQuery, manlift, std::string("manlift"));

void BM_DirectionQuery(benchmark::State& state, const std::string& name) {
  const rm::ReachabilityMap* map = queryMap(name);
  if (map == nullptr) return state.SkipWithError("robot config missing");
  const auto p = queryPoints(*map, 4096);
  pc::Rng rng(5);
  std::vector<Eigen::Vector3d> d(4096);
  for (auto& x : d) x = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(map->quality(p[i], d[i]));
    i = (i + 1) & 4095U;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_DirectionQuery, humanoid, std::string("humanoid"));

// The query of Algorithm 2 with a normal tolerance: best bin within 0.5 rad of the direction.
void BM_ConeQuery(benchmark::State& state, const std::string& name) {
  const rm::ReachabilityMap* map = queryMap(name);
  if (map == nullptr) return state.SkipWithError("robot config missing");
  const auto p = queryPoints(*map, 4096);
  pc::Rng rng(5);
  std::vector<Eigen::Vector3d> d(4096);
  for (auto& x : d) x = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(map->quality(p[i], d[i], 0.5));
    i = (i + 1) & 4095U;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_ConeQuery, humanoid, std::string("humanoid"));

void BM_BatchWorldQuery(benchmark::State& state) {
  const rm::ReachabilityMap* map = queryMap("humanoid");
  if (map == nullptr) return state.SkipWithError("robot config missing");
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(2.0, 1.0, 0.0);
  auto p = queryPoints(*map, 4096);
  for (auto& x : p) x = X_WB * x;
  std::vector<float> out(p.size());
  for (auto _ : state) {
    map->qualityWorld(X_WB, p, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(p.size()));
}
BENCHMARK(BM_BatchWorldQuery);

void BM_ParseFile(benchmark::State& state, const std::string& name) {
  const rm::ReachabilityMap* map = queryMap(name);
  if (map == nullptr) return state.SkipWithError("robot config missing");
  const std::string bytes = rm::serializeMap(*map);
  for (auto _ : state) benchmark::DoNotOptimize(rm::parseMap(bytes, "bench").numFilled());
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes.size()));
}
BENCHMARK_CAPTURE(BM_ParseFile, humanoid, std::string("humanoid"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ParseFile, manlift, std::string("manlift"))->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
