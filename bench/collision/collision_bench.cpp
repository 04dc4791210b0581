// Collision and validity microbenchmarks on real robots (Panda, Fetch) with a ~100k-triangle
// environment mesh generated in code. Add robots in makeScenarios().
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "placecover/collision/collision.hpp"
#include "placecover/constraints/state_validator.hpp"
#include "placecover/core/log.hpp"
#include "placecover/core/rng.hpp"
#include "placecover/geometry/mesh.hpp"
#include "placecover/io/robot_config.hpp"
#include "placecover/robot/ik.hpp"
#include "placecover/robot/kinematics.hpp"
#include "placecover/robot/urdf_loader.hpp"

namespace pc = placecover;

namespace {

std::filesystem::path modelsDir() {
  const char* env = std::getenv("PLACECOVER_MODELS_DIR");
  return env != nullptr ? std::filesystem::path(env)
                        : std::filesystem::path(PLACECOVER_SOURCE_DIR) / ".." / "shared" / "models";
}

/// A rippled vertical wall facing the robot: x = x0 + 0.04 sin(8y) cos(6z), y in [-1.5, 1.5],
/// z in [0, 2]; n x n vertices, 2 (n-1)^2 triangles (n = 225: 100,352).
pc::geometry::TriangleMesh rippledWall(double x0, int n = 225) {
  pc::geometry::TriangleMesh m;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double y = -1.5 + 3.0 * i / (n - 1), z = 2.0 * j / (n - 1);
      m.vertices.emplace_back(x0 + 0.04 * std::sin(8 * y) * std::cos(6 * z), y, z);
    }
  }
  for (int i = 0; i + 1 < n; ++i) {
    for (int j = 0; j + 1 < n; ++j) {
      const int a = i * n + j, b = a + n;
      m.triangles.emplace_back(a, b, a + 1);
      m.triangles.emplace_back(a + 1, b, b + 1);
    }
  }
  return m;
}

/// One robot with its models, a validator and a fixed set of random configurations.
struct Scenario {
  std::string name;
  std::shared_ptr<const pc::robot::RobotModel> robot;
  std::shared_ptr<const pc::collision::CollisionModel> self;  ///< no environment
  std::shared_ptr<const pc::collision::CollisionModel> wall;  ///< with the 100k wall
  std::vector<Eigen::VectorXd> configs;
};

Scenario makeScenario(const std::string& name, std::shared_ptr<const pc::robot::RobotModel> robot,
                      double wall_x) {
  Scenario s;
  s.name = name;
  s.robot = std::move(robot);
  s.self = std::make_shared<const pc::collision::CollisionModel>(s.robot);  // default ACM
  s.wall = s.self->withEnvironment({{"wall", rippledWall(wall_x)}});
  pc::Rng rng(42);
  s.configs.resize(256);
  for (auto& q : s.configs) pc::robot::randomConfiguration(*s.robot, rng, q);
  return s;
}

Scenario makeScenario(const std::string& name, pc::robot::RobotDescription d, double wall_x) {
  return makeScenario(name, std::make_shared<const pc::robot::RobotModel>(std::move(d)), wall_x);
}

std::vector<Scenario> makeScenarios() {
  std::vector<Scenario> out;
  const auto robots = std::filesystem::path(PLACECOVER_SOURCE_DIR) / "robots";
  out.push_back(
      makeScenario("humanoid", pc::io::loadRobotConfig(robots / "humanoid/robot.yaml"), 0.6));
  out.push_back(
      makeScenario("manlift", pc::io::loadRobotConfig(robots / "manlift/robot.yaml"), 8.0));
  const auto dir = modelsDir();
  if (!std::filesystem::is_directory(dir)) {
    std::fprintf(stderr, "SKIPPED: models dir missing: %s\n", dir.c_str());
    return out;
  }
  {
    auto d = pc::robot::loadUrdf(dir / "panda" / "panda.urdf");
    d.base_link = "panda_link0";
    d.tool_link = "panda_hand";
    d.planning_joints.clear();
    for (int i = 1; i <= 7; ++i) d.planning_joints.push_back("panda_joint" + std::to_string(i));
    d.disabled_collisions = pc::robot::loadSrdfDisabledCollisions(dir / "panda" / "panda.srdf");
    out.push_back(makeScenario("panda", std::move(d), 0.5));
  }
  {
    auto d = pc::robot::loadUrdf(dir / "fetch" / "fetch.urdf");
    d.base_link = "base_link";
    d.tool_link = "gripper_link";
    d.planning_joints = {"torso_lift_joint",    "shoulder_pan_joint", "shoulder_lift_joint",
                         "upperarm_roll_joint", "elbow_flex_joint",   "forearm_roll_joint",
                         "wrist_flex_joint",    "wrist_roll_joint"};
    d.disabled_collisions = pc::robot::loadSrdfDisabledCollisions(dir / "fetch" / "fetch.srdf");
    out.push_back(makeScenario("fetch", std::move(d), 0.8));
  }
  return out;
}

void fk(benchmark::State& state, const Scenario* s) {
  pc::robot::RobotData rd(*s->robot);
  std::size_t i = 0;
  for (auto _ : state) {
    pc::robot::forwardKinematics(*s->robot, rd, s->configs[i++ % s->configs.size()]);
    benchmark::DoNotOptimize(rd.X_BT);
  }
}

void selfCollision(benchmark::State& state, const Scenario* s) {
  pc::robot::RobotData rd(*s->robot);
  pc::collision::CollisionData cd(*s->self);
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    pc::robot::forwardKinematics(*s->robot, rd, s->configs[i++ % s->configs.size()]);
    hits += pc::collision::selfCollision(*s->self, cd, rd) ? 1 : 0;
  }
  state.counters["colliding"] = static_cast<double>(hits) / static_cast<double>(i);
}

void environmentCollision(benchmark::State& state, const Scenario* s) {
  pc::robot::RobotData rd(*s->robot);
  pc::collision::CollisionData cd(*s->wall);
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    pc::robot::forwardKinematics(*s->robot, rd, s->configs[i++ % s->configs.size()]);
    hits += pc::collision::environmentCollision(*s->wall, cd, rd, Eigen::Isometry3d::Identity())
                ? 1
                : 0;
  }
  state.counters["colliding"] = static_cast<double>(hits) / static_cast<double>(i);
}

void validity(benchmark::State& state, const Scenario* s, double clearance) {
  pc::constraints::ValidatorSettings settings;
  settings.environment_clearance = clearance;  // 0: contact only (no distance query)
  const pc::constraints::StateValidator v(s->robot, s->wall, settings);
  pc::constraints::ValidatorData data(v);
  std::size_t i = 0, valid = 0;
  for (auto _ : state) {
    valid +=
        v.isValid(data, s->configs[i++ % s->configs.size()], Eigen::Isometry3d::Identity()) ? 1 : 0;
  }
  state.counters["valid"] = static_cast<double>(valid) / static_cast<double>(i);
}

void environmentDistance(benchmark::State& state, const Scenario* s) {
  pc::robot::RobotData rd(*s->robot);
  pc::collision::CollisionData cd(*s->wall);
  std::size_t i = 0;
  for (auto _ : state) {
    pc::robot::forwardKinematics(*s->robot, rd, s->configs[i++ % s->configs.size()]);
    benchmark::DoNotOptimize(
        pc::collision::environmentDistance(*s->wall, cd, rd, Eigen::Isometry3d::Identity()));
  }
}

void buildModel(benchmark::State& state, const Scenario* s) {
  pc::collision::CollisionSettings settings;
  settings.use_cache = false;  // measures the 5000-sample ACM build
  for (auto _ : state) {
    benchmark::DoNotOptimize(pc::collision::CollisionModel(s->robot, {}, settings).acm());
  }
}

void buildWall(benchmark::State& state, const Scenario* s) {
  const auto wall = rippledWall(0.5);
  for (auto _ : state) benchmark::DoNotOptimize(s->self->withEnvironment({{"wall", wall}}));
  state.counters["triangles"] = static_cast<double>(wall.size());
}

// The humanoid beside the conveyor scenario's belt A (a 4 x 0.6 x 0.8 m box mesh), base 0.7 m
// south of the belt's axis facing it; robot shapes padded by @p padding (0: plain contact).
// Random configurations, FK + environment contact per call.
void conveyorContact(benchmark::State& state, const Scenario* s, double padding) {
  pc::geometry::TriangleMesh belt = pc::geometry::makeBox(Eigen::Vector3d(4.0, 0.6, 0.8));
  for (auto& v : belt.vertices) v.z() += 0.4;
  pc::collision::CollisionSettings settings;
  settings.padding.links = padding;
  const pc::collision::CollisionModel model(s->robot, {{"belt_a", belt}}, settings);
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(0.0, -0.7, 0.0);
  X_WB.linear() =
      Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pc::robot::RobotData rd(*s->robot);
  pc::collision::CollisionData cd(model);
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    pc::robot::forwardKinematics(*s->robot, rd, s->configs[i++ % s->configs.size()]);
    hits += pc::collision::environmentCollision(model, cd, rd, X_WB) ? 1 : 0;
  }
  state.counters["colliding"] = static_cast<double>(hits) / static_cast<double>(i);
}

}  // namespace

int main(int argc, char** argv) {
  pc::log::setLevel(pc::log::Level::kWarn);
  static const std::vector<Scenario> scenarios = makeScenarios();
  for (const Scenario& s : scenarios) {
    const Scenario* p = &s;
    benchmark::RegisterBenchmark(("Fk/" + s.name).c_str(), fk, p);
    benchmark::RegisterBenchmark(("FkSelfCollision/" + s.name).c_str(), selfCollision, p);
    benchmark::RegisterBenchmark(("FkWall100kCollision/" + s.name).c_str(), environmentCollision,
                                 p);
    benchmark::RegisterBenchmark(("Validity/" + s.name).c_str(), validity, p, 0.0);
    benchmark::RegisterBenchmark(("ValidityClearance1cm/" + s.name).c_str(), validity, p, 0.01);
    benchmark::RegisterBenchmark(("ValidityClearance10cm/" + s.name).c_str(), validity, p, 0.1);
    if (s.name == "humanoid") {
      benchmark::RegisterBenchmark("FkConveyorContact/humanoid", conveyorContact, p, 0.0);
      benchmark::RegisterBenchmark("FkConveyorPadded1cm/humanoid", conveyorContact, p, 0.01);
    }
    benchmark::RegisterBenchmark(("FkWall100kDistance/" + s.name).c_str(), environmentDistance, p)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BuildModelAcm5000/" + s.name).c_str(), buildModel, p)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(2);
    benchmark::RegisterBenchmark(("BuildWall100k/" + s.name).c_str(), buildWall, p)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(2);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
