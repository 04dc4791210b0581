#include "placecover/mission/mission.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "../motion/motion_scenes.hpp"
#include "placecover/collision/footprint.hpp"
#include "placecover/core/error.hpp"
#include "placecover/core/rng.hpp"
#include "placecover/mission/base_path.hpp"
#include "placecover/mission/plane_bound.hpp"

namespace placecover::mission {
namespace {

using motion_testing::boxObstacle;

// A box base (0.6 x 0.4 x 0.3 m, floor 0.02 m below it) with a one-joint mast: the robot the
// legs move.
std::shared_ptr<const robot::RobotModel> boxRobot(const robot::BaseModel& base) {
  robot::RobotDescription d;
  d.name = "boxbot";
  for (const char* n : {"base", "mast"}) {
    robot::Link l;
    l.name = n;
    l.inertial.mass = 1.0;
    d.links.push_back(l);
  }
  robot::Shape body;
  body.type = robot::ShapeType::kBox;
  body.size = Eigen::Vector3d(0.6, 0.4, 0.3);
  body.X_LS.translation() = Eigen::Vector3d(0, 0, 0.17);
  d.links[0].collisions = {body};
  robot::Joint j;
  j.name = "mast_yaw";
  j.type = robot::JointType::kRevolute;
  j.parent_link = 0;
  j.child_link = 1;
  j.X_PJ.translation() = Eigen::Vector3d(0, 0, 0.4);
  j.axis = Eigen::Vector3d::UnitZ();
  j.lower = -1.0;
  j.upper = 1.0;
  d.joints = {j};
  d.base_link = "base";
  d.tool_link = "mast";
  d.planning_joints = {"mast_yaw"};
  d.base = base;
  return std::make_shared<const robot::RobotModel>(std::move(d));
}

robot::BaseModel baseOf(robot::BaseMotion motion, bool reverse = true) {
  robot::BaseModel b;
  b.motion = motion;
  b.max_speed = 0.5;
  b.max_yaw_rate = 1.0;
  b.max_acceleration = 0.5;
  b.setup_time = 10.0;
  b.turning_radius = motion == robot::BaseMotion::kCar ? 1.0 : 0.0;
  b.reverse = reverse;
  return b;
}

// A wall from y = -2 to y = 2 at x = 0 (0.2 m thick): legs between x < 0 and x > 0 go around it.
std::shared_ptr<const constraints::StateValidator> wallScene(const robot::BaseModel& base) {
  return motion_testing::makeValidator(boxRobot(base),
                                       {boxObstacle("wall", {0.2, 4.0, 1.0}, {0.0, 0.0, 0.5})});
}

Eigen::Isometry3d poseXY(double x, double y, double yaw) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(x, y, 0.0);
  return X;
}

BasePlannerSettings plannerSettings() {
  BasePlannerSettings s;
  s.bounds = Eigen::AlignedBox2d(Eigen::Vector2d(-5, -5), Eigen::Vector2d(5, 5));
  s.max_samples = 50000;
  s.time_limit = 30.0;
  return s;
}

TEST(MotionModel, RestToRestTime) {
  EXPECT_DOUBLE_EQ(restToRestTime(2.0, 0.5, 0.0), 4.0);
  EXPECT_DOUBLE_EQ(restToRestTime(2.0, 0.5, 0.5), 5.0);    // 4 s cruise + 1 s ramps
  EXPECT_DOUBLE_EQ(restToRestTime(0.125, 0.5, 0.5), 1.0);  // triangle: 2 sqrt(d / a)
  EXPECT_DOUBLE_EQ(restToRestTime(-2.0, 0.5, 0.0), 4.0);
}

TEST(MotionModel, DiffDriveTurnsDrivesTurns) {
  robot::BaseModel b = baseOf(robot::BaseMotion::kDiffDrive);
  b.max_acceleration = 0.0;
  const MotionModel m(b);
  // Forward along x, then a quarter turn: 1 / 0.5 + (pi / 2) / 1.
  EXPECT_NEAR(m.time({0, 0, 0}, {1, 0, M_PI / 2}), 2.0 + M_PI / 2, 1e-12);
  // Facing away from the goal: drives backwards without turning.
  EXPECT_NEAR(m.time({0, 0, M_PI}, {1, 0, M_PI}), 2.0, 1e-12);
  // Sideways: turn, drive, turn back.
  EXPECT_NEAR(m.time({0, 0, 0}, {0, 1, 0}), 2.0 + M_PI, 1e-12);
  std::vector<Pose2> poses;
  m.sample({0, 0, 0}, {0, 1, 0}, 0.1, 1.0, poses);
  for (const Pose2& p : poses) {
    // Never translates while not facing along the y axis.
    if (p.y() > 1e-9 && p.y() < 1.0 - 1e-9) {
      EXPECT_NEAR(std::abs(std::sin(p.z())), 1.0, 1e-9);
    }
  }
  EXPECT_TRUE(poses.back().isApprox(Pose2(0, 1, 0)));
}

TEST(MotionModel, HolonomicTranslatesAndTurnsAtOnce) {
  robot::BaseModel b = baseOf(robot::BaseMotion::kHolonomic);
  b.max_acceleration = 0.0;
  const MotionModel m(b);
  EXPECT_NEAR(m.time({0, 0, 0}, {1, 0, 0.5}), 2.0, 1e-12);
  EXPECT_NEAR(m.time({0, 0, 0}, {0.1, 0, 3.0}), 3.0, 1e-12);
  EXPECT_TRUE(m.symmetric());
}

// Curvature of sampled car poses stays within 1 / turning_radius; Dubins never reverses.
void expectCarPath(const std::vector<Pose2>& path, double radius, bool reverse) {
  ASSERT_GE(path.size(), 2U);
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Eigen::Vector2d d = path[k].head<2>() - path[k - 1].head<2>();
    const double turn = std::abs(std::remainder(path[k].z() - path[k - 1].z(), 2 * M_PI));
    EXPECT_LE(turn, d.norm() / radius * 1.01 + 1e-9) << "sample " << k;
    EXPECT_LE(d.norm(), 0.1 + 1e-9);
    if (!reverse) {
      const Eigen::Vector2d heading(std::cos(path[k - 1].z()), std::sin(path[k - 1].z()));
      EXPECT_GE(d.dot(heading), -1e-9) << "Dubins sample " << k << " reverses";
    }
  }
}

TEST(MotionModel, CarCurvesRespectTheTurningRadius) {
  for (bool reverse : {true, false}) {
    const MotionModel m(baseOf(robot::BaseMotion::kCar, reverse));
    EXPECT_EQ(m.symmetric(), reverse);
    std::vector<Pose2> path{{0, 0, 0}};
    m.sample({0, 0, 0}, {0.5, 1.5, M_PI}, 0.05, 1.0, path);
    expectCarPath(path, 1.0, reverse);
    // The bound never exceeds the curve's own time.
    EXPECT_LE(m.lowerBound({0, 0, 0}, {0.5, 1.5, M_PI}), m.time({0, 0, 0}, {0.5, 1.5, M_PI}));
  }
  // Dubins: going backwards is a long loop; Reeds-Shepp backs up.
  const MotionModel rs(baseOf(robot::BaseMotion::kCar, true));
  const MotionModel dubins(baseOf(robot::BaseMotion::kCar, false));
  EXPECT_NEAR(rs.length({0, 0, 0}, {-1, 0, 0}), 1.0, 1e-9);
  EXPECT_GT(dubins.length({0, 0, 0}, {-1, 0, 0}), 2.0 * M_PI);
}

// sampleTimed: the poses of sample(), times from 0 to pathTime() that never decrease, and no
// faster than the model allows between two poses (turns too, except holonomic).
TEST(MotionModel, SampleTimedFollowsTheSpeedLimits) {
  const std::vector<Pose2> w{{0, 0, 0}, {1.5, 0.4, 1.0}, {1.0, 2.0, -2.5}, {-0.5, 1.0, 0.3}};
  for (const auto& [motion, reverse] : {std::pair{robot::BaseMotion::kHolonomic, true},
                                        {robot::BaseMotion::kDiffDrive, true},
                                        {robot::BaseMotion::kCar, true},
                                        {robot::BaseMotion::kCar, false}}) {
    const robot::BaseModel b = baseOf(motion, reverse);
    const MotionModel m(b);
    std::vector<Pose2> poses, expected{w.front()};
    std::vector<double> times;
    m.sampleTimed(w, 0.05, 1.0, poses, times);
    for (std::size_t i = 1; i < w.size(); ++i) m.sample(w[i - 1], w[i], 0.05, 1.0, expected);
    ASSERT_EQ(poses.size(), expected.size());
    ASSERT_EQ(times.size(), poses.size());
    EXPECT_EQ(times.front(), 0.0);
    EXPECT_NEAR(times.back(), m.pathTime(w), 1e-9);
    for (std::size_t k = 1; k < poses.size(); ++k) {
      EXPECT_EQ(poses[k], expected[k]);
      const double dt = times[k] - times[k - 1];
      ASSERT_GE(dt, 0.0) << "sample " << k;
      const double d = (poses[k].head<2>() - poses[k - 1].head<2>()).norm();
      const double turn = std::abs(std::remainder(poses[k].z() - poses[k - 1].z(), 2 * M_PI));
      EXPECT_LE(d, b.max_speed * dt * (1 + 1e-9) + 1e-12) << "sample " << k;
      if (motion != robot::BaseMotion::kHolonomic) {
        EXPECT_LE(turn, b.max_yaw_rate * dt * 1.01 + 1e-9) << "sample " << k;
      }
    }
  }
}

// Every sampled pose of the leg is valid with the robot in its transport configuration.
void expectValidLeg(const constraints::StateValidator& v, const BaseLeg& leg) {
  constraints::ValidatorData data(v);
  ASSERT_TRUE(leg.found());
  std::vector<Pose2> fine;
  for (std::size_t i = 1; i < leg.path.size(); ++i) {
    // The output path's own samples and 4 more between each two (straight in x, y, yaw).
    for (int k = 0; k <= 4; ++k) {
      const double s = k / 4.0;
      const Pose2& a = leg.path[i - 1];
      const Pose2& b = leg.path[i];
      fine.emplace_back(a.x() + s * (b.x() - a.x()), a.y() + s * (b.y() - a.y()),
                        a.z() + s * std::remainder(b.z() - a.z(), 2 * M_PI));
    }
  }
  for (const Pose2& p : fine) {
    EXPECT_TRUE(v.isValid(data, v.robot().transport(), poseXY(p.x(), p.y(), p.z())))
        << "pose " << p.transpose();
  }
}

class LegTest : public ::testing::TestWithParam<std::pair<robot::BaseMotion, bool>> {};

TEST_P(LegTest, GoesAroundTheWall) {
  const robot::BaseModel base = baseOf(GetParam().first, GetParam().second);
  const auto v = wallScene(base);
  auto model = std::make_shared<const MotionModel>(base);
  BasePlanner planner(v, model, plannerSettings(), 0.0);
  // The same side: the obstacle-free curve.
  const BaseLeg direct = planner.plan({-2, -1, M_PI / 2}, {-2, 1, M_PI / 2}, 1);
  EXPECT_EQ(direct.status, LegStatus::kDirect);
  EXPECT_NEAR(direct.length_m, model->length({-2, -1, M_PI / 2}, {-2, 1, M_PI / 2}), 1e-9);
  // Across the wall: planned around an end.
  const Pose2 a(-1.5, 0, M_PI / 2), b(1.5, 0, -M_PI / 2);
  const BaseLeg leg = planner.plan(a, b, 7);
  ASSERT_EQ(leg.status, LegStatus::kPlanned) << toString(leg.status);
  EXPECT_TRUE(leg.path.front().isApprox(a));
  EXPECT_TRUE(leg.path.back().isApprox(b));
  expectValidLeg(*v, leg);
  EXPECT_GE(leg.time_s, model->lowerBound(a, b));
  EXPECT_GT(leg.length_m, 4.0);  // around the wall's end at |y| = 2
  ASSERT_EQ(leg.path_time_s.size(), leg.path.size());
  EXPECT_EQ(leg.path_time_s.front(), 0.0);
  EXPECT_EQ(leg.path_time_s.back(), leg.time_s);
  EXPECT_TRUE(std::is_sorted(leg.path_time_s.begin(), leg.path_time_s.end()));
  if (model->symmetric()) {  // reversed in time as well
    const BaseLeg back = reversed(leg);
    EXPECT_EQ(back.path_time_s.front(), 0.0);
    EXPECT_EQ(back.path_time_s.back(), leg.time_s);
    EXPECT_TRUE(std::is_sorted(back.path_time_s.begin(), back.path_time_s.end()));
  }
  if (base.motion == robot::BaseMotion::kCar) {
    expectCarPath(leg.path, base.turning_radius, base.reverse);
  }
  // Deterministic: the same seed gives the same leg after other work.
  planner.plan(b, a, 3);
  const BaseLeg again = planner.plan(a, b, 7);
  ASSERT_EQ(again.path.size(), leg.path.size());
  for (std::size_t i = 0; i < leg.path.size(); ++i) EXPECT_EQ(again.path[i], leg.path[i]);
  // An endpoint inside the wall.
  EXPECT_EQ(planner.plan(a, {0, 0, 0}, 1).status, LegStatus::kInvalidEnds);
}

INSTANTIATE_TEST_SUITE_P(Models, LegTest,
                         ::testing::Values(std::pair{robot::BaseMotion::kHolonomic, true},
                                           std::pair{robot::BaseMotion::kDiffDrive, true},
                                           std::pair{robot::BaseMotion::kCar, true},
                                           std::pair{robot::BaseMotion::kCar, false}));

// The way around the wall: longer than the straight line across it, never longer than a leg
// the planner finds, the straight line where the wall is not in the way.
TEST(PlaneBound, GoesAroundTheWallAndStaysABound) {
  const robot::BaseModel base = baseOf(robot::BaseMotion::kHolonomic);
  const auto v = wallScene(base);
  const PlaneBound pb(*v, base, 0.0, 0.02);
  EXPECT_GT(pb.obstacles(), 0U);
  const std::vector<Eigen::Vector2d> pts = {{-1.5, 0}, {1.5, 0}, {-2, -1}, {-2, 1}, {1.0, 1.5}};
  const Eigen::MatrixXd len = pb.lengths(pts);
  EXPECT_NEAR(len(2, 3), 2.0, 1e-12);  // the same side: nothing in the way
  EXPECT_EQ(len(0, 1), len(1, 0));
  // Around an end at |y| = 2 with the 0.2 m disc of the body (0.18 m after the check step).
  EXPECT_GT(len(0, 1), 2.0 * std::hypot(1.5, 2.0));
  auto model = std::make_shared<const MotionModel>(base);
  BasePlanner planner(v, model, plannerSettings(), 0.0);
  for (const auto& [i, j] : std::vector<std::pair<int, int>>{{0, 1}, {2, 4}, {3, 1}}) {
    const Pose2 a(pts[static_cast<std::size_t>(i)].x(), pts[static_cast<std::size_t>(i)].y(), 0);
    const Pose2 b(pts[static_cast<std::size_t>(j)].x(), pts[static_cast<std::size_t>(j)].y(), 0);
    const BaseLeg leg = planner.plan(a, b, 5);
    ASSERT_TRUE(leg.found());
    EXPECT_LE(len(i, j), leg.length_m + 1e-9) << i << " -> " << j;
    EXPECT_GT(len(i, j), (b - a).head<2>().norm() + 0.5) << i << " -> " << j;
  }
}

// A wall at x = 0 from y = -3 to 3 with a 0.8 m gap at |y| < 0.4. The box robot (0.4 m wide)
// drives straight through the gap; a 1 m square footprint does not fit and goes around an end.
TEST(BaseFootprint, AFootprintWiderThanTheGapBlocksTheDirectLeg) {
  const std::vector<collision::EnvironmentMesh> env = {
      boxObstacle("lower", {0.2, 2.6, 1.0}, {0.0, -1.7, 0.5}),
      boxObstacle("upper", {0.2, 2.6, 1.0}, {0.0, 1.7, 0.5})};
  const Pose2 a(-1.5, 0, 0), b(1.5, 0, 0);
  robot::BaseModel base = baseOf(robot::BaseMotion::kHolonomic);
  {
    const auto v = motion_testing::makeValidator(boxRobot(base), env);
    BasePlanner planner(v, std::make_shared<const MotionModel>(base), plannerSettings(), 0.0);
    EXPECT_EQ(planner.plan(a, b, 1).status, LegStatus::kDirect);
  }
  base.footprint.polygon = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
  base.footprint.height = 1.5;
  const auto v = motion_testing::makeValidator(boxRobot(base), env);
  const collision::FootprintModel footprint(v->collisionPtr(), base.footprint.polygon, 0.0, 1.5);
  EXPECT_NEAR(footprint.radius(), std::sqrt(0.5), 1e-12);
  EXPECT_FALSE(footprint.collides(poseXY(-1.5, 0, 0)));
  EXPECT_TRUE(footprint.collides(poseXY(0, 0, 0)));      // in the gap
  EXPECT_TRUE(footprint.collides(poseXY(0, 2.0, 0.3)));  // across the wall
  // A wall piece inside the prism (no prism face crosses it) counts as well.
  const auto post = motion_testing::makeValidator(
      boxRobot(base), {boxObstacle("post", {0.1, 0.1, 0.3}, {0.0, 0.0, 0.5})});
  EXPECT_TRUE(collision::FootprintModel(post->collisionPtr(), base.footprint.polygon, 0.0, 1.5)
                  .collides(poseXY(0, 0, 0.2)));
  auto model = std::make_shared<const MotionModel>(base);
  BasePlanner planner(v, model, plannerSettings(), 0.0);
  EXPECT_NEAR(planner.radius(), std::sqrt(0.5), 1e-12);
  EXPECT_FALSE(planner.validMotion(a, b));
  const BaseLeg leg = planner.plan(a, b, 1);
  ASSERT_EQ(leg.status, LegStatus::kPlanned) << toString(leg.status);
  EXPECT_GT(leg.length_m, 6.0);  // around an end of the wall at |y| = 3
  for (const Pose2& p : leg.path) {
    EXPECT_FALSE(footprint.collides(poseXY(p.x(), p.y(), p.z()))) << p.transpose();
  }
}

// Brute force over every order of placements 1..n.
double bruteForce(const Eigen::MatrixXd& cost, bool closed) {
  std::vector<int> order(static_cast<std::size_t>(cost.rows() - 1));
  std::iota(order.begin(), order.end(), 1);
  double best = std::numeric_limits<double>::infinity();
  do {
    best = std::min(best, orderCost(cost, order, closed));
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

TEST(OrderPlacements, EqualsBruteForceOnSmallAsymmetricCases) {
  Rng rng(42);
  for (int n = 1; n <= 8; ++n) {
    for (int trial = 0; trial < 6; ++trial) {
      Eigen::MatrixXd cost(n + 1, n + 1);
      for (int i = 0; i <= n; ++i) {
        for (int j = 0; j <= n; ++j) cost(i, j) = i == j ? 0.0 : rng.uniform(1.0, 10.0);
      }
      const bool closed = trial % 2 == 0;
      if (trial % 3 == 2) cost.row(0).setZero();  // a free start
      const std::vector<int> order = orderPlacements(cost, closed);
      ASSERT_EQ(static_cast<int>(order.size()), n);
      std::vector<int> sorted = order;
      std::sort(sorted.begin(), sorted.end());
      for (int k = 0; k < n; ++k) EXPECT_EQ(sorted[static_cast<std::size_t>(k)], k + 1);
      EXPECT_NEAR(orderCost(cost, order, closed), bruteForce(cost, closed), 1e-9)
          << "n " << n << " trial " << trial;
    }
  }
}

// Placements on both sides of the wall, from a start, back to it.
std::vector<Eigen::Isometry3d> wallPlacements() {
  std::vector<Eigen::Isometry3d> poses;
  for (int k = 0; k < 4; ++k) {
    poses.push_back(poseXY(-1.0, -1.5 + k, M_PI / 2));
    poses.push_back(poseXY(1.0, 1.5 - k, -M_PI / 2));
  }
  return poses;
}

MissionSpec startSpec() {
  MissionSpec spec;
  spec.given = true;
  spec.has_start = true;
  spec.start = Pose2(-3, -3, 0);
  spec.return_to_start = true;
  spec.leg_max_samples = 50000;
  spec.leg_time_limit = 30.0;
  return spec;
}

// The lazy tour equals the tour on every pair's planned time.
TEST(PlanMission, LazyTourIsOptimalAndPlansFewerPairs) {
  const robot::BaseModel base = baseOf(robot::BaseMotion::kHolonomic);
  const auto v = wallScene(base);
  const auto poses = wallPlacements();
  const std::vector<double> arm(poses.size(), 5.0);
  const Mission m = planMission(v, base, poses, arm, startSpec(), 11);
  ASSERT_TRUE(m.planned);
  EXPECT_TRUE(m.complete);
  ASSERT_EQ(m.order.size(), poses.size());
  ASSERT_EQ(m.legs.size(), poses.size() + 1);
  EXPECT_EQ(m.legs.front().from, -1);
  EXPECT_EQ(m.legs.back().to, -1);
  EXPECT_LT(m.pairs_planned, m.pairs_total);
  EXPECT_EQ(m.pairs_total, 8U * 7U / 2U + 8U);
  EXPECT_DOUBLE_EQ(m.setup_time_s, 80.0);
  EXPECT_DOUBLE_EQ(m.arm_time_s, 40.0);
  EXPECT_NEAR(m.total_time_s, m.setup_time_s + m.arm_time_s + m.base_travel_time_s, 1e-9);
  // Every pair planned (with the same seeds as planMission's legs would have no effect on
  // direct legs; planned legs are compared through their time being >= the bound).
  auto model = std::make_shared<const MotionModel>(base);
  BasePlannerSettings ps = plannerSettings();
  BasePlanner planner(v, model, ps, 0.0);
  const int n = static_cast<int>(poses.size()) + 1;
  std::vector<Pose2> nodes{startSpec().start};
  for (const auto& X : poses) nodes.push_back(planarPose(X));
  Eigen::MatrixXd cost = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const BaseLeg leg =
          planner.plan(nodes[static_cast<std::size_t>(i)], nodes[static_cast<std::size_t>(j)], 5);
      ASSERT_TRUE(leg.found());
      cost(i, j) = cost(j, i) = leg.time_s;
    }
  }
  // The lazy order's travel (its own legs) is no worse than the best order on these legs by
  // more than the planner's path variation; with direct legs it is exact.
  EXPECT_LE(m.base_travel_time_s, bruteForce(cost, true) * 1.05);
  EXPECT_GE(m.base_travel_time_s, m.lower_bound_s - 1e-9);
  for (const auto& leg : m.legs) expectValidLeg(*v, leg.leg);
}

TEST(PlanMission, DeterministicAtAnyThreadCount) {
  const robot::BaseModel base = baseOf(robot::BaseMotion::kCar, true);
  const auto v = wallScene(base);
  const auto poses = wallPlacements();
  const std::vector<double> arm(poses.size(), 1.0);
  Mission one, two;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = planMission(v, base, poses, arm, startSpec(), 3);
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
    two = planMission(v, base, poses, arm, startSpec(), 3);
  }
  EXPECT_EQ(one.order, two.order);
  ASSERT_EQ(one.legs.size(), two.legs.size());
  for (std::size_t k = 0; k < one.legs.size(); ++k) {
    EXPECT_EQ(one.legs[k].leg.path, two.legs[k].leg.path);
    EXPECT_EQ(one.legs[k].leg.time_s, two.legs[k].leg.time_s);
    expectCarPath(one.legs[k].leg.path, 1.0, true);
  }
  EXPECT_EQ(one.pairs_planned, two.pairs_planned);
}

TEST(PlanMission, OpenPathWithoutStart) {
  const robot::BaseModel base = baseOf(robot::BaseMotion::kDiffDrive);
  const auto v = wallScene(base);
  const std::vector<Eigen::Isometry3d> poses = {poseXY(-1, -1, 0), poseXY(-1, 1, 0),
                                                poseXY(-1, 0, 0)};
  MissionSpec spec;
  const Mission m = planMission(v, base, poses, {1, 1, 1}, spec, 1);
  ASSERT_EQ(m.legs.size(), 2U);  // no start, no return: two legs between three placements
  EXPECT_EQ(m.order.size(), 3U);
  EXPECT_NE(m.order[1], 1);  // the middle placement (index 2, y = 0) is visited between
  EXPECT_EQ(m.order[1], 2);
  spec.return_to_start = true;
  EXPECT_THROW(planMission(v, base, poses, {1, 1, 1}, spec, 1), InvalidArgument);
}

}  // namespace
}  // namespace placecover::mission
