#include "placecover/robot/ik.hpp"

#include <gtest/gtest.h>

#include "../support/test_robots.hpp"
#include "placecover/core/rng.hpp"
#include "placecover/geometry/se3.hpp"
#include "placecover/robot/kinematics.hpp"
#include "placecover/robot/urdf_loader.hpp"

namespace placecover::robot {
namespace {

struct RoundTrip {
  int solved = 0;
  int total = 0;
};

// random q -> FK -> IK (seeded at transport) -> FK must match within tolerance.
RoundTrip roundTrip(const RobotModel& model, IkTaskKind kind, int n, std::uint64_t seed) {
  RobotData data(model);
  IkSolver ik(model);
  Rng rng(seed);
  RoundTrip r;
  Eigen::VectorXd q;
  for (int i = 0; i < n; ++i) {
    randomConfiguration(model, rng, q);
    toolForwardKinematics(model, data, q);
    IkTarget t;
    t.kind = kind;
    t.p_BT = data.X_BT.translation();
    t.direction_B = data.X_BT.linear() * model.tool().axis_T;
    t.axis_tolerance = 0.1;
    t.R_BT = data.X_BT.linear();
    const IkResult res = ik.solve(data, t, model.transport(), rng);
    ++r.total;
    if (!res.ok()) continue;
    EXPECT_TRUE(model.withinLimits(res.q));
    toolForwardKinematics(model, data, res.q);
    EXPECT_LT((data.X_BT.translation() - t.p_BT).norm(), 2e-4);
    const Eigen::Vector3d axis = data.X_BT.linear() * model.tool().axis_T;
    if (kind == IkTaskKind::kPositionAxis) {
      EXPECT_LT(geometry::angleBetween(axis, t.direction_B), 0.1 + 2e-3);
    }
    if (kind == IkTaskKind::kPose) {
      EXPECT_LT(Eigen::AngleAxisd(t.R_BT * data.X_BT.linear().transpose()).angle(), 2e-3);
    }
    ++r.solved;
  }
  return r;
}

class IkRoundTrip : public ::testing::TestWithParam<IkTaskKind> {};

TEST_P(IkRoundTrip, SpatialArmSolvesReachableTargets) {
  const RobotModel model(testing::spatialArm());
  const RoundTrip r = roundTrip(model, GetParam(), 300, 5);
  // Full pose on this arm (a coupled joint, a prismatic one, tight limits) is the hardest case.
  const int percent = GetParam() == IkTaskKind::kPose ? 93 : 97;
  EXPECT_GE(r.solved, r.total * percent / 100) << r.solved << "/" << r.total;
}

TEST_P(IkRoundTrip, PandaSolvesReachableTargets) {
  const auto dir = testing::modelsDir();
  if (dir.empty()) GTEST_SKIP() << "SKIPPED: models dir not found (set PLACECOVER_MODELS_DIR)";
  RobotDescription d = loadUrdf(dir / "panda" / "panda.urdf");
  d.base_link = "panda_link0";
  d.tool_link = "panda_link8";
  d.planning_joints = {"panda_joint1", "panda_joint2", "panda_joint3", "panda_joint4",
                       "panda_joint5", "panda_joint6", "panda_joint7"};
  d.transport = {{"panda_joint4", -1.5}};
  const RobotModel model(d);
  const RoundTrip r = roundTrip(model, GetParam(), 300, 9);
  EXPECT_GE(r.solved, r.total * 99 / 100) << r.solved << "/" << r.total;
}

INSTANTIATE_TEST_SUITE_P(AllTaskKinds, IkRoundTrip,
                         ::testing::Values(IkTaskKind::kPosition, IkTaskKind::kPositionAxis,
                                           IkTaskKind::kPose));

TEST(Ik, UnreachableTargetIsAStatusNotAnException) {
  const RobotModel model(testing::planar2R(1.0, 0.5));
  RobotData data(model);
  IkSolver ik(model, IkSettings{.max_iterations = 30, .max_attempts = 3});
  Rng rng(1);
  IkTarget t;
  t.p_BT = Eigen::Vector3d(5.0, 0.0, 0.0);
  const IkResult r = ik.solve(data, t, model.transport(), rng);
  EXPECT_EQ(r.status, IkStatus::kNoConvergence);
  EXPECT_TRUE(model.withinLimits(r.q));
  EXPECT_NEAR(r.position_error, 3.5, 1e-3);  // best effort: arm stretched towards the target
}

TEST(Ik, ADiscTargetIsReachedWhereItsCentreIsNot) {
  // The planar 2R arm reaches 1.5 m: the centre 1.6 m out is not reachable, the disc of 0.2 m
  // around it (in the arm's plane) is, and the solution's tool origin lies on the disc (the
  // transport configuration points the arm along x, away from it).
  const RobotModel model(testing::planar2R(1.0, 0.5));
  RobotData data(model);
  IkSolver ik(model, IkSettings{.max_iterations = 40, .max_attempts = 1});
  IkTarget t;
  t.p_BT = Eigen::Vector3d(0.0, 1.6, 0.0);
  Rng rng(1);
  EXPECT_FALSE(ik.solve(data, t, model.transport(), rng).ok());
  t.disc_radius = 0.2;
  t.disc_normal_B = Eigen::Vector3d::UnitZ();
  const IkResult r = ik.solve(data, t, model.transport(), rng);
  ASSERT_TRUE(r.ok());
  toolForwardKinematics(model, data, r.q);
  const Eigen::Vector3d d = data.X_BT.translation() - t.p_BT;
  EXPECT_LT(std::abs(d.z()), 2e-4);
  EXPECT_LT(d.head<2>().norm(), 0.2 + 2e-4);
  // A start whose tool origin already lies inside the disc is a solution as it is.
  t.p_BT = data.X_BT.translation() + Eigen::Vector3d(0.1, 0.05, 0.0);
  const IkResult same = ik.solve(data, t, r.q, rng);
  ASSERT_TRUE(same.ok());
  EXPECT_EQ(same.q, r.q);
  EXPECT_EQ(same.position_error, 0.0);
}

TEST(Ik, TheStallTestGivesUpOnUnreachableTargetsAndKeepsReachableOnes) {
  // The spatial arm, with and without the stall test: reachable targets are solved about as
  // often, and an out-of-reach target costs far fewer iterations.
  const RobotModel model(testing::spatialArm());
  const RoundTrip plain = roundTrip(model, IkTaskKind::kPositionAxis, 300, 5);
  RobotData data(model);
  IkSolver stalling(model, IkSettings{.max_iterations = 40, .max_attempts = 4, .stall_window = 8});
  IkSolver full(model, IkSettings{.max_iterations = 40, .max_attempts = 4});
  Rng rng(3);
  int solved_stall = 0;
  int solved_full = 0;
  Eigen::VectorXd q;
  for (int i = 0; i < 300; ++i) {
    randomConfiguration(model, rng, q);
    toolForwardKinematics(model, data, q);
    IkTarget t;
    t.kind = IkTaskKind::kPositionAxis;
    t.p_BT = data.X_BT.translation();
    t.direction_B = data.X_BT.linear() * model.tool().axis_T;
    t.axis_tolerance = 0.1;
    Rng a(100 + static_cast<std::uint64_t>(i));
    Rng b(100 + static_cast<std::uint64_t>(i));
    solved_stall += stalling.solve(data, t, model.transport(), a).ok() ? 1 : 0;
    solved_full += full.solve(data, t, model.transport(), b).ok() ? 1 : 0;
  }
  EXPECT_GE(solved_stall, solved_full * 97 / 100) << solved_stall << " vs " << solved_full;
  EXPECT_GE(plain.solved, plain.total * 97 / 100);
  IkTarget far;
  far.kind = IkTaskKind::kPosition;
  far.p_BT = Eigen::Vector3d(5.0, 0.0, 0.0);
  Rng c(1);
  Rng d(1);
  const IkResult r_stall = stalling.solve(data, far, model.transport(), c);
  const IkResult r_full = full.solve(data, far, model.transport(), d);
  EXPECT_FALSE(r_stall.ok());
  EXPECT_FALSE(r_full.ok());
  EXPECT_LT(r_stall.iterations * 2, r_full.iterations)
      << r_stall.iterations << " vs " << r_full.iterations;
}

TEST(Ik, RejectedSolutionsRestartAndReportRejection) {
  const RobotModel model(testing::planar2R(1.0, 0.5));
  RobotData data(model);
  IkSolver ik(model, IkSettings{.max_iterations = 50, .max_attempts = 5});
  Rng rng(1);
  IkTarget t;
  t.p_BT = Eigen::Vector3d(1.2, 0.3, 0.0);
  int calls = 0;
  const IkResult r = ik.solve(data, t, model.transport(), rng, [&calls](const Eigen::VectorXd&) {
    ++calls;
    return false;
  });
  EXPECT_EQ(r.status, IkStatus::kRejected);
  EXPECT_GE(calls, 2);
  // Accepting only elbow-down solutions (q2 < 0) finds one.
  const IkResult r2 =
      ik.solve(data, t, model.transport(), rng, [](const Eigen::VectorXd& q) { return q[1] < 0; });
  ASSERT_TRUE(r2.ok());
  EXPECT_LT(r2.q[1], 0.0);
}

TEST(Ik, SameSeedSameSolution) {
  const RobotModel model(testing::spatialArm());
  RobotData data(model);
  IkSolver ik(model);
  IkTarget t;
  t.kind = IkTaskKind::kPositionAxis;
  t.p_BT = Eigen::Vector3d(0.3, 0.2, 0.9);
  t.direction_B = Eigen::Vector3d::UnitX();
  t.axis_tolerance = 0.2;
  Rng a(42);
  Rng b(42);
  const IkResult ra = ik.solve(data, t, model.transport(), a);
  const IkResult rb = ik.solve(data, t, model.transport(), b);
  EXPECT_EQ(ra.status, rb.status);
  EXPECT_EQ(ra.q, rb.q);
}

}  // namespace
}  // namespace placecover::robot
