// End to end on the small bundled scenario, with an independent re-check of the solution.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstdlib>

#include "../support/temp_dir.hpp"
#include "placecover/core/error.hpp"
#include "placecover/io/scenario_run.hpp"
#include "placecover/io/solution_json.hpp"
#include "placecover/motion/path.hpp"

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
  io::applyMode(scenario, mode);
  PlanRun r{io::prepareScenario(std::move(scenario), seed), {}};
  r.solution = io::runPlanner(r.prepared, io::paperPlanners(r.prepared.scenario));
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
  const auto& model = p.validator->robot();
  constraints::ValidatorData vd(*p.validator);
  robot::RobotData rd(model);
  const double delta = p.scenario.task.coverage_radius;
  std::vector<char> covered(p.targets->size(), 0);
  for (const auto& part : r.solution.partials) {
    const auto& traj = part.plan.trajectory;
    ASSERT_GE(traj.size(), 2U);
    EXPECT_TRUE(traj.front().isApprox(model.transport(), 1e-12));
    EXPECT_TRUE(traj.back().isApprox(model.transport(), 1e-12));
    EXPECT_TRUE(motion::validatePath(*p.validator, vd, traj, part.X_WB, 0.01));
    // The reported path length is the tool path along the trajectory.
    EXPECT_NEAR(motion::toolPathLength(model, rd, traj, 0.02), part.plan.path_length_m,
                0.02 * part.plan.path_length_m + 1e-6);
    for (const auto& g : part.plan.guards) {
      robot::toolForwardKinematics(model, rd, g.q);
      const Eigen::Vector3d focus =
          coverage::toolFocus(model, rd, part.X_WB, p.scenario.task.standoff);
      EXPECT_LT((focus - g.p_W).norm(), 1e-9);
      for (int t : g.covered) {
        EXPECT_LT((p.targets->p_W[static_cast<std::size_t>(t)] - focus).norm(), delta);
        covered[static_cast<std::size_t>(t)] = 1;
      }
      // Every guard is visited by the trajectory.
      bool visited = false;
      for (const auto& q : traj) visited = visited || q.isApprox(g.q, 1e-12);
      EXPECT_TRUE(visited);
    }
  }
  std::size_t n = 0;
  for (char c : covered) n += c ? 1 : 0;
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
            ": key 'task.coverage_radius': must be > 0, got -1.000000");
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

}  // namespace
}  // namespace placecover
