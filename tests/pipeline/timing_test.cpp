// The timing step after planning (pipeline/timing.hpp): every partial solution of a real plan is
// timed within its limits, every 1 ms sample of it is valid under the state validator, and the
// recorded timing rebuilds the trajectory exactly.
#include "placecover/pipeline/timing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <vector>

#include "../motion/motion_scenes.hpp"
#include "placecover/io/scenario_run.hpp"
#include "placecover/motion/path.hpp"
#include "placecover/pipeline/export.hpp"
#include "placecover/pipeline/problem.hpp"
#include "placecover/robot/kinematics.hpp"

namespace placecover::pipeline {
namespace {

io::PreparedScenario smallHumanoid(std::uint64_t seed) {
  const auto cache = std::filesystem::temp_directory_path() / "placecover-test-cache";
  ::setenv("PLACECOVER_CACHE_DIR", cache.c_str(), 0);
  return io::prepareScenario(io::loadScenario(std::filesystem::path(PLACECOVER_SOURCE_DIR) /
                                              "scenarios/small_humanoid/scenario.yaml"),
                             seed);
}

TEST(Timing, EveryPartialIsTimedValidAndRebuiltExactly) {
  const io::PreparedScenario prepared = smallHumanoid(1);
  PlannerConfig config = prepared.config;
  config.algorithm.guard_pass = "stop";
  const placement::Solution sol = plan(prepared, config);
  ASSERT_GT(sol.partials.size(), 0U);
  constraints::ValidatorData data(*prepared.validator);
  for (const auto& part : sol.partials) {
    const motion::TrajectoryTiming& t = part.timing;
    ASSERT_EQ(t.method, "totg");
    ASSERT_EQ(t.blend_deviation.size(), part.plan.trajectory.size());
    const auto path = motion::retime(part.plan.trajectory, t);
    EXPECT_EQ(path->duration(), t.duration_s);
    EXPECT_EQ(path->waypointTimes(), t.waypoint_time_s);
    EXPECT_GE(t.duration_s, motion::velocityLowerBound(part.plan.trajectory, t.limits));
    // No slower than stopping at every waypoint (up to the integration grid, 0.1 %).
    EXPECT_LE(t.duration_s,
              1.001 * motion::trapezoidalStops(part.plan.trajectory, t.limits)->duration());
    for (const double d : t.blend_deviation) {
      // Per joint at most blend_deviation: Euclidean at most sqrt(dof) times that.
      EXPECT_LE(d, prepared.config.algorithm.blend_deviation *
                           std::sqrt(static_cast<double>(t.limits.max_velocity.size())) +
                       1e-12);
    }
    // Coverage happens at the guards: the trajectory passes each guard waypoint exactly.
    for (std::size_t i = 0; i < part.plan.waypoint_guard.size(); ++i) {
      if (part.plan.waypoint_guard[i] < 0) continue;
      EXPECT_EQ(t.blend_deviation[i], 0.0);
      const motion::TimedState at = path->sample(t.waypoint_time_s[i]);
      EXPECT_LT((at.q - part.plan.trajectory[i]).norm(), 1e-9);
    }
    for (const bool c : t.limits.continuous) EXPECT_FALSE(c);  // timed along the planned path
    int invalid = 0;
    for (double s = 0.0; s <= t.duration_s; s += 1e-3) {
      const motion::TimedState x = path->sample(s);
      if (!prepared.validator->isValid(data, x.q, part.X_WB)) ++invalid;
      EXPECT_TRUE(((x.qd.cwiseAbs() - t.limits.max_velocity).array() <= 1e-9).all());
    }
    EXPECT_EQ(invalid, 0) << "partial " << part.pose_index;
  }
  EXPECT_GT(sol.executionTime(), 0.0);
}

// guard_pass blend: guards get blends only where their share of the coverage is kept, so the
// coverage recomputed from the timed trajectory (sampled every 0.2 ms) keeps every point the
// plan covers; every 1 ms sample stays valid; the plan itself is the same as with stops, and
// the trajectories are no slower.
TEST(Timing, GuardBlendsKeepTheCoverageRecomputedFromTheTimedPath) {
  const io::PreparedScenario prepared = smallHumanoid(1);
  PlannerConfig config = prepared.config;
  EXPECT_EQ(config.algorithm.guard_pass, "blend");  // mode best's default
  const placement::Solution blended = plan(prepared, config);
  config.algorithm.guard_pass = "stop";
  const placement::Solution stops = plan(prepared, config);
  ASSERT_EQ(blended.partials.size(), stops.partials.size());
  ASSERT_GT(blended.partials.size(), 0U);
  const auto& model = prepared.validator->robot();
  const double delta = config.task.coverage_radius;
  constraints::ValidatorData data(*prepared.validator);
  int guard_blends = 0;
  std::size_t covered = 0, kept = 0;
  for (std::size_t k = 0; k < blended.partials.size(); ++k) {
    const auto& part = blended.partials[k];
    EXPECT_EQ(part.plan.trajectory, stops.partials[k].plan.trajectory);
    EXPECT_LE(part.timing.duration_s, stops.partials[k].timing.duration_s + 1e-9);
    for (std::size_t i = 0; i < part.plan.waypoint_guard.size(); ++i) {
      if (part.plan.waypoint_guard[i] >= 0 && part.timing.blend_deviation[i] > 0.0) {
        ++guard_blends;
      }
    }
    const std::vector<int> timed =
        timedCoverage(part, model, *prepared.targets, delta, config.task.standoff, 2e-4);
    for (const int t : part.plan.covered) {
      ++covered;
      if (std::binary_search(timed.begin(), timed.end(), t)) ++kept;
    }
    const auto path = motion::retime(part.plan.trajectory, part.timing);
    int invalid = 0;
    for (double s = 0.0; s <= part.timing.duration_s; s += 1e-3) {
      if (!prepared.validator->isValid(data, path->sample(s).q, part.X_WB)) ++invalid;
    }
    EXPECT_EQ(invalid, 0) << "partial " << part.pose_index;
  }
  EXPECT_GT(covered, 0U);
  EXPECT_EQ(kept, covered);
  EXPECT_GT(guard_blends, 0);
  EXPECT_LT(blended.executionTime(), stops.executionTime());
  // The assignment splits each partial's coverage among its guards.
  for (const auto& part : blended.partials) {
    const auto assigned = guardAssignment(part.plan, *prepared.targets);
    std::vector<int> all;
    for (std::size_t g = 0; g < assigned.size(); ++g) {
      for (const int t : assigned[g]) {
        all.push_back(t);
        const auto& cov = part.plan.guards[g].covered;
        EXPECT_NE(std::find(cov.begin(), cov.end(), t), cov.end());
      }
    }
    std::sort(all.begin(), all.end());
    EXPECT_EQ(all, part.plan.covered);
  }
}

// A blend that moves the focus away from a guard's points is refused; at the guard itself the
// points within (1 - margin) delta are kept.
TEST(Timing, GuardBlendCoverageCheckNeedsEveryAssignedPointNearAState) {
  const io::PreparedScenario prepared = smallHumanoid(1);
  const auto& model = prepared.validator->robot();
  robot::RobotData fk(model);
  const Eigen::VectorXd q = model.transport();
  robot::toolForwardKinematics(model, fk, q);
  const Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d focus = coverage::toolFocus(model, fk, X_WB, 0.0);
  coverage::TargetPoints targets(
      {focus + Eigen::Vector3d(0.05, 0, 0), focus + Eigen::Vector3d(0, 0.0995, 0)},
      {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ()});
  EXPECT_TRUE(guardBlendKeepsCoverage(model, fk, X_WB, 0.1, 0.0, {q}, {0}, targets));
  // Within delta but not within (1 - margin) delta.
  EXPECT_FALSE(guardBlendKeepsCoverage(model, fk, X_WB, 0.1, 0.0, {q}, {0, 1}, targets));
  EXPECT_TRUE(guardBlendKeepsCoverage(model, fk, X_WB, 0.2, 0.0, {q}, {0, 1}, targets));
  EXPECT_TRUE(guardBlendKeepsCoverage(model, fk, X_WB, 0.1, 0.0, {q}, {}, targets));
  // States whose focus is more than 0.15 m from the guard's, so more than 0.1 m from point 0.
  const Eigen::VectorXd far = q + Eigen::VectorXd::Constant(q.size(), 0.5);
  robot::toolForwardKinematics(model, fk, far);
  ASSERT_GT((coverage::toolFocus(model, fk, X_WB, 0.0) - focus).norm(), 0.15);
  EXPECT_FALSE(guardBlendKeepsCoverage(model, fk, X_WB, 0.1, 0.0, {far}, {0}, targets));
  EXPECT_TRUE(guardBlendKeepsCoverage(model, fk, X_WB, 0.1, 0.0, {far, q}, {0}, targets));
}

TEST(Timing, ZeroDeviationStopsAtEveryCorner) {
  const io::PreparedScenario prepared = smallHumanoid(1);
  PlannerConfig config = prepared.config;
  const placement::Solution blended = plan(prepared, config);
  config.algorithm.blend_deviation = 0.0;
  const placement::Solution stops = plan(prepared, config);
  ASSERT_EQ(stops.partials.size(), blended.partials.size());
  for (std::size_t k = 0; k < stops.partials.size(); ++k) {
    const auto& t = stops.partials[k].timing;
    EXPECT_TRUE(std::all_of(t.blend_deviation.begin(), t.blend_deviation.end(),
                            [](double d) { return d == 0.0; }));
    // The same plan (timing comes after it), slower without blends.
    EXPECT_EQ(stops.partials[k].plan.trajectory, blended.partials[k].plan.trajectory);
    EXPECT_GE(t.duration_s, blended.partials[k].timing.duration_s);
  }
}

// One of issue 23's hand-made cases: a path across a continuous joint's +-pi, stored as
// solution.json keeps it (normalised waypoints, or unwrapped as the planner stores them with
// continuous_joints wrap) and sampled by the export at 1 ms: positions continuous across pi
// (unwrapped, no 2 pi jump), velocities within the limits by numeric differentiation.
TEST(Timing, ExportAcrossAContinuousJointsPiHasBoundedVelocities) {
  const double turn = 2.0 * std::numbers::pi;
  const std::vector<std::vector<Eigen::VectorXd>> forms = {
      {Eigen::Vector2d(3.0, 0.0), Eigen::Vector2d(-3.0, 0.2), Eigen::Vector2d(-2.5, 0.0)},
      {Eigen::Vector2d(3.0, 0.0), Eigen::Vector2d(-3.0 + turn, 0.2),
       Eigen::Vector2d(-2.5 + turn, 0.0)}};
  motion::TimingLimits limits;
  limits.max_velocity = Eigen::Vector2d(1.0, 0.5);
  limits.max_acceleration = Eigen::Vector2d(2.0, 1.0);
  limits.continuous = {true, false};
  motion::TimingOptions options;
  options.max_deviation = Eigen::Vector2d::Constant(0.05);
  for (const auto& waypoints : forms) {
    const motion::TrajectoryTiming t =
        motion::timingOf(*motion::timeParameterize(waypoints, limits, options), limits);
    StoredTrajectory stored;
    stored.waypoints = waypoints;
    stored.method = t.method;
    stored.duration_s = t.duration_s;
    stored.blend_deviation = t.blend_deviation;
    stored.max_velocity = t.limits.max_velocity;
    stored.max_acceleration = t.limits.max_acceleration;
    stored.continuous = t.limits.continuous;
    const SampledTrajectory s = sampleStoredTrajectory(stored, 1e-3);
    ASSERT_GT(s.q.size(), 2U);
    for (std::size_t k = 1; k < s.q.size(); ++k) {
      const double dt = s.t[k] - s.t[k - 1];
      ASSERT_GT(dt, 0.0);
      const Eigen::VectorXd v = (s.q[k] - s.q[k - 1]) / dt;
      EXPECT_LE(v.cwiseAbs().cwiseQuotient(limits.max_velocity).maxCoeff(), 1.0 + 1e-6) << k;
      EXPECT_LE(s.qd[k].cwiseAbs().cwiseQuotient(limits.max_velocity).maxCoeff(), 1.0 + 1e-9);
    }
    EXPECT_NEAR(s.q.back()[0], -2.5 + turn, 1e-9);  // unwrapped past pi
    EXPECT_LT(s.duration_s, 2.0);  // 0.78 rad of short way, not 5.5 rad the long way round
  }
}

// The sample check and its repair (TimingStepSettings::sample_dt, repair) on a ball of radius
// 0.05 m that two prismatic joints move in the plane (joint space = the ball's centre), so the
// contacts are known exactly: a 1 mm cube dips 2e-5 m into the ball's path between two of the
// 0.01 m checks of a straight segment, or between two of the blend's checked states.
std::shared_ptr<const robot::RobotModel> planarBall() {
  robot::RobotDescription d;
  d.name = "ball";
  for (const char* n : {"base", "cart", "ball"}) {
    robot::Link l;
    l.name = n;
    l.inertial.mass = 1.0;
    d.links.push_back(l);
  }
  robot::Shape ball;
  ball.type = robot::ShapeType::kSphere;
  ball.size = Eigen::Vector3d(0.05, 0, 0);
  d.links[2].collisions = {ball};
  for (int i = 0; i < 2; ++i) {
    robot::Joint j;
    j.name = i == 0 ? "jx" : "jy";
    j.type = robot::JointType::kPrismatic;
    j.parent_link = i;
    j.child_link = i + 1;
    j.axis = i == 0 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    j.lower = -1.0;
    j.upper = 2.0;
    j.max_velocity = 0.2;
    d.joints.push_back(j);
  }
  d.base_link = "base";
  d.tool_link = "ball";
  d.tool_axis_T = Eigen::Vector3d::UnitX();
  d.planning_joints = {"jx", "jy"};
  return std::make_shared<const robot::RobotModel>(std::move(d));
}

motion::TimingLimits ballLimits() {
  motion::TimingLimits l;
  l.max_velocity = Eigen::Vector2d(0.2, 0.2);
  l.max_acceleration = Eigen::Vector2d(1.0, 1.0);
  return l;
}

placement::Solution onePartial(std::vector<Eigen::VectorXd> waypoints) {
  placement::Solution sol;
  sol.partials.emplace_back();
  sol.partials[0].plan.waypoint_guard.assign(waypoints.size(), -1);
  sol.partials[0].plan.trajectory = std::move(waypoints);
  return sol;
}

// Invalid samples of the stored timing (motion::retime, as the export), every 1 ms.
int invalidOfRecord(const placement::PartialSolution& part,
                    const constraints::StateValidator& validator) {
  const auto path = motion::retime(part.plan.trajectory, part.timing);
  constraints::ValidatorData data(validator);
  int invalid = 0;
  for (const motion::TimedState& s : path->sampleEvery(1e-3)) {
    if (!validator.isValid(data, s.q, part.X_WB)) ++invalid;
  }
  return invalid;
}

TimingStepSettings sampleChecked(bool repair) {
  TimingStepSettings s;
  s.blend_deviation = 0.05;
  s.check_step = 0.01;
  s.sample_dt = 1e-3;
  s.repair = repair;
  return s;
}

TEST(Timing, SampleCheckCountsAndRepairRoutesAroundAContactBetweenEdgeChecks) {
  const auto validator = motion_testing::makeValidator(
      planarBall(),
      {motion_testing::boxObstacle("chip", Eigen::Vector3d::Constant(1e-3),
                                   Eigen::Vector3d(0.505, -0.05 - 5e-4 + 2e-5, 0.0))});
  const std::vector<Eigen::VectorXd> path = {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0),
                                             Eigen::Vector2d(1, 0.3)};
  constraints::ValidatorData data(*validator);
  // The edge planner's check passes; the segment itself is invalid between two checks.
  ASSERT_TRUE(motion::validatePath(*validator, data, path, Eigen::Isometry3d::Identity(), 0.01));
  ASSERT_FALSE(validator->isValid(data, Eigen::Vector2d(0.505, 0), Eigen::Isometry3d::Identity()));

  placement::Solution counted = onePartial(path);
  timeSolution(counted, *validator, ballLimits(), sampleChecked(false));
  const auto& c = counted.partials[0];
  EXPECT_EQ(c.plan.trajectory, path);  // counted only: the plan stays as it is
  EXPECT_GT(c.sample_check.invalid, 0U);
  EXPECT_EQ(c.sample_check.invalid, static_cast<std::size_t>(invalidOfRecord(c, *validator)));
  EXPECT_EQ(c.sample_check.samples, motion::retime(path, c.timing)->sampleEvery(1e-3).size());
  EXPECT_EQ(c.sample_check.timings, 1);
  EXPECT_EQ(counted.invalidSamples(), c.sample_check.invalid);

  placement::Solution repaired = onePartial(path);
  timeSolution(repaired, *validator, ballLimits(), sampleChecked(true));
  const auto& r = repaired.partials[0];
  EXPECT_EQ(r.sample_check.invalid, 0U);
  EXPECT_EQ(invalidOfRecord(r, *validator), 0);
  EXPECT_GE(r.sample_check.detours, 1);
  EXPECT_GT(r.sample_check.timings, 1);
  ASSERT_GT(r.plan.trajectory.size(), path.size());
  EXPECT_EQ(r.plan.waypoint_guard.size(), r.plan.trajectory.size());
  EXPECT_EQ(r.plan.trajectory.front(), path.front());
  EXPECT_EQ(r.plan.trajectory.back(), path.back());
  EXPECT_TRUE(motion::validatePath(*validator, data, r.plan.trajectory,
                                   Eigen::Isometry3d::Identity(), 0.01 / 16));
  // The detour stays near the segment it replaces.
  for (const auto& q : r.plan.trajectory)
    EXPECT_LT(std::min(std::abs(q[1]), std::abs(q[0] - 1)), 0.1);
}

TEST(Timing, SampleCheckCountsAndRepairShrinksABlendInvalidBetweenItsChecks) {
  // The blend at the corner (0.5, 0) of a 90 degree turn: per-joint deviation 0.05, so the
  // Euclidean one 0.05 sqrt 2, tangent distance l = dev sin 45 / (1 - cos 45), centre
  // (0.5 - l, l), radius l; its 0.01 checks split the arc into 27 (odd), so its middle lies
  // between two checked states. The cube sits on the centre's side of the middle.
  const double dev = 0.05 * std::sqrt(2.0);
  const double h = std::numbers::pi / 4;
  const double l = dev * std::sin(h) / (1 - std::cos(h));
  const Eigen::Vector3d centre(0.5 - l, l, 0);
  const Eigen::Vector3d out = Eigen::Vector3d(1, -1, 0).normalized();
  const Eigen::Vector3d middle = centre + l * out;
  ASSERT_EQ(std::ceil(l * std::numbers::pi / 2 / 0.01), 27.0);
  const auto validator = motion_testing::makeValidator(
      planarBall(),
      {motion_testing::boxObstacle("chip", Eigen::Vector3d::Constant(1e-3),
                                   middle - (0.05 + 5e-4 * std::sqrt(2.0) - 2e-5) * out)});
  const std::vector<Eigen::VectorXd> path = {Eigen::Vector2d(0, 0), Eigen::Vector2d(0.5, 0),
                                             Eigen::Vector2d(0.5, 0.5)};
  constraints::ValidatorData data(*validator);
  ASSERT_TRUE(motion::validatePath(*validator, data, path, Eigen::Isometry3d::Identity(), 1e-3));
  ASSERT_FALSE(validator->isValid(data, middle.head<2>(), Eigen::Isometry3d::Identity()));

  placement::Solution counted = onePartial(path);
  timeSolution(counted, *validator, ballLimits(), sampleChecked(false));
  const auto& c = counted.partials[0];
  EXPECT_NEAR(c.timing.blend_deviation[1], dev, 1e-12);  // the blend check passed it
  EXPECT_GT(c.sample_check.invalid, 0U);
  EXPECT_EQ(c.sample_check.invalid, static_cast<std::size_t>(invalidOfRecord(c, *validator)));

  placement::Solution repaired = onePartial(path);
  timeSolution(repaired, *validator, ballLimits(), sampleChecked(true));
  const auto& r = repaired.partials[0];
  EXPECT_EQ(r.plan.trajectory, path);  // no detour: the polyline is valid
  EXPECT_EQ(r.sample_check.invalid, 0U);
  EXPECT_EQ(invalidOfRecord(r, *validator), 0);
  EXPECT_GE(r.sample_check.blends_shrunk, 1);
  EXPECT_EQ(r.sample_check.detours, 0);
  EXPECT_GT(r.timing.blend_deviation[1], 0.0);  // shrunk, not a stop
  EXPECT_LT(r.timing.blend_deviation[1], dev);
  EXPECT_GE(r.timing.duration_s, c.timing.duration_s);
}

}  // namespace
}  // namespace placecover::pipeline
