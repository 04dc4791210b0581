/// @file
/// Robot-layer microbenchmarks: tool FK, all-link FK, tool Jacobian (+ manipulability) and IK
/// (position, position + axis within 0.1 rad, full pose) on reachable targets.
///
/// Robots: Panda and Fetch from the models directory (env PLACECOVER_MODELS_DIR, default
/// PLACECOVER_SOURCE_DIR/../shared/models), plus robots/humanoid/robot.yaml and
/// robots/manlift/robot.yaml when they exist. IK targets are the tool poses of random
/// configurations within the limits; every solve is seeded with the transport configuration.
/// Counters: success (fraction of solves that converged), seed_success (converged in the first
/// attempt, from the transport seed), median_us / p90_us (per-solve wall time), attempts and
/// iterations per solve.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "placecover/core/rng.hpp"
#include "placecover/io/robot_config.hpp"
#include "placecover/robot/ik.hpp"
#include "placecover/robot/kinematics.hpp"
#include "placecover/robot/urdf_loader.hpp"

namespace placecover {
namespace {

namespace fs = std::filesystem;
using robot::RobotData;
using robot::RobotModel;

constexpr std::size_t kConfigs = 256;  // power of two: cycled with a mask
constexpr std::uint64_t kSeed = 20240611;

fs::path envPath(const char* name, const fs::path& fallback) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? fs::path(v) : fallback;
}

fs::path sourceDir() { return envPath("PLACECOVER_SOURCE_DIR", PLACECOVER_SOURCE_DIR); }
fs::path modelsDir() {
  return envPath("PLACECOVER_MODELS_DIR", sourceDir() / ".." / "shared" / "models");
}

// Panda: arm joints, tool = TCP 0.1034 m in front of panda_hand (z faces the surface),
// transport = the SRDF "transport" group state.
std::shared_ptr<const RobotModel> pandaModel(const fs::path& models) {
  robot::RobotDescription d = robot::loadUrdf(models / "panda" / "panda.urdf");
  d.base_link = "panda_link0";
  d.tool_link = "panda_hand";
  d.X_LT = Eigen::Translation3d(0.0, 0.0, 0.1034) * Eigen::Isometry3d::Identity();
  d.tool_axis_T = Eigen::Vector3d::UnitZ();
  d.planning_joints.clear();
  for (int i = 1; i <= 7; ++i) d.planning_joints.push_back("panda_joint" + std::to_string(i));
  d.transport = {{"panda_joint2", -0.5599}, {"panda_joint4", -2.97}, {"panda_joint7", 0.785}};
  return std::make_shared<const RobotModel>(std::move(d));
}

// Fetch: torso + 7 arm joints (SRDF group arm_with_torso), tool = gripper_link (x faces the
// surface), transport = the usual tucked arm (fetch_teleop tuck_arm.py).
std::shared_ptr<const RobotModel> fetchModel(const fs::path& models) {
  robot::RobotDescription d = robot::loadUrdf(models / "fetch" / "fetch.urdf");
  d.base_link = "base_link";
  d.tool_link = "gripper_link";
  d.tool_axis_T = Eigen::Vector3d::UnitX();
  d.planning_joints = {"torso_lift_joint",    "shoulder_pan_joint", "shoulder_lift_joint",
                       "upperarm_roll_joint", "elbow_flex_joint",   "forearm_roll_joint",
                       "wrist_flex_joint",    "wrist_roll_joint"};
  d.transport = {{"shoulder_pan_joint", 1.32},
                 {"shoulder_lift_joint", 1.40},
                 {"upperarm_roll_joint", -0.2},
                 {"elbow_flex_joint", 1.72},
                 {"wrist_flex_joint", 1.66}};
  return std::make_shared<const RobotModel>(std::move(d));
}

// Precomputed random configurations (within limits) and the tool poses they reach.
struct Fixture {
  std::string name;
  std::shared_ptr<const RobotModel> model;
  std::vector<Eigen::VectorXd> q;
  std::vector<Eigen::Isometry3d> X_BT;
};

std::shared_ptr<Fixture> makeFixture(std::string name, std::shared_ptr<const RobotModel> model) {
  auto f = std::make_shared<Fixture>();
  f->name = std::move(name);
  f->model = std::move(model);
  Rng rng(kSeed);
  RobotData data(*f->model);
  for (std::size_t i = 0; i < kConfigs; ++i) {
    Eigen::VectorXd q;
    robot::randomConfiguration(*f->model, rng, q);
    robot::toolForwardKinematics(*f->model, data, q);
    f->q.push_back(q);
    f->X_BT.push_back(data.X_BT);
  }
  return f;
}

void toolFk(benchmark::State& state, const std::shared_ptr<Fixture>& f) {
  RobotData data(*f->model);
  std::size_t i = 0;
  for (auto _ : state) {
    robot::toolForwardKinematics(*f->model, data, f->q[i]);
    benchmark::DoNotOptimize(data.X_BT);
    i = (i + 1) & (kConfigs - 1);
  }
  state.counters["dofs"] = f->model->numPlanning();
}

void allLinkFk(benchmark::State& state, const std::shared_ptr<Fixture>& f) {
  RobotData data(*f->model);
  std::size_t i = 0;
  for (auto _ : state) {
    robot::forwardKinematics(*f->model, data, f->q[i]);
    benchmark::DoNotOptimize(data.X_BL.data());
    benchmark::ClobberMemory();
    i = (i + 1) & (kConfigs - 1);
  }
  state.counters["links"] = static_cast<double>(f->model->links().size());
}

void toolJacobian(benchmark::State& state, const std::shared_ptr<Fixture>& f) {
  RobotData data(*f->model);
  std::size_t i = 0;
  for (auto _ : state) {
    robot::toolJacobian(*f->model, data, f->q[i]);
    benchmark::DoNotOptimize(data.J.data());
    benchmark::ClobberMemory();
    i = (i + 1) & (kConfigs - 1);
  }
}

void toolJacobianManipulability(benchmark::State& state, const std::shared_ptr<Fixture>& f) {
  RobotData data(*f->model);
  std::size_t i = 0;
  for (auto _ : state) {
    robot::toolJacobian(*f->model, data, f->q[i]);
    double w = robot::manipulability(*f->model, data, f->q[i]);
    benchmark::DoNotOptimize(w);
    i = (i + 1) & (kConfigs - 1);
  }
}

robot::IkTarget ikTarget(const Fixture& f, std::size_t i, robot::IkTaskKind kind) {
  robot::IkTarget t;
  t.kind = kind;
  t.p_BT = f.X_BT[i].translation();
  t.direction_B = f.X_BT[i].linear() * f.model->tool().axis_T;
  t.axis_tolerance = 0.1;
  t.R_BT = f.X_BT[i].linear();
  return t;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

void ik(benchmark::State& state, const std::shared_ptr<Fixture>& f, robot::IkTaskKind kind) {
  const RobotModel& model = *f->model;
  RobotData data(model);
  robot::IkSolver solver(model);
  std::vector<robot::IkTarget> targets;
  for (std::size_t i = 0; i < kConfigs; ++i) targets.push_back(ikTarget(*f, i, kind));
  Rng rng(deriveSeed(kSeed, {static_cast<std::uint64_t>(kind)}));
  std::vector<double> times_us;
  times_us.reserve(1U << 16U);
  std::size_t i = 0;
  double successes = 0;
  double seed_successes = 0;
  double attempts = 0;
  double iterations = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    robot::IkResult r = solver.solve(data, targets[i], model.transport(), rng);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(r.q.data());
    times_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    successes += r.ok() ? 1.0 : 0.0;
    seed_successes += r.ok() && r.attempts == 1 ? 1.0 : 0.0;
    attempts += r.attempts;
    iterations += r.iterations;
    i = (i + 1) & (kConfigs - 1);
  }
  const auto n = static_cast<double>(state.iterations());
  state.counters["success"] = successes / n;
  state.counters["seed_success"] = seed_successes / n;
  state.counters["attempts"] = attempts / n;
  state.counters["iters"] = iterations / n;
  state.counters["median_us"] = percentile(times_us, 0.5);
  state.counters["p90_us"] = percentile(times_us, 0.9);
}

void registerRobot(const std::shared_ptr<Fixture>& f) {
  const std::string& n = f->name;
  benchmark::RegisterBenchmark(("ToolFK/" + n).c_str(), toolFk, f);
  benchmark::RegisterBenchmark(("AllLinkFK/" + n).c_str(), allLinkFk, f);
  benchmark::RegisterBenchmark(("ToolJacobian/" + n).c_str(), toolJacobian, f);
  benchmark::RegisterBenchmark(("ToolJacobian+Manipulability/" + n).c_str(),
                               toolJacobianManipulability, f);
  // A fixed number of solves (each of the kConfigs targets 8 times) keeps the success rate and
  // the per-solve percentiles comparable between robots and runs.
  const std::pair<const char*, robot::IkTaskKind> kinds[] = {
      {"IK/position/", robot::IkTaskKind::kPosition},
      {"IK/position+axis(0.1rad)/", robot::IkTaskKind::kPositionAxis},
      {"IK/pose/", robot::IkTaskKind::kPose}};
  for (const auto& [prefix, kind] : kinds) {
    benchmark::RegisterBenchmark((prefix + n).c_str(), ik, f, kind)
        ->Iterations(2048)
        ->Unit(benchmark::kMicrosecond);
  }
}

void registerAll() {
  const fs::path models = modelsDir();
  if (fs::is_directory(models)) {
    registerRobot(makeFixture("panda", pandaModel(models)));
    registerRobot(makeFixture("fetch", fetchModel(models)));
  } else {
    std::fprintf(stderr, "SKIPPED: PLACECOVER_MODELS_DIR %s not found (no Panda / Fetch)\n",
                 models.string().c_str());
  }
  for (const char* name : {"humanoid", "manlift"}) {
    const fs::path cfg = sourceDir() / "robots" / name / "robot.yaml";
    if (fs::is_regular_file(cfg)) {
      registerRobot(makeFixture(name, io::loadRobotConfig(cfg)));
    } else {
      std::fprintf(stderr, "note: %s not found, %s not benchmarked\n", cfg.string().c_str(), name);
    }
  }
}

}  // namespace
}  // namespace placecover

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  placecover::registerAll();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
