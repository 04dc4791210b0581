// The timing step after planning (pipeline/timing.hpp): every partial solution of a real plan is
// timed within its limits, every 1 ms sample of it is valid under the state validator, and the
// recorded timing rebuilds the trajectory exactly.
#include "placecover/pipeline/timing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "placecover/io/scenario_run.hpp"
#include "placecover/pipeline/problem.hpp"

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
  const placement::Solution sol = plan(prepared, prepared.config);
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

}  // namespace
}  // namespace placecover::pipeline
