// Checks of the shipped robots (robots/humanoid, robots/manlift) against their sources:
// the ARMAR-III table in shared/reference/armar3_kinematics.md and the paper's manlift figures.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "placecover/core/rng.hpp"
#include "placecover/io/robot_config.hpp"
#include "placecover/robot/kinematics.hpp"
#include "placecover/robot/robot_model.hpp"

namespace placecover::robot {
namespace {

std::shared_ptr<const RobotModel> loadRobot(const std::string& name) {
  return io::loadRobotConfig(std::string(PLACECOVER_SOURCE_DIR) + "/robots/" + name +
                             "/robot.yaml");
}

const RobotModel& humanoid() {
  static const auto model = loadRobot("humanoid");
  return *model;
}

const RobotModel& manlift() {
  static const auto model = loadRobot("manlift");
  return *model;
}

Eigen::Vector3d linkPosition(const RobotModel& model, const RobotData& data,
                             const std::string& link) {
  const int i = model.linkIndex(link);
  EXPECT_GE(i, 0) << "no link " << link;
  if (i < 0) return Eigen::Vector3d::Zero();
  return data.X_BL[static_cast<std::size_t>(i)].translation();
}

/// Uniform samples in the limits, with each joint at a bound with probability 0.15 per side so
/// that the extreme corners of the workspace are actually visited.
Eigen::VectorXd sampleConfiguration(const RobotModel& model, Rng& rng) {
  Eigen::VectorXd q(model.numPlanning());
  for (int i = 0; i < q.size(); ++i) {
    const double u = rng.uniform();
    const double lo = model.lowerLimits()[i];
    const double hi = model.upperLimits()[i];
    q[i] = u < 0.15 ? lo : u < 0.3 ? hi : rng.uniform(lo, hi);
  }
  return q;
}

/// Signed distance (m) of @p p inside a convex CCW polygon (negative outside).
double insideDistance(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  double d = 1e300;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d a = poly[i];
    const Eigen::Vector2d e = (poly[(i + 1) % poly.size()] - a).normalized();
    d = std::min(d, e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x()));
  }
  return d;
}

/// Stability as the validator defines it: the COM (incl. payload) projected on the ground lies
/// at least stabilityMargin() inside the support polygon.
bool isStable(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q) {
  forwardKinematics(model, data, q);
  const Eigen::Vector3d com = centerOfMass(model, data);
  return insideDistance(model.supportPolygon(), com.head<2>()) >= model.stabilityMargin();
}

Eigen::VectorXd namedConfiguration(const RobotModel& model,
                                   const std::vector<std::pair<std::string, double>>& values) {
  Eigen::VectorXd q = model.transport();
  const auto names = model.planningJointNames();
  for (const auto& [name, value] : values) {
    const auto it = std::find(names.begin(), names.end(), name);
    EXPECT_NE(it, names.end()) << "no planning joint " << name;
    if (it != names.end()) q[it - names.begin()] = value;
  }
  return q;
}

// ------------------------------------------------------------------------------- humanoid

TEST(HumanoidRobot, HasThePapersEightPlanningJoints) {
  const std::vector<std::string> expected = {"hip_yaw",    "shoulder_1_r", "shoulder_2_r",
                                             "upperarm_r", "elbow_r",      "underarm_r",
                                             "wrist_1_r",  "wrist_2_r"};
  EXPECT_EQ(humanoid().planningJointNames(), expected);
  EXPECT_EQ(humanoid().numPlanning(), 8);
  EXPECT_EQ(humanoid().links()[static_cast<std::size_t>(humanoid().baseLink())].name, "platform");
}

TEST(HumanoidRobot, JointPositionsAtZeroMatchTheArmar3Table) {
  const RobotModel& model = humanoid();
  RobotData data(model);
  forwardKinematics(model, data, Eigen::VectorXd::Zero(model.numPlanning()));
  // Joint origins of the table (mm -> m); link frames sit on their joint.
  const std::vector<std::pair<std::string, Eigen::Vector3d>> expected = {
      {"hip_roll_link", {0.0, 0.158, 0.890}},        {"torso", {0.0, 0.158, 0.890}},
      {"shoulder_1_r_link", {0.232, 0.123, 1.375}},  {"shoulder_2_r_link", {0.232, 0.123, 1.375}},
      {"upperarm_r_link", {0.232, 0.123, 1.375}},    {"elbow_r_link", {0.31223, 0.143, 1.07556}},
      {"underarm_r_link", {0.31948, 0.143, 1.0775}}, {"wrist_1_r_link", {0.31948, 0.383, 1.0775}},
      {"wrist_2_r_link", {0.31948, 0.383, 1.0775}},  {"tcp_r", {0.31948, 0.513, 1.0775}}};
  for (const auto& [link, p] : expected) {
    EXPECT_LT((linkPosition(model, data, link) - p).norm(), 1e-3) << link;
  }
  EXPECT_LT((data.X_BT.translation() - Eigen::Vector3d(0.31948, 0.513, 1.0775)).norm(), 1e-3);
}

TEST(HumanoidRobot, JointAxesAtZeroMatchTheArmar3Table) {
  const RobotModel& model = humanoid();
  RobotData data(model);
  forwardKinematics(model, data, Eigen::VectorXd::Zero(model.numPlanning()));
  const double c = std::cos(15.0 * std::numbers::pi / 180.0);
  const double s = std::sin(15.0 * std::numbers::pi / 180.0);
  const std::vector<std::pair<std::string, Eigen::Vector3d>> expected = {
      {"hip_pitch", {1, 0, 0}},     {"hip_roll", {0, 1, 0}},      {"hip_yaw", {0, 0, 1}},
      {"shoulder_1_r", {-1, 0, 0}}, {"shoulder_2_r", {0, -1, 0}}, {"upperarm_r", {-s, 0, c}},
      {"elbow_r", {c, 0, s}},       {"underarm_r", {0, -1, 0}},   {"wrist_1_r", {s, 0, -c}},
      {"wrist_2_r", {-c, 0, -s}}};
  for (const auto& [name, axis] : expected) {
    const int j = model.jointIndex(name);
    ASSERT_GE(j, 0) << name;
    const Joint& joint = model.joints()[static_cast<std::size_t>(j)];
    const Eigen::Isometry3d& X_BP = data.X_BL[static_cast<std::size_t>(joint.parent_link)];
    const Eigen::Vector3d a_B = X_BP.linear() * joint.X_PJ.linear() * joint.axis;
    EXPECT_LT((a_B - axis).norm(), 1e-4) << name << ": " << a_B.transpose();
  }
}

TEST(HumanoidRobot, TcpRotationAtZeroMatchesTheArmar3Table) {
  const RobotModel& model = humanoid();
  RobotData data(model);
  forwardKinematics(model, data, Eigen::VectorXd::Zero(model.numPlanning()));
  const double c = std::cos(15.0 * std::numbers::pi / 180.0);
  const double s = std::sin(15.0 * std::numbers::pi / 180.0);
  Eigen::Matrix3d R;
  R << s, -c, 0, 0, 0, 1, -c, -s, 0;
  EXPECT_LT((data.X_BT.linear() - R).norm(), 1e-6) << data.X_BT.linear();
  // The tool axis (TCP z) points forward, +y of the platform.
  const Eigen::Vector3d axis_B = data.X_BT.linear() * model.tool().axis_T;
  EXPECT_LT((axis_B - Eigen::Vector3d::UnitY()).norm(), 1e-9);
}

TEST(HumanoidRobot, JointLimitsMatchTheArmar3Table) {
  const RobotModel& model = humanoid();
  const double d2r = std::numbers::pi / 180.0;
  const std::vector<std::pair<double, double>> limits_deg = {
      {-45, 45},     {-106.94, 80},    {-13.85, 94.62}, {-108.11, 73.94},
      {-114.58, 55}, {-69.65, 108.25}, {-29.18, 29.88}, {-30.9, 50.87}};
  ASSERT_EQ(model.numPlanning(), 8);
  for (int i = 0; i < 8; ++i) {
    EXPECT_NEAR(model.lowerLimits()[i], limits_deg[static_cast<std::size_t>(i)].first * d2r, 1e-9);
    EXPECT_NEAR(model.upperLimits()[i], limits_deg[static_cast<std::size_t>(i)].second * d2r, 1e-9);
  }
}

TEST(HumanoidRobot, StretchedArmReachesTheDocumentedPoint) {
  // Doc: Shoulder 2 R = -15 deg, Elbow R = -90 deg -> TCP (239.5, 143, 695) mm.
  const RobotModel& model = humanoid();
  RobotData data(model);
  const double d2r = std::numbers::pi / 180.0;
  forwardKinematics(
      model, data,
      namedConfiguration(model, {{"shoulder_2_r", -15 * d2r}, {"elbow_r", -90 * d2r}}));
  EXPECT_LT((data.X_BT.translation() - Eigen::Vector3d(0.2395, 0.143, 0.695)).norm(), 1e-3)
      << data.X_BT.translation().transpose();
}

TEST(HumanoidRobot, MassAndStability) {
  const RobotModel& model = humanoid();
  EXPECT_GT(model.totalMass(), 130.0);
  EXPECT_LT(model.totalMass(), 170.0);
  RobotData data(model);
  EXPECT_TRUE(isStable(model, data, model.transport()));
  Rng rng(7);
  for (int k = 0; k < 200; ++k) {
    EXPECT_TRUE(isStable(model, data, sampleConfiguration(model, rng)));
  }
}

// ------------------------------------------------------------------------------- manlift

TEST(ManliftRobot, PlanningJointsAndCouplings) {
  const RobotModel& model = manlift();
  const std::vector<std::string> expected = {"turret_yaw", "boom_luff", "telescope", "jib_luff",
                                             "basket_yaw"};
  EXPECT_EQ(model.planningJointNames(), expected);
  int revolute = 0;
  int prismatic = 0;
  for (const Joint& j : model.joints()) {
    revolute += j.type == JointType::kRevolute || j.type == JointType::kContinuous;
    prismatic += j.type == JointType::kPrismatic;
  }
  EXPECT_EQ(revolute, 5);
  EXPECT_EQ(prismatic, 2);  // telescope + its coupled second stage: one prismatic DOF
  EXPECT_EQ(model.numDofs(), 7);
}

TEST(ManliftRobot, ReachMatchesThePaper) {
  // Paper: ~28 m working height (basket floor ~26 m + person), ~20 m horizontal range.
  const RobotModel& model = manlift();
  RobotData data(model);
  const Joint& slew = model.joints()[static_cast<std::size_t>(model.jointIndex("turret_yaw"))];
  const Eigen::Vector2d axis_xy = slew.X_PJ.translation().head<2>();
  Rng rng(11);
  double max_height = -1e9;
  double max_radius = 0.0;
  double max_floor = -1e9;
  const int basket = model.linkIndex("basket");
  for (int k = 0; k < 20000; ++k) {
    forwardKinematics(model, data, sampleConfiguration(model, rng));
    const Eigen::Vector3d p = data.X_BT.translation();
    max_height = std::max(max_height, p.z());
    max_radius = std::max(max_radius, (p.head<2>() - axis_xy).norm());
    max_floor = std::max(max_floor, data.X_BL[static_cast<std::size_t>(basket)].translation().z());
  }
  EXPECT_GT(max_height, 26.0);
  EXPECT_LT(max_height, 30.0);
  EXPECT_GT(max_radius, 18.0);
  EXPECT_LT(max_radius, 22.0);
  EXPECT_GT(max_floor + 2.0, 27.0);  // working height = floor + 2 m person
  EXPECT_LT(max_floor + 2.0, 29.0);
}

TEST(ManliftRobot, BasketStaysLevelAndToolHorizontal) {
  const RobotModel& model = manlift();
  RobotData data(model);
  const int basket = model.linkIndex("basket");
  ASSERT_GE(basket, 0);
  Rng rng(13);
  for (int k = 0; k < 1000; ++k) {
    const Eigen::VectorXd q = sampleConfiguration(model, rng);
    forwardKinematics(model, data, q);
    const Eigen::Vector3d z = data.X_BL[static_cast<std::size_t>(basket)].linear().col(2);
    ASSERT_LT((z - Eigen::Vector3d::UnitZ()).norm(), 1e-9) << "q = " << q.transpose();
    const Eigen::Vector3d axis_B = data.X_BT.linear() * model.tool().axis_T;
    ASSERT_LT(std::abs(axis_B.z()), 1e-9);
    // Coupled joints stay within their URDF limits over the whole planning range.
    for (int d = 0; d < model.numDofs(); ++d) {
      ASSERT_GE(data.q_full[d], model.dofLower()[d] - 1e-9) << "dof " << d;
      ASSERT_LE(data.q_full[d], model.dofUpper()[d] + 1e-9) << "dof " << d;
    }
  }
}

TEST(ManliftRobot, TransportHasTheBoomDownAndTheBasketLow) {
  const RobotModel& model = manlift();
  RobotData data(model);
  ASSERT_TRUE(model.withinLimits(model.transport()));
  forwardKinematics(model, data, model.transport());
  // Basket behind the truck rear (x < -5 m), floor about 1 m above the ground.
  const Eigen::Vector3d floor =
      data.X_BL[static_cast<std::size_t>(model.linkIndex("basket"))].translation();
  EXPECT_LT(floor.x(), -5.0);
  EXPECT_NEAR(floor.z(), 1.0, 0.1);
  const Eigen::Isometry3d& boom = data.X_BL[static_cast<std::size_t>(model.linkIndex("boom_base"))];
  EXPECT_NEAR(boom.translation().z(), 3.7, 1e-9);
  EXPECT_LT(std::abs(boom.linear().col(0).z()), 1e-9);  // boom horizontal
}

TEST(ManliftRobot, MassesArePlausible) {
  const RobotModel& model = manlift();
  EXPECT_GT(model.totalMass(), 22000.0);
  EXPECT_LT(model.totalMass(), 28000.0);
  EXPECT_NEAR(model.payload().mass, 250.0, 1e-9);
  double truck = 0.0;
  for (const Link& l : model.links()) {
    if (l.name == "base_link") truck = l.inertial.mass;
  }
  EXPECT_GT(truck, 15000.0);
}

TEST(ManliftRobot, StabilityLimitsTheOutreachWithPayload) {
  const RobotModel& model = manlift();
  RobotData data(model);
  const double pi = std::numbers::pi;
  EXPECT_TRUE(isStable(model, data, model.transport()));
  // Moderate: half-extended boom at 45 deg, to the side, over the cab and over the rear.
  for (double yaw : {0.0, pi / 2, pi, -pi / 2}) {
    EXPECT_TRUE(isStable(
        model, data,
        namedConfiguration(
            model,
            {{"turret_yaw", yaw}, {"boom_luff", 0.8}, {"telescope", 2.8}, {"jib_luff", -0.8}})))
        << "yaw " << yaw;
  }
  // Far out: fully extended, nearly horizontal boom to the side or over the cab.
  for (double yaw : {pi / 2, -pi / 2, pi}) {
    EXPECT_FALSE(isStable(
        model, data,
        namedConfiguration(
            model,
            {{"turret_yaw", yaw}, {"boom_luff", 0.2}, {"telescope", 5.675}, {"jib_luff", 0.0}})))
        << "yaw " << yaw;
  }
  // Over the long axis of the outrigger base (truck rear) the same reach stays stable.
  EXPECT_TRUE(isStable(
      model, data,
      namedConfiguration(
          model,
          {{"turret_yaw", 0.0}, {"boom_luff", 0.2}, {"telescope", 5.675}, {"jib_luff", 0.0}})));
  // A random sample contains both stable and unstable configurations.
  Rng rng(17);
  int stable = 0;
  const int n = 2000;
  for (int k = 0; k < n; ++k) stable += isStable(model, data, sampleConfiguration(model, rng));
  EXPECT_GT(stable, n / 2);
  EXPECT_LT(stable, n);
}

}  // namespace
}  // namespace placecover::robot
