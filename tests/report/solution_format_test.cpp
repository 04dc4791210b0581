// What docs/solution-format.md says a consumer can recompute from solution.json: the tool path
// length of each partial solution, its trajectory ends and its guards' tool focus points.
#include <gtest/gtest.h>

#include <cmath>

#include "placecover/coverage/coverage_types.hpp"
#include "placecover/io/scenario.hpp"
#include "placecover/motion/path.hpp"
#include "placecover/robot/kinematics.hpp"
#include "report_test_util.hpp"

namespace placecover {
namespace {

using nlohmann::json;

Eigen::VectorXd vec(const json& a) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(a.size()));
  for (std::size_t i = 0; i < a.size(); ++i) v[static_cast<Eigen::Index>(i)] = a[i].get<double>();
  return v;
}

Eigen::Isometry3d basePose(const json& p) {
  const auto& q = p["quaternion_wxyz"];
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(),
                                  q[3].get<double>())
                   .toRotationMatrix();
  X.translation() =
      Eigen::Vector3d(p["x"].get<double>(), p["y"].get<double>(), p["z"].get<double>());
  return X;
}

class SolutionFormat : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = new io::Scenario(io::loadScenario(testing::smallScenario()));
  }
  static void TearDownTestSuite() { delete scenario_; }
  static const json& doc() { return testing::smallSolution(); }
  static const robot::RobotModel& model() { return *scenario_->robot; }
  static io::Scenario* scenario_;
};
io::Scenario* SolutionFormat::scenario_ = nullptr;

// path_length_m: the tool origin (not the focus) swept along the waypoints joined linearly in
// joint space, sampled so no planning joint moves more than config.algorithm.edge_check_step.
TEST_F(SolutionFormat, PathLengthIsTheToolOriginCurveAtTheEdgeCheckStep) {
  const double step = doc()["config"]["algorithm"]["edge_check_step"].get<double>();
  robot::RobotData data(model());
  double total = 0.0;
  ASSERT_FALSE(doc()["partial_solutions"].empty());
  for (const auto& part : doc()["partial_solutions"]) {
    motion::JointPath path;
    for (const auto& w : part["trajectory"]["waypoints"]) path.push_back(vec(w));
    const double expected = part["path_length_m"].get<double>();
    EXPECT_NEAR(motion::toolPathLength(model(), data, path, step), expected,
                1e-9 * expected + 1e-12);
    // Waypoints alone (no dense samples) give a shorter chord length.
    double chords = 0.0;
    for (std::size_t i = 1; i < path.size(); ++i) {
      robot::toolForwardKinematics(model(), data, path[i - 1]);
      const Eigen::Vector3d a = data.X_BT.translation();
      robot::toolForwardKinematics(model(), data, path[i]);
      chords += (data.X_BT.translation() - a).norm();
    }
    EXPECT_LE(chords, expected + 1e-12);
    total += expected;
  }
  EXPECT_NEAR(doc()["metrics"]["path_length_m"].get<double>(), total, 1e-9 * total);
}

TEST_F(SolutionFormat, TrajectoriesStartAndEndInTransportAndGuardsAreToolFocusPoints) {
  const Eigen::VectorXd transport = vec(doc()["transport"]);
  const double standoff = doc()["config"]["task"]["standoff"].get<double>();
  const double radius = doc()["config"]["task"]["coverage_radius"].get<double>();
  robot::RobotData data(model());
  for (const auto& part : doc()["partial_solutions"]) {
    const auto& t = part["trajectory"];
    ASSERT_GE(t["waypoints"].size(), 2U);
    EXPECT_EQ(t["joint_names"], doc()["joint_names"]);
    EXPECT_TRUE(vec(t["waypoints"].front()).isApprox(transport));
    EXPECT_TRUE(vec(t["waypoints"].back()).isApprox(transport));
    ASSERT_EQ(t["waypoint_guard"].size(), t["waypoints"].size());
    const Eigen::Isometry3d X_WB = basePose(part["base_pose"]);
    EXPECT_NEAR(part["base_pose"]["yaw"].get<double>(),
                std::atan2(X_WB.linear()(1, 0), X_WB.linear()(0, 0)), 1e-12);
    std::size_t seen = 0;
    for (std::size_t i = 0; i < t["waypoints"].size(); ++i) {
      const int g = t["waypoint_guard"][i].get<int>();
      if (g < 0) continue;
      EXPECT_EQ(g, static_cast<int>(seen++));  // guards are listed in tour order
      const auto& guard = part["guards"][static_cast<std::size_t>(g)];
      EXPECT_TRUE(vec(t["waypoints"][i]).isApprox(vec(guard["joints"])));
      robot::toolForwardKinematics(model(), data, vec(guard["joints"]));
      const Eigen::Vector3d focus = coverage::toolFocus(model(), data, X_WB, standoff);
      EXPECT_LT((focus - vec(guard["end_effector"])).norm(), 1e-9);
      for (const auto& id : guard["covered"]) {
        const auto& p = doc()["target_points"][id.get<std::size_t>()]["p"];
        EXPECT_LE((vec(p) - focus).norm(), radius + 1e-9);
      }
    }
    EXPECT_EQ(seen, part["guards"].size());
    const auto n = part["selected_guards"].get<int>() - part["guards_pruned"].get<int>() + 1;
    EXPECT_EQ(part["edges_all_pairs"].get<int>(), n * (n - 1) / 2);
  }
}

}  // namespace
}  // namespace placecover
