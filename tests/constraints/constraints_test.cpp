#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "../collision/collision_fixtures.hpp"
#include "placecover/constraints/stability.hpp"
#include "placecover/constraints/state_validator.hpp"
#include "placecover/core/error.hpp"
#include "placecover/robot/kinematics.hpp"

namespace placecover::constraints {
namespace {

using testing::columnArm;

Eigen::VectorXd q2(double a, double b) {
  Eigen::VectorXd q(2);
  q << a, b;
  return q;
}

collision::CollisionSettings noSampling() {
  collision::CollisionSettings s;
  s.acm_samples = 0;
  s.use_cache = false;
  return s;
}

Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

/// Column arm with a 0.1 m cube obstacle at @p p_W.
struct Fixture {
  explicit Fixture(robot::RobotDescription d = columnArm(),
                   const Eigen::Vector3d& p_W = Eigen::Vector3d(0.9, 0.0, 1.0))
      : robot(std::make_shared<const robot::RobotModel>(std::move(d))) {
    collision::EnvironmentMesh cube{"cube", geometry::makeBox({0.1, 0.1, 0.1})};
    cube.mesh.transform(translation(p_W.x(), p_W.y(), p_W.z()));
    coll = std::make_shared<const collision::CollisionModel>(
        robot, std::vector<collision::EnvironmentMesh>{cube}, noSampling());
  }
  std::shared_ptr<const robot::RobotModel> robot;
  std::shared_ptr<const collision::CollisionModel> coll;
};

const double kPi = 3.14159265358979323846;
const Eigen::Isometry3d kI = Eigen::Isometry3d::Identity();

TEST(Stability, SignedDistanceToASquareInEitherWinding) {
  const std::vector<Eigen::Vector2d> ccw = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  const std::vector<Eigen::Vector2d> cw(ccw.rbegin(), ccw.rend());
  for (const auto& poly : {ccw, cw}) {
    EXPECT_NEAR(signedDistanceToPolygon(poly, {0, 0}), 1.0, 1e-12);
    EXPECT_NEAR(signedDistanceToPolygon(poly, {0.5, 0.2}), 0.5, 1e-12);
    EXPECT_NEAR(signedDistanceToPolygon(poly, {1.5, 0}), -0.5, 1e-12);
    EXPECT_NEAR(signedDistanceToPolygon(poly, {2, 2}), -std::sqrt(2.0), 1e-12);  // corner
    EXPECT_NEAR(signedDistanceToPolygon(poly, {1, 0}), 0.0, 1e-12);
  }
  EXPECT_TRUE(std::isinf(signedDistanceToPolygon({}, {0, 0})));
  EXPECT_NEAR(signedDistanceToPolygon({{1, 0}}, {0, 0}), -1.0, 1e-12);
  EXPECT_NEAR(signedDistanceToPolygon({{-1, 1}, {1, 1}}, {0, 0}), -1.0, 1e-12);
}

TEST(Stability, StretchedArmTipsTheRobotUprightArmDoesNot) {
  const Fixture f;
  ValidatorSettings s;
  s.check_self = s.check_environment = false;
  const StateValidator v(f.robot, f.coll, s);
  ValidatorData data(v);
  // Horizontal: COM x = (0.3 + 0.9) / 3 = 0.4, outside the 0.3 m half-width square.
  EXPECT_EQ(v.check(data, q2(0, 0), kI), Validity::kUnstable);
  const Eigen::Vector3d com = robot::centerOfMass(*f.robot, data.robot);
  EXPECT_NEAR(com.x(), 0.4, 1e-9);
  EXPECT_NEAR(stabilityMargin(*f.robot, com), -0.1, 1e-9);
  EXPECT_FALSE(isStable(*f.robot, com));
  // Up: COM on the column axis, margin 0.3.
  EXPECT_EQ(v.check(data, q2(-kPi / 2, 0), kI), Validity::kValid);
  EXPECT_NEAR(stabilityMargin(*f.robot, robot::centerOfMass(*f.robot, data.robot)), 0.3, 1e-9);
  // A heavier base keeps the stretched arm stable (COM x = 1.2 / 12 = 0.1).
  const Fixture heavy(columnArm(10.0));
  const StateValidator vh(heavy.robot, heavy.coll, s);
  ValidatorData dh(vh);
  EXPECT_EQ(vh.check(dh, q2(0, 0), kI), Validity::kValid);
  // Stability off: accepted.
  s.check_stability = false;
  const StateValidator off(f.robot, f.coll, s);
  EXPECT_TRUE(off.isValid(data, q2(0, 0), kI));
}

TEST(Stability, MarginShrinksThePolygon) {
  // Heavy base: horizontal arm COM x = 0.1, margin 0.2 to the polygon edge at x = 0.3.
  ValidatorSettings s;
  s.check_self = s.check_environment = false;
  for (const auto& [margin, expected] :
       {std::pair{0.0, Validity::kValid}, std::pair{0.19, Validity::kValid},
        std::pair{0.21, Validity::kUnstable}}) {
    robot::RobotDescription d = columnArm(10.0);
    d.stability_margin = margin;
    const Fixture f(d);
    const StateValidator v(f.robot, f.coll, s);
    ValidatorData data(v);
    EXPECT_EQ(v.check(data, q2(0, 0), kI), expected) << "margin " << margin;
  }
  // No support polygon: never unstable.
  robot::RobotDescription d = columnArm();
  d.support_polygon.clear();
  const Fixture f(d);
  const StateValidator v(f.robot, f.coll, s);
  ValidatorData data(v);
  EXPECT_EQ(v.check(data, q2(0, 0), kI), Validity::kValid);
  EXPECT_TRUE(isStable(*f.robot, Eigen::Vector3d(100, 0, 0)));
}

TEST(Validator, JointLimitsOfPlanningAndCoupledJoints) {
  const Fixture f(columnArm(10.0, /*couple_flap=*/true));
  ValidatorSettings s;
  s.check_environment = false;
  const StateValidator v(f.robot, f.coll, s);
  ValidatorData data(v);
  EXPECT_EQ(v.check(data, q2(-kPi / 2, 0.0), kI), Validity::kValid);
  EXPECT_EQ(v.check(data, q2(2.5, 0.0), kI), Validity::kJointLimits);       // j1 in [-2, 2]
  EXPECT_EQ(v.check(data, q2(-kPi / 2, 0.45), kI), Validity::kValid);       // j3 = 0.9
  EXPECT_EQ(v.check(data, q2(-kPi / 2, 0.6), kI), Validity::kJointLimits);  // j3 = 1.2 > 1
  Eigen::VectorXd scratch;
  EXPECT_FALSE(v.withinLimits(q2(-kPi / 2, -0.6), scratch));
  s.check_joint_limits = false;
  const StateValidator loose(f.robot, f.coll, s);
  EXPECT_EQ(loose.check(data, q2(-kPi / 2, 0.6), kI), Validity::kValid);
  EXPECT_THROW(v.check(data, Eigen::VectorXd::Zero(3), kI), InvalidArgument);
}

TEST(Validator, OrientationCone) {
  const Fixture f(columnArm(10.0));
  ValidatorSettings s;
  s.orientation.enabled = true;
  s.orientation.direction_B = Eigen::Vector3d(0, 0, 2);  // tool axis (+x of the tip) up
  s.orientation.tolerance = 0.2;
  const StateValidator v(f.robot, f.coll, s);
  ValidatorData data(v);
  EXPECT_EQ(v.check(data, q2(-kPi / 2, 0), kI), Validity::kValid);
  EXPECT_EQ(v.check(data, q2(-kPi / 2 + 0.15, 0), kI), Validity::kValid);
  EXPECT_EQ(v.check(data, q2(-kPi / 2 + 0.1, 0.15), kI), Validity::kOrientation);  // 0.25 rad
  EXPECT_EQ(v.check(data, q2(0, 0), kI), Validity::kOrientation);
  s.orientation.direction_B = Eigen::Vector3d::Zero();
  EXPECT_THROW(StateValidator(f.robot, f.coll, s), InvalidArgument);
}

TEST(Validator, SelfAndEnvironmentCollision) {
  const Fixture f(columnArm(10.0));  // cube at (0.9, 0, 1): on the horizontal arm
  const StateValidator v(f.robot, f.coll);
  ValidatorData data(v);
  collision::CollisionReport report;
  EXPECT_EQ(v.check(data, q2(0, 0), kI, &report), Validity::kEnvironmentCollision);
  EXPECT_EQ(report.first, "l2");
  EXPECT_EQ(report.second, "cube");
  // The base pose moves the robot away from the cube.
  EXPECT_EQ(v.check(data, q2(0, 0), translation(0, 1, 0)), Validity::kValid);
  EXPECT_EQ(v.check(data, q2(0, 2.6), translation(0, 1, 0), &report), Validity::kSelfCollision);
  EXPECT_EQ(report.first, "base");
  EXPECT_EQ(report.second, "l2");
  EXPECT_STREQ(toString(Validity::kSelfCollision), "self collision");
  EXPECT_STREQ(toString(Validity::kEnvironmentCollision), "environment collision");

  ValidatorSettings no_coll;
  no_coll.check_self = no_coll.check_environment = false;
  const StateValidator v2(f.robot, f.coll, no_coll);
  EXPECT_EQ(v2.check(data, q2(0, 2.6), kI), Validity::kValid);
  // Without a collision model only collision-free settings are accepted.
  const StateValidator v3(f.robot, nullptr, no_coll);
  ValidatorData d3(v3);
  EXPECT_EQ(v3.check(d3, q2(0, 2.6), kI), Validity::kValid);
  EXPECT_THROW(StateValidator(f.robot, nullptr), InvalidArgument);
  EXPECT_THROW(StateValidator(nullptr, f.coll), InvalidArgument);
}

TEST(Validator, ClearanceKeepsLinksAwayFromTheEnvironment) {
  // The stretched arm (l2 ends at x = 1.2) stops 5 mm short of the cube's face (x = 1.205).
  const Fixture f(columnArm(10.0), Eigen::Vector3d(1.255, 0.0, 1.0));
  ValidatorSettings s;
  for (const double clearance : {0.0, 0.004}) {
    s.environment_clearance = clearance;
    const StateValidator v(f.robot, f.coll, s);
    ValidatorData data(v);
    EXPECT_EQ(v.check(data, q2(0, 0), kI), Validity::kValid) << "clearance " << clearance;
  }
  s.environment_clearance = 0.01;
  const StateValidator v(f.robot, f.coll, s);
  ValidatorData data(v);
  collision::CollisionReport report;
  EXPECT_EQ(v.check(data, q2(0, 0), kI, &report), Validity::kClearance);
  EXPECT_EQ(report.first, "l2");
  EXPECT_EQ(report.second, "cube");
  EXPECT_NEAR(report.distance, 0.005, 1e-6);
  EXPECT_STREQ(toString(Validity::kClearance), "clearance");
  // Contact is still reported as a collision, and far enough away the arm is valid again.
  EXPECT_EQ(v.check(data, q2(0, 0), translation(0.05, 0, 0)), Validity::kEnvironmentCollision);
  EXPECT_EQ(v.check(data, q2(0, 0), translation(-0.006, 0, 0)), Validity::kValid);
  // Without environment checks the clearance is not checked either.
  s.check_environment = false;
  const StateValidator v_off(f.robot, f.coll, s);
  EXPECT_EQ(v_off.check(data, q2(0, 0), kI), Validity::kValid);
  for (const double bad : {-0.01, std::nan(""), std::numeric_limits<double>::infinity()}) {
    s.environment_clearance = bad;
    EXPECT_THROW(StateValidator(f.robot, f.coll, s), InvalidArgument);
  }
}

TEST(Validator, ChecksCheapestFirst) {
  const Fixture f;  // light base: the stretched arm is unstable and hits the cube
  const StateValidator v(f.robot, f.coll);
  ValidatorData data(v);
  EXPECT_EQ(v.check(data, q2(0, 0), kI), Validity::kUnstable);
  EXPECT_EQ(v.check(data, q2(0, 3.0), kI), Validity::kJointLimits);  // also folded
}

TEST(Validator, PandaReadyIsValidFoldedIsNot) {
  PLACECOVER_REQUIRE_MODELS();
  auto panda = testing::loadPanda();
  auto coll = std::make_shared<const collision::CollisionModel>(
      panda, std::vector<collision::EnvironmentMesh>{}, noSampling());
  const StateValidator v(panda, coll);
  ValidatorData data(v);
  EXPECT_EQ(v.check(data, testing::pandaReady(), kI), Validity::kValid);
  Eigen::VectorXd folded(7);
  folded << 0, 0.5, 0, -3.0, 0, 2.5, 0;
  EXPECT_EQ(v.check(data, folded, kI), Validity::kSelfCollision);
}

}  // namespace
}  // namespace placecover::constraints
