// RandomGuardSampler on the humanoid beside a conveyor belt: the branch alignment of the guards
// (RandomGuardSettings::align_distance, mode best's algorithm.guard_align).
#include "placecover/coverage/guard_sampler.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "../support/belt_context.hpp"
#include "placecover/collision/collision.hpp"
#include "placecover/geometry/mesh.hpp"
#include "placecover/io/robot_config.hpp"
#include "placecover/robot/joint_space.hpp"
#include "placecover/robot/kinematics.hpp"

namespace placecover::coverage {
namespace {

// The conveyor scenario's belt A (4 x 0.6 x 0.8 m), 1 cm clearance, the robot 0.8 m south of the
// belt's axis facing it; targets on a 0.8 x 0.6 m patch of the belt top in front of it.
struct BeltScene {
  BeltScene() : ctx(testing::beltContext(robot, 7)) {
    std::vector<Eigen::Vector3d> p, n;
    for (double x = -0.4; x <= 0.4 + 1e-9; x += 0.05) {
      for (double y = -0.3; y <= 0.3 + 1e-9; y += 0.05) {
        p.emplace_back(x, y, 0.801);
        n.emplace_back(0.0, 0.0, 1.0);
      }
    }
    targets = std::make_unique<TargetPoints>(p, n);
    ctx.targets = targets.get();
    for (std::size_t t = 0; t < p.size(); ++t) all.push_back(static_cast<int>(t));
  }
  std::vector<Guard> select(double align) const {
    RandomGuardSettings s;
    s.align_distance = align;
    return RandomGuardSampler(s).select(ctx, all);
  }
  Eigen::Vector3d axis(const Eigen::VectorXd& q) const {
    robot::RobotData d(*robot);
    robot::toolForwardKinematics(*robot, d, q);
    return d.X_BT.linear() * robot->tool().axis_T;
  }
  std::shared_ptr<const robot::RobotModel> robot;
  std::unique_ptr<TargetPoints> targets;
  PlacementContext ctx;
  std::vector<int> all;
};

TEST(GuardAlignment, KeepsEveryGuardsPointsAndToolAxisWithValidConfigurationsNearerItsSeeds) {
  const BeltScene scene;
  const std::vector<Guard> plain = scene.select(0.0);
  const std::vector<Guard> aligned = scene.select(1.0);
  ASSERT_FALSE(plain.empty());
  // Alignment runs after the selection: the same guards in the same order, some re-solved.
  ASSERT_EQ(aligned.size(), plain.size());
  const robot::JointSpace space(*scene.robot, false);
  constraints::ValidatorData data(*scene.ctx.validator);
  int moved = 0;
  for (std::size_t k = 0; k < plain.size(); ++k) {
    const Guard& a = aligned[k];
    const Guard& b = plain[k];
    EXPECT_TRUE(
        std::includes(a.covered.begin(), a.covered.end(), b.covered.begin(), b.covered.end()))
        << "guard " << k;
    if (a.q == b.q) continue;
    ++moved;
    EXPECT_TRUE(scene.ctx.validator->isValid(data, a.q, scene.ctx.X_WB)) << "guard " << k;
    EXPECT_LT(std::acos(std::clamp(scene.axis(a.q).dot(scene.axis(b.q)), -1.0, 1.0)), 2e-3);
    EXPECT_LT((a.p_W - b.p_W).norm(), 1e-3) << "guard " << k;
    EXPECT_GT(space.distance(a.q, b.q), 0.0);
  }
  EXPECT_GE(moved, 1);  // this scene has a guard in another branch (seed 1, stream 7)
  // Deterministic: the same guards again.
  const std::vector<Guard> again = scene.select(1.0);
  ASSERT_EQ(again.size(), aligned.size());
  for (std::size_t k = 0; k < again.size(); ++k) EXPECT_EQ(again[k].q, aligned[k].q);
  RecordProperty("moved", moved);
}

}  // namespace
}  // namespace placecover::coverage
