#include "placecover/robot/kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "../support/test_robots.hpp"
#include "placecover/core/rng.hpp"
#include "placecover/robot/ik.hpp"

namespace placecover::robot {
namespace {

using testing::planar2R;
using testing::spatialArm;

Eigen::Matrix<double, 6, 1> poseDelta(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  Eigen::Matrix<double, 6, 1> d;
  d.head<3>() = b.translation() - a.translation();
  const Eigen::AngleAxisd aa(b.linear() * a.linear().transpose());
  d.tail<3>() = aa.axis() * aa.angle();
  return d;
}

TEST(Kinematics, Planar2RForwardKinematicsMatchesClosedForm) {
  const RobotModel model(planar2R(1.0, 0.5));
  RobotData data(model);
  Eigen::VectorXd q(2);
  q << 0.3, -0.7;
  forwardKinematics(model, data, q);
  EXPECT_NEAR(data.X_BT.translation().x(), std::cos(0.3) + 0.5 * std::cos(-0.4), 1e-12);
  EXPECT_NEAR(data.X_BT.translation().y(), std::sin(0.3) + 0.5 * std::sin(-0.4), 1e-12);
  toolForwardKinematics(model, data, q);
  EXPECT_NEAR(data.X_BT.translation().x(), std::cos(0.3) + 0.5 * std::cos(-0.4), 1e-12);
}

TEST(Kinematics, JacobianMatchesFiniteDifferencesWithCouplingsAndMimic) {
  const RobotModel model(spatialArm());
  RobotData data(model);
  RobotData probe(model);
  Rng rng(7);
  Eigen::VectorXd q(model.numPlanning());
  for (int trial = 0; trial < 50; ++trial) {
    randomConfiguration(model, rng, q);
    q = q.cwiseMax((model.lowerLimits().array() + 1e-4).matrix())
            .cwiseMin((model.upperLimits().array() - 1e-4).matrix());
    toolJacobian(model, data, q);
    const double h = 1e-6;
    for (int i = 0; i < model.numPlanning(); ++i) {
      Eigen::VectorXd qp = q;
      Eigen::VectorXd qm = q;
      qp[i] += h;
      qm[i] -= h;
      toolForwardKinematics(model, probe, qp);
      const Eigen::Isometry3d Xp = probe.X_BT;
      toolForwardKinematics(model, probe, qm);
      const Eigen::Matrix<double, 6, 1> fd = poseDelta(probe.X_BT, Xp) / (2 * h);
      EXPECT_LT((fd - data.J.col(i)).norm(), 1e-6) << "trial " << trial << " column " << i;
    }
  }
}

TEST(Kinematics, ToolFkEqualsAllLinkFk) {
  const RobotModel model(spatialArm());
  RobotData a(model);
  RobotData b(model);
  Rng rng(3);
  Eigen::VectorXd q;
  for (int i = 0; i < 20; ++i) {
    randomConfiguration(model, rng, q);
    forwardKinematics(model, a, q);
    toolJacobian(model, b, q);
    EXPECT_TRUE(a.X_BT.isApprox(b.X_BT, 1e-12));
  }
}

TEST(Kinematics, CouplingAndMimicValuesFollowPlanningJoints) {
  const RobotModel model(spatialArm());
  RobotData data(model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.numPlanning());
  q[1] = 0.4;   // a2
  q[5] = -0.6;  // a6
  q[6] = 1.0;   // a8
  forwardKinematics(model, data, q);
  const int c7 = model.joints()[static_cast<std::size_t>(model.jointIndex("c7"))].dof;
  const int m9 = model.joints()[static_cast<std::size_t>(model.jointIndex("m9"))].dof;
  EXPECT_NEAR(data.q_full[c7], -0.4 + 0.5 * -0.6 + 0.2, 1e-12);
  EXPECT_NEAR(data.q_full[m9], -0.5 * 1.0 + 0.1, 1e-12);
}

TEST(Kinematics, Planar2RManipulabilityIsAnalytic) {
  const double l1 = 1.0;
  const double l2 = 0.5;
  const RobotModel model(planar2R(l1, l2));
  RobotData data(model);
  ManipulabilitySettings s;
  s.penalize_joint_limits = false;
  Rng rng(11);
  Eigen::VectorXd q;
  for (int i = 0; i < 100; ++i) {
    randomConfiguration(model, rng, q);
    toolJacobian(model, data, q);
    // Two joints, three translational rows: the measure is the product of the two singular
    // values, |l1 l2 sin q2|.
    EXPECT_NEAR(manipulability(model, data, q, s), std::abs(l1 * l2 * std::sin(q[1])), 1e-12);
  }
}

TEST(Kinematics, JointLimitPenaltyVanishesAtLimitsAndApproachesOneInside) {
  const RobotModel model(planar2R(1.0, 0.5, 1.0));
  Eigen::VectorXd q(2);
  q << 1.0, 0.0;
  EXPECT_NEAR(jointLimitPenalty(model, q, 50.0), 0.0, 1e-12);
  q << 0.0, 0.0;
  // prod = (1 * 1 / 4)^2 = 1/16 -> 1 - exp(-50/16)
  EXPECT_NEAR(jointLimitPenalty(model, q, 50.0), 1.0 - std::exp(-50.0 / 16.0), 1e-12);
}

// A continuous joint has no stops: with continuous_free (algorithm.continuous_joints: wrap) it is
// left out of the penalty at any angle; without, its one period [-pi, pi] counts as its limits
// (Simox, mode paper's maps).
TEST(Kinematics, JointLimitPenaltyLeavesContinuousJointsOutWhenTheyWrap) {
  RobotDescription d = planar2R(1.0, 0.5, 1.0);
  d.joints[0].type = JointType::kContinuous;
  const RobotModel model(d);
  const double pi = 3.141592653589793;
  Eigen::VectorXd q(2);
  q << pi, 0.0;
  EXPECT_NEAR(jointLimitPenalty(model, q, 50.0), 0.0, 1e-12);
  // prod = 1 * 1 / 4 (the revolute joint j2 alone) -> 1 - exp(-50/4), at any angle of j1.
  for (const double a : {pi, -pi, 0.0, 3.0, -2.9}) {
    q[0] = a;
    EXPECT_NEAR(jointLimitPenalty(model, q, 50.0, true), 1.0 - std::exp(-50.0 / 4.0), 1e-12);
  }
  q << 0.0, 0.0;
  // Bounded: j1 on [-pi, pi] contributes (pi * pi) / (2 pi)^2 = 1/4.
  EXPECT_NEAR(jointLimitPenalty(model, q, 50.0), 1.0 - std::exp(-50.0 / 16.0), 1e-12);
  RobotData data(model);
  toolJacobian(model, data, q);
  ManipulabilitySettings s;
  s.continuous_free = true;
  q << pi, 0.3;
  toolJacobian(model, data, q);
  EXPECT_GT(manipulability(model, data, q, s), 0.0);
  s.continuous_free = false;
  EXPECT_NEAR(manipulability(model, data, q, s), 0.0, 1e-12);
}

TEST(Kinematics, CenterOfMassIsMassWeighted) {
  auto d = planar2R(1.0, 0.5);
  d.links[0].inertial.mass = 2.0;  // at origin
  d.links[1].inertial.mass = 1.0;
  d.links[1].inertial.p_LC = Eigen::Vector3d(0.5, 0, 0);
  d.links[2].inertial.mass = 1.0;
  d.links[2].inertial.p_LC = Eigen::Vector3d(0.25, 0, 0);
  d.payload_mass = 1.0;
  d.payload_link = "tip";
  const RobotModel model(d);
  RobotData data(model);
  forwardKinematics(model, data, Eigen::VectorXd::Zero(2));
  // x: (2*0 + 1*0.5 + 1*1.25 + 1*1.5) / 5
  EXPECT_NEAR(centerOfMass(model, data).x(), (0.5 + 1.25 + 1.5) / 5.0, 1e-12);
  EXPECT_NEAR(model.totalMass(), 5.0, 1e-12);
}

}  // namespace
}  // namespace placecover::robot
