// End to end on the small bundled scenario, with an independent re-check of the solution.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <tuple>

#include "../support/recheck.hpp"
#include "../support/temp_dir.hpp"
#include "placecover/core/error.hpp"
#include "placecover/io/robot_config.hpp"
#include "placecover/io/scenario_run.hpp"
#include "placecover/io/solution_json.hpp"
#include "placecover/motion/path.hpp"
#include "placecover/reachability/map_build.hpp"
#include "placecover/reachability/map_file.hpp"

namespace placecover {
namespace {

const std::filesystem::path kSmall =
    std::filesystem::path(PLACECOVER_SOURCE_DIR) / "scenarios/small_humanoid/scenario.yaml";

struct PlanRun {
  io::PreparedScenario prepared;
  placement::Solution solution;
};

PlanRun plan(std::uint64_t seed, const std::string& mode = "best") {
  static const bool cache_set = [] {
    const auto dir = std::filesystem::temp_directory_path() / "placecover-test-cache";
    ::setenv("PLACECOVER_CACHE_DIR", dir.c_str(), 0);
    return true;
  }();
  (void)cache_set;
  io::Scenario scenario = io::loadScenario(kSmall);
  pipeline::applyMode(scenario.config, mode, scenario.given);
  PlanRun r{io::prepareScenario(std::move(scenario), seed), {}};
  r.solution = pipeline::plan(r.prepared, r.prepared.config);
  return r;
}

TEST(EndToEnd, SmallScenarioCoversPointsWithFewPlacements) {
  const PlanRun r = plan(3);
  const auto& sol = r.solution;
  EXPECT_EQ(sol.target_count, 60U);
  EXPECT_GE(sol.coverage(), 0.2);
  EXPECT_GE(sol.partials.size(), 1U);
  EXPECT_LE(sol.partials.size(), 4U);  // at most one per candidate pose
}

class EndToEndModes : public ::testing::TestWithParam<std::string> {};

TEST_P(EndToEndModes, SolutionPassesAnIndependentRecheck) {
  const PlanRun r = plan(3, GetParam());
  const auto& p = r.prepared;
  const std::size_t n = testing::recheckPlan(p, r.solution, {p.validator.get()});
  EXPECT_EQ(n, r.solution.covered.size());
  const auto doc = io::solutionToJson(p, r.solution);
  EXPECT_EQ(doc["metrics"]["covered_points"].template get<std::size_t>(), n);
  EXPECT_EQ(doc["metrics"]["partial_solutions"].template get<std::size_t>(),
            r.solution.partials.size());
}

INSTANTIATE_TEST_SUITE_P(PaperAndBest, EndToEndModes, ::testing::Values("paper", "best"));

TEST(EndToEnd, BestModeCoversMoreWithNoMorePlacementsAndLessPathPerPoint) {
  const PlanRun paper = plan(3, "paper");
  const PlanRun best = plan(3, "best");
  EXPECT_GE(best.solution.covered.size(), paper.solution.covered.size());
  EXPECT_LE(best.solution.partials.size(), paper.solution.partials.size());
  EXPECT_LT(best.solution.pathLength() / static_cast<double>(best.solution.covered.size()),
            paper.solution.pathLength() / static_cast<double>(paper.solution.covered.size()));
  for (const auto& part : best.solution.partials) {
    EXPECT_LE(part.plan.edges_planned, part.plan.edges_all_pairs);
  }
}

std::string fingerprint(const PlanRun& r) {
  auto doc = io::solutionToJson(r.prepared, r.solution);
  doc["metrics"].erase("runtime_s");
  for (auto& part : doc["partial_solutions"]) {
    part.erase("runtime_s");
    part.erase("elapsed_s");
  }
  return doc.dump();
}

TEST(EndToEnd, SameSeedSameSolutionAtOneAndTwoThreads) {
  std::string one;
  std::string two;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = fingerprint(plan(5));
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
    two = fingerprint(plan(5));
  }
  EXPECT_EQ(one, two);
}

TEST(ScenarioErrors, BadScenariosNameTheProblem) {
  testing::TempDir dir;
  const std::string robot = std::string(PLACECOVER_SOURCE_DIR) + "/robots/humanoid/robot.yaml";
  const std::string base = "robot: " + robot + "\nplacements: {poses: [[0, -0.75, 0]]}\n";
  auto err = [&](const std::string& name, const std::string& text) {
    const auto f = dir.write(name, text);
    try {
      io::loadScenario(f);
    } catch (const Error& e) {
      return std::string(e.what()).substr(f.string().size());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(err("a.yaml", base + "targets: []\n"),
            ": key 'targets': needs at least one target surface");
  EXPECT_EQ(err("b.yaml", base + "targets: [{rectangle: {size: [1, 1]}}]\ncolour: red\n"),
            ": unknown key 'colour'");
  {
    const auto f = dir.write("c.yaml", base + "targets: [{mesh: nope.stl}]\n");
    try {
      io::loadScenario(f);
      ADD_FAILURE() << "expected an error";
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()),
                (dir.path() / "nope.stl").string() + ": mesh file not found");
    }
  }
  EXPECT_EQ(err("d.yaml", base + "targets: [{rectangle: {size: [1, 1]}}]\n"
                                 "task: {coverage_radius: -1}\n"),
            ": key 'task.coverage_radius': must be in (0, 10] (docs/limits.md), got -1.000000");
  EXPECT_EQ(err("d2.yaml", base + "targets: [{rectangle: {size: [1, 1]}}]\n"
                                  "task: {clearance: -0.01}\n"),
            ": key 'task.clearance': must be in [0, 10] (docs/limits.md), got -0.010000");
  EXPECT_EQ(err("d3.yaml", base + "targets: [{rectangle: {size: [1, 1]}}]\n"
                                  "task: {clearance: .nan}\n"),
            ": key 'task.clearance': expected a finite number, got '.nan'");
  EXPECT_EQ(
      err("e.yaml", "robot: missing.yaml\n"),
      ": key 'robot': robot config '" + (dir.path() / "missing.yaml").string() + "' not found");
}

TEST(ScenarioErrors, NoValidPlacementIsAnError) {
  testing::TempDir dir;
  const std::string robot = std::string(PLACECOVER_SOURCE_DIR) + "/robots/humanoid/robot.yaml";
  const auto f =
      dir.write("s.yaml", "robot: " + robot +
                              "\nenvironment: [{name: wall, box: {size: [4, 0.1, 4]}}]\n"
                              "targets: [{rectangle: {size: [1, 1]}, xyz: [0, 0, 2.1]}]\n"
                              "placements: {poses: [[0, 0, 0]]}\n");
  try {
    io::prepareScenario(io::loadScenario(f), 1);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              f.string() +
                  ": none of the 1 placements is valid with the robot in its transport "
                  "configuration (collision or instability)");
  }
}

const std::string kHumanoid = std::string(PLACECOVER_SOURCE_DIR) + "/robots/humanoid/robot.yaml";

void useTestCache() {
  const auto dir = std::filesystem::temp_directory_path() / "placecover-test-cache";
  ::setenv("PLACECOVER_CACHE_DIR", dir.c_str(), 0);
}

TEST(ScenarioTargets, MeshAndBoxTargetsAreObstaclesRectanglesAreNot) {
  testing::TempDir dir;
  const std::string head = "robot: " + kHumanoid + "\nplacements: {poses: [[0, -0.75, 0]]}\n" +
                           "environment: [{name: table, box: {size: [1, 1, 0.8]}}]\n";
  const auto load = [&](const std::string& name, const std::string& targets) {
    return io::loadScenario(dir.write(name, head + "targets:\n" + targets));
  };
  const io::Scenario s = load("a.yaml",
                              "  - {name: hood, box: {size: [1, 1, 0.1]}, xyz: [0, 0, 1]}\n"
                              "  - {name: open, box: {size: [1, 1, 0.1]}, obstacle: false}\n"
                              "  - {name: top, rectangle: {size: [1, 1]}, xyz: [0, 0, 0.401]}\n"
                              "  - {name: glass, rectangle: {size: [1, 1]}, obstacle: true}\n"
                              "  - {name: part, part: table}\n");
  ASSERT_EQ(s.environment.size(), 3U);
  EXPECT_EQ(s.environment[0].name, "table");
  EXPECT_EQ(s.environment[1].name, "hood");
  EXPECT_EQ(s.environment[2].name, "glass");
  EXPECT_NEAR(s.environment[1].mesh.area(), s.targets[0].mesh.area(), 1e-12);
  const std::vector<bool> solid = {true, false, false, true, true};
  for (std::size_t i = 0; i < solid.size(); ++i) EXPECT_EQ(s.targets[i].obstacle, solid[i]) << i;

  const auto f = dir.write("b.yaml", head + "targets: [{part: table, obstacle: false}]\n");
  try {
    io::loadScenario(f);
    ADD_FAILURE() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), f.string() +
                                         ": key 'targets[0].obstacle': does not apply to a "
                                         "'part' target (the environment item is solid)");
  }
}

TEST(ScenarioTargets, ASolidTargetBlocksTheRobot) {
  // A box target through the robot at its only placement: no valid placement any more.
  testing::TempDir dir;
  useTestCache();
  const std::string text = "robot: " + kHumanoid +
                           "\nplacements: {poses: [[0, 0, 0]]}\n"
                           "targets: [{name: hood, box: {size: [2, 2, 0.1]}, xyz: [0, 0, 1]}]\n"
                           "reachability: {resolution: 0.2, samples: 2000}\n";
  const auto f = dir.write("s.yaml", text);
  EXPECT_THROW(io::prepareScenario(io::loadScenario(f), 1), ParseError);
  const auto open = dir.write("open.yaml", text.substr(0, text.find("xyz")) +
                                               "obstacle: false, xyz: [0, 0, 1]}]\n"
                                               "reachability: {resolution: 0.2, samples: 2000}\n");
  EXPECT_EQ(io::prepareScenario(io::loadScenario(open), 1).G.size(), 1U);
}

TEST(ScenarioWarnings, AnglesThatLookLikeDegrees) {
  testing::TempDir dir;
  const auto f = dir.write("s.yaml", "robot: " + kHumanoid +
                                         "\nplacements: {poses: [[0, -0.75, 90]], grid: [{min: "
                                         "[0, 0], max: [0, 0], yaw_offset: 45}]}\n"
                                         "targets: [{rectangle: {size: [1, 1]}, rpy: [180, 0, "
                                         "0]}]\n");
  ::testing::internal::CaptureStderr();
  io::loadScenario(f);
  const std::string err = ::testing::internal::GetCapturedStderr();
  for (const std::string key : {"targets[0].rpy': angle 180", "placements.poses[0]': angle 90",
                                "placements.grid[0].yaw_offset': angle 45"}) {
    EXPECT_NE(err.find("[warning] " + f.string() + ": key '" + key +
                       " is above 2 pi in magnitude and looks like degrees (angles are in "
                       "radians)"),
              std::string::npos)
        << key << "\n"
        << err;
  }
}

TEST(ScenarioErrors, GivenMapMustMatchTheExplicitSettings) {
  testing::TempDir dir;
  useTestCache();
  const auto robot = io::loadRobotConfig(kHumanoid);
  const collision::CollisionModel collision(robot);
  reachability::BuildSettings bs;
  bs.resolution = 0.2;
  bs.samples = 3000;
  bs.num_directions = 16;
  bs.seed = 4;
  const auto map = dir.path() / "map.pcrm";
  reachability::saveMap(map, reachability::buildMap(collision, bs));
  const auto err = [&](const std::string& name, const std::string& robot_file,
                       const std::string& settings) -> std::pair<std::string, std::string> {
    const auto f = dir.write(name, "robot: " + robot_file +
                                       "\nplacements: {poses: [[0, -0.75, 0]]}\n"
                                       "targets: [{rectangle: {size: [0.4, 0.4]}, xyz: [0, 0, "
                                       "0.8]}]\nreachability: {path: map.pcrm" +
                                       settings + "}\n");
    try {
      io::prepareScenario(io::loadScenario(f), 1);
    } catch (const Error& e) {
      return {f.string(), e.what()};
    }
    return {f.string(), "(no error)"};
  };
  EXPECT_EQ(
      err("ok.yaml", kHumanoid, ", resolution: 0.2, directions: 16, samples: 3000, seed: 4").second,
      "(no error)");
  EXPECT_EQ(err("implicit.yaml", kHumanoid, "").second, "(no error)");
  for (const auto& [setting, built, wanted] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"resolution", "0.2", "0.1"},
           {"directions", "16", "48"},
           {"samples", "3000", "1000000"},
           {"seed", "4", "0"}}) {
    const auto [file, what] = err(setting + ".yaml", kHumanoid, ", " + setting + ": " + wanted);
    EXPECT_EQ(what, map.string() + ": reachability map was built with " + setting + " " + built +
                        ", but " + file + " sets reachability." + setting + ": " + wanted +
                        " (rebuild the map or drop the key)");
  }
  // The same robot with a conservative ACM checks more pairs: the map does not fit.
  const std::string urdf = std::string(PLACECOVER_SOURCE_DIR) + "/robots/humanoid/humanoid.urdf";
  std::ifstream in(kHumanoid);
  std::stringstream text;
  text << in.rdbuf();
  std::string cfg = text.str();
  cfg.replace(cfg.find("urdf: humanoid.urdf"), 19, "urdf: " + urdf);
  const auto conservative = dir.write("robot.yaml", cfg + "acm: conservative\n");
  EXPECT_EQ(err("acm.yaml", conservative.string(), "").second,
            map.string() +
                ": reachability map was built for robot 'humanoid' with other allowed "
                "self-collision pairs (robot config 'acm') or by another map version: rebuild it");
}

}  // namespace
}  // namespace placecover
