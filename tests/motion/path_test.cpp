#include "placecover/motion/path.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "motion_scenes.hpp"
#include "placecover/core/error.hpp"

namespace placecover::motion {
namespace {

const Eigen::Isometry3d kIdentity = Eigen::Isometry3d::Identity();

TEST(Path, SegmentStepsBoundsTheLargestJointChange) {
  const Eigen::VectorXd a = Eigen::Vector3d(0.0, 0.0, 0.0);
  EXPECT_EQ(segmentSteps(a, a, 0.1), 1);
  EXPECT_EQ(segmentSteps(a, Eigen::Vector3d(0.05, 0.0, 0.0), 0.1), 1);
  EXPECT_EQ(segmentSteps(a, Eigen::Vector3d(0.3, -0.1, 0.0), 0.1), 3);
  EXPECT_EQ(segmentSteps(a, Eigen::Vector3d(0.0, 0.0, -0.31), 0.1), 4);
  EXPECT_THROW(segmentSteps(a, a, 0.0), InvalidArgument);
  EXPECT_THROW(segmentSteps(a, Eigen::Vector2d(0, 0), 0.1), InvalidArgument);
}

TEST(Path, ValidatePathFindsTheObstacleBetweenValidWaypoints) {
  auto validator = motion_testing::blockScene();
  constraints::ValidatorData data(*validator);
  const JointPath through = {motion_testing::blockStart(), motion_testing::blockGoal()};
  EXPECT_FALSE(validatePath(*validator, data, through, kIdentity, 0.02));
  const long bad = firstInvalidSample(*validator, data, through, kIdentity, 0.02);
  // 2.4 rad at 0.02 rad: 120 sub-steps; the block is hit a little before the middle (q1 ~ -0.13).
  EXPECT_GT(bad, 45);
  EXPECT_LT(bad, 60);
  const JointPath around = {motion_testing::blockStart(), Eigen::Vector3d(-1.2, 2.0, 1.0),
                            Eigen::Vector3d(1.2, 2.0, 1.0), motion_testing::blockGoal()};
  EXPECT_TRUE(validatePath(*validator, data, around, kIdentity, 0.02));
  EXPECT_EQ(firstInvalidSample(*validator, data, around, kIdentity, 0.02), -1);
  EXPECT_TRUE(validatePath(*validator, data, {}, kIdentity, 0.02));
  EXPECT_THROW(validatePath(*validator, data, through, kIdentity, 0.0), InvalidArgument);
  EXPECT_THROW(validatePath(*validator, data, {Eigen::Vector2d(0, 0)}, kIdentity, 0.1),
               InvalidArgument);
}

TEST(Path, ValidatePathKeepsTheClearanceBetweenWaypoints) {
  // The extended arm's last link ends at x = 1.79 (corners at radius 1.79025); a post's face at
  // x = 1.797: sweeping j1 from -0.5 to 0.5 passes it ~6.8 mm away, the waypoints far from it.
  auto robot = motion_testing::planarArm();
  auto cm = std::make_shared<const collision::CollisionModel>(
      robot,
      std::vector<collision::EnvironmentMesh>{
          motion_testing::boxObstacle("post", {0.1, 0.1, 0.3}, {1.847, 0, 0})},
      motion_testing::testCollisionSettings());
  const JointPath sweep = {Eigen::Vector3d(-0.5, 0.0, 0.0), Eigen::Vector3d(0.5, 0.0, 0.0)};
  for (const double clearance : {0.0, 0.005, 0.01}) {
    constraints::ValidatorSettings s;
    s.environment_clearance = clearance;
    const constraints::StateValidator v(robot, cm, s);
    constraints::ValidatorData data(v);
    EXPECT_TRUE(v.isValid(data, sweep[0], kIdentity));
    EXPECT_TRUE(v.isValid(data, sweep[1], kIdentity));
    EXPECT_EQ(validatePath(v, data, sweep, kIdentity, 0.01), clearance < 0.0068)
        << "clearance " << clearance;
    if (clearance > 0.0068) {
      const long bad = firstInvalidSample(v, data, sweep, kIdentity, 0.01);
      EXPECT_GT(bad, 0);
      EXPECT_LT(bad, 50);  // before the middle (q1 = 0, sample 50) of the 100 sub-steps
    }
  }
}

TEST(Path, ToolPathLengthOfARotationIsTheArc) {
  auto robot = motion_testing::planarArm();
  robot::RobotData data(*robot);
  // The extended arm (reach 1.8 m) swept 2 rad about j1: arc 3.6 m, chords at 0.01 rad.
  const JointPath sweep = {Eigen::Vector3d(-1.0, 0.0, 0.0), Eigen::Vector3d(1.0, 0.0, 0.0)};
  const double n = 200.0;
  const double chords = n * 2.0 * 1.8 * std::sin(1.0 / n);
  EXPECT_NEAR(toolPathLength(*robot, data, sweep, 0.01), chords, 1e-9);
  EXPECT_NEAR(toolPathLength(*robot, data, sweep, 0.01), 3.6, 1e-4);
  // A motion of the first joint back and forth counts twice.
  const JointPath back = {sweep[0], sweep[1], sweep[0]};
  EXPECT_NEAR(toolPathLength(*robot, data, back, 0.01), 2.0 * chords, 1e-9);
  EXPECT_EQ(toolPathLength(*robot, data, {sweep[0]}, 0.01), 0.0);
  EXPECT_NEAR(jointPathLength(back), 4.0, 1e-12);
}

}  // namespace
}  // namespace placecover::motion
