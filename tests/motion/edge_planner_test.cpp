#include "placecover/motion/edge_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <thread>
#include <vector>

#include "motion_scenes.hpp"
#include "placecover/core/error.hpp"

namespace placecover::motion {
namespace {

using constraints::Validity;
using motion_testing::blockGoal;
using motion_testing::blockScene;
using motion_testing::blockStart;

const Eigen::Isometry3d kIdentity = Eigen::Isometry3d::Identity();

bool samePath(const JointPath& a, const JointPath& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] != b[i]) return false;  // bit-exact
  }
  return true;
}

TEST(EdgePlanner, FindsValidPathAroundObstacle) {
  auto validator = blockScene();
  constraints::ValidatorData data(*validator);
  EdgePlannerSettings settings;
  EdgePlanner planner(validator, settings);
  const double step = settings.revalidation_step;
  ASSERT_TRUE(validator->isValid(data, blockStart(), kIdentity));
  ASSERT_TRUE(validator->isValid(data, blockGoal(), kIdentity));
  ASSERT_FALSE(validatePath(*validator, data, {blockStart(), blockGoal()}, kIdentity, step))
      << "the obstacle must block the straight joint line";

  const EdgeResult r = planner.plan(blockStart(), blockGoal(), kIdentity, 7);
  ASSERT_EQ(r.status, EdgeStatus::kSolved) << toString(r.status);
  EXPECT_FALSE(r.direct);
  ASSERT_GE(r.waypoints.size(), 3U);
  EXPECT_EQ(r.waypoints.front(), blockStart());
  EXPECT_EQ(r.waypoints.back(), blockGoal());
  for (const Eigen::VectorXd& q : r.waypoints) EXPECT_TRUE(validator->isValid(data, q, kIdentity));
  EXPECT_TRUE(validatePath(*validator, data, r.waypoints, kIdentity, step));
  EXPECT_EQ(firstInvalidSample(*validator, data, r.waypoints, kIdentity, step), -1);
  EXPECT_NEAR(r.joint_path_length, jointPathLength(r.waypoints), 1e-12);
  EXPECT_LE(r.joint_path_length, r.raw_joint_path_length + 1e-9);
  robot::RobotData rd(validator->robot());
  EXPECT_NEAR(r.tool_path_length, toolPathLength(validator->robot(), rd, r.waypoints, step), 1e-12);
  EXPECT_GT(r.tool_path_length, 0.0);
  EXPECT_GT(r.samples, 0U);
  EXPECT_GT(r.validity_checks, 0U);
  EXPECT_GT(r.planning_time, 0.0);
  EXPECT_GE(r.simplification_time, 0.0);
  std::printf(
      "block scene: %zu raw -> %zu waypoints, joint length %.3f -> %.3f rad, tool %.3f m, "
      "%llu samples, %llu checks, plan %.2f ms, simplify %.2f ms, revalidate %.2f ms\n",
      r.raw_waypoints, r.waypoints.size(), r.raw_joint_path_length, r.joint_path_length,
      r.tool_path_length, static_cast<unsigned long long>(r.samples),
      static_cast<unsigned long long>(r.validity_checks), 1e3 * r.planning_time,
      1e3 * r.simplification_time, 1e3 * r.revalidation_time);
}

TEST(EdgePlanner, ShorteningNeverLengthensAndPathsStayValidOverSeeds) {
  auto validator = blockScene();
  constraints::ValidatorData data(*validator);
  EdgePlannerSettings settings;
  EdgePlanner planner(validator, settings);
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const EdgeResult r = planner.plan(blockStart(), blockGoal(), kIdentity, seed);
    ASSERT_EQ(r.status, EdgeStatus::kSolved) << "seed " << seed << ": " << toString(r.status);
    EXPECT_LE(r.joint_path_length, r.raw_joint_path_length + 1e-9) << "seed " << seed;
    EXPECT_TRUE(validatePath(*validator, data, r.waypoints, kIdentity, settings.revalidation_step))
        << "seed " << seed;
  }
}

TEST(EdgePlanner, UnshortenedPathWhenSimplificationIsOff) {
  auto validator = blockScene();
  EdgePlannerSettings settings;
  settings.shorten = false;
  EdgePlanner planner(validator, settings);
  const EdgeResult r = planner.plan(blockStart(), blockGoal(), kIdentity, 3);
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.waypoints.size(), r.raw_waypoints);
  EXPECT_NEAR(r.joint_path_length, r.raw_joint_path_length, 1e-12);
  EXPECT_EQ(r.simplification_time < 1e-3, true);
}

TEST(EdgePlanner, NeverReturnsAPathThatFailsDenseRevalidation) {
  // Coarse OMPL motion checks (0.8 rad) step over the thin post; dense re-validation must catch
  // it: every solved edge is valid at the re-validation step, failures are statuses.
  auto validator = motion_testing::makeValidator(
      motion_testing::planarArm(),
      {motion_testing::boxObstacle("block", {0.3, 0.3, 0.3}, {1.5, 0, 0}),
       motion_testing::boxObstacle("thin", {0.02, 0.02, 0.3}, {0.0, 1.2, 0})});
  constraints::ValidatorData data(*validator);
  EdgePlannerSettings settings;
  settings.motion_resolution = 0.8;
  settings.range = 1.5;
  settings.try_direct = false;
  EdgePlanner planner(validator, settings);
  int solved = 0, failed = 0, fallback = 0;
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    const EdgeResult r = planner.plan(blockStart(), blockGoal(), kIdentity, seed);
    if (r.solved()) {
      ++solved;
      if (!r.simplified) ++fallback;
      EXPECT_TRUE(
          validatePath(*validator, data, r.waypoints, kIdentity, settings.revalidation_step))
          << "seed " << seed;
    } else {
      ++failed;
      EXPECT_EQ(r.status, EdgeStatus::kRevalidationFailed) << "seed " << seed;
    }
  }
  std::printf("coarse checks: %d solved (%d unshortened fallbacks), %d re-validation failures\n",
              solved, fallback, failed);
  EXPECT_GT(solved, 0);
}

TEST(EdgePlanner, NarrowPassageOverSeeds) {
  auto validator = motion_testing::narrowScene();
  constraints::ValidatorData data(*validator);
  EdgePlannerSettings settings;
  EdgePlanner planner(validator, settings);
  double raw = 0.0, shortened = 0.0, plan = 0.0, simplify = 0.0;
  const int n = 20;
  for (std::uint64_t seed = 0; seed < n; ++seed) {
    const EdgeResult r = planner.plan(blockStart(), blockGoal(), kIdentity, seed);
    ASSERT_EQ(r.status, EdgeStatus::kSolved) << "seed " << seed << ": " << toString(r.status);
    EXPECT_TRUE(r.simplified);
    EXPECT_LE(r.joint_path_length, r.raw_joint_path_length + 1e-9);
    EXPECT_TRUE(validatePath(*validator, data, r.waypoints, kIdentity, settings.revalidation_step));
    raw += r.raw_joint_path_length;
    shortened += r.joint_path_length;
    plan += r.planning_time;
    simplify += r.simplification_time;
  }
  std::printf(
      "narrow scene, %d seeds: mean joint length %.3f -> %.3f rad, plan %.2f ms, "
      "shorten %.2f ms\n",
      n, raw / n, shortened / n, 1e3 * plan / n, 1e3 * simplify / n);
  EXPECT_LT(shortened, 0.8 * raw);
}

TEST(EdgePlanner, DirectSegmentWhenFree) {
  auto validator = blockScene();
  EdgePlanner planner(validator);
  const Eigen::VectorXd a = Eigen::Vector3d(-1.2, 0.0, 0.0);
  const Eigen::VectorXd b = Eigen::Vector3d(-0.6, 0.5, -0.5);
  const EdgeResult r = planner.plan(a, b, kIdentity, 1);
  ASSERT_TRUE(r.solved());
  EXPECT_TRUE(r.direct);
  ASSERT_EQ(r.waypoints.size(), 2U);
  EXPECT_EQ(r.waypoints[0], a);
  EXPECT_EQ(r.waypoints[1], b);
  EXPECT_EQ(r.samples, 0U);
  const EdgeResult same = planner.plan(a, a, kIdentity, 1);
  ASSERT_TRUE(same.solved());
  EXPECT_EQ(same.joint_path_length, 0.0);
  EXPECT_EQ(same.tool_path_length, 0.0);
}

TEST(EdgePlanner, PlansWithTheBasePose) {
  // The obstacle sits in the world; moving the base 3 m along +y moves it out of reach.
  auto validator = blockScene();
  EdgePlanner planner(validator);
  const Eigen::Isometry3d X_WB(Eigen::Translation3d(0.0, 3.0, 0.0));
  const EdgeResult r = planner.plan(blockStart(), blockGoal(), X_WB, 1);
  ASSERT_TRUE(r.solved());
  EXPECT_TRUE(r.direct);
}

TEST(EdgePlanner, InvalidStartAndGoalAreStatuses) {
  auto validator = blockScene();
  EdgePlanner planner(validator);
  const Eigen::VectorXd colliding = Eigen::Vector3d::Zero();
  EdgeResult r = planner.plan(colliding, blockGoal(), kIdentity, 1);
  EXPECT_EQ(r.status, EdgeStatus::kInvalidStart);
  EXPECT_EQ(r.endpoint, Validity::kEnvironmentCollision);
  EXPECT_TRUE(r.waypoints.empty());
  r = planner.plan(blockStart(), colliding, kIdentity, 1);
  EXPECT_EQ(r.status, EdgeStatus::kInvalidGoal);
  EXPECT_EQ(r.endpoint, Validity::kEnvironmentCollision);
  r = planner.plan(blockStart(), Eigen::Vector3d(3.0, 0.0, 0.0), kIdentity, 1);
  EXPECT_EQ(r.status, EdgeStatus::kInvalidGoal);
  EXPECT_EQ(r.endpoint, Validity::kJointLimits);
  EXPECT_STREQ(toString(EdgeStatus::kInvalidGoal), "invalid goal");
}

TEST(EdgePlanner, DisconnectedGoalTimesOutWithinTheLimit) {
  auto validator = motion_testing::fenceScene();
  constraints::ValidatorData data(*validator);
  ASSERT_TRUE(validator->isValid(data, blockStart(), kIdentity));
  ASSERT_TRUE(validator->isValid(data, blockGoal(), kIdentity));
  EdgePlannerSettings settings;
  settings.time_limit = 0.2;
  EdgePlanner planner(validator, settings);
  const EdgeResult r = planner.plan(blockStart(), blockGoal(), kIdentity, 5);
  EXPECT_EQ(r.status, EdgeStatus::kTimeout) << toString(r.status);
  EXPECT_TRUE(r.waypoints.empty());
  EXPECT_GE(r.planning_time, 0.2);
  EXPECT_LT(r.planning_time, 0.5);
  EXPECT_GT(r.samples, 10U);
}

TEST(EdgePlanner, SampleLimitIsDeterministic) {
  auto validator = motion_testing::fenceScene();
  EdgePlannerSettings settings;
  settings.time_limit = 30.0;
  settings.max_samples = 300;
  EdgePlanner planner(validator, settings);
  const EdgeResult a = planner.plan(blockStart(), blockGoal(), kIdentity, 5);
  const EdgeResult b = planner.plan(blockStart(), blockGoal(), kIdentity, 5);
  EXPECT_EQ(a.status, EdgeStatus::kSampleLimit);
  EXPECT_EQ(a.samples, 300U);
  EXPECT_EQ(a.validity_checks, b.validity_checks);
}

EdgeResult planNarrow(std::uint64_t seed) {
  EdgePlanner planner(motion_testing::narrowScene());
  return planner.plan(blockStart(), blockGoal(), kIdentity, seed);
}

TEST(EdgePlanner, SameSeedSamePathAcrossThreadsAndHistory) {
  const std::uint64_t seed = 42;
  const EdgeResult reference = planNarrow(seed);
  ASSERT_TRUE(reference.solved());

  // Concurrently, each thread with its own planner that first plans other edges.
  std::vector<EdgeResult> results(4);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < results.size(); ++t) {
    threads.emplace_back([t, seed, &results] {
      EdgePlanner planner(motion_testing::narrowScene());
      for (std::uint64_t other = 0; other < t; ++other) {
        planner.plan(blockStart(), blockGoal(), kIdentity, 1000 + other);
      }
      results[t] = planner.plan(blockStart(), blockGoal(), kIdentity, seed);
    });
  }
  for (std::thread& th : threads) th.join();
  for (const EdgeResult& r : results) {
    ASSERT_TRUE(r.solved());
    EXPECT_TRUE(samePath(r.waypoints, reference.waypoints));
    EXPECT_EQ(r.samples, reference.samples);
    EXPECT_EQ(r.validity_checks, reference.validity_checks);
    EXPECT_EQ(r.motion_checks, reference.motion_checks);
    EXPECT_EQ(r.tool_path_length, reference.tool_path_length);
  }

  // Sequentially on one planner, after other seeds.
  EdgePlanner planner(motion_testing::narrowScene());
  planner.plan(blockStart(), blockGoal(), kIdentity, 9);
  const EdgeResult again = planner.plan(blockStart(), blockGoal(), kIdentity, seed);
  EXPECT_TRUE(samePath(again.waypoints, reference.waypoints));

  // Other seeds explore differently.
  int distinct = 0;
  for (std::uint64_t s = 1; s <= 4; ++s) {
    distinct += samePath(planner.plan(blockStart(), blockGoal(), kIdentity, s).waypoints,
                         reference.waypoints)
                    ? 0
                    : 1;
  }
  EXPECT_GT(distinct, 0);
}

TEST(EdgePlanner, RejectsBadInput) {
  auto validator = blockScene();
  EdgePlannerSettings bad;
  bad.time_limit = 0.0;
  EXPECT_THROW(EdgePlanner(validator, bad), InvalidArgument);
  bad = {};
  bad.revalidation_step = -1.0;
  EXPECT_THROW(EdgePlanner(validator, bad), InvalidArgument);
  bad = {};
  bad.motion_resolution = -0.1;
  EXPECT_THROW(EdgePlanner(validator, bad), InvalidArgument);
  EXPECT_THROW(EdgePlanner(nullptr), InvalidArgument);
  EdgePlanner planner(validator);
  EXPECT_THROW(planner.plan(Eigen::Vector2d(0, 0), blockGoal(), kIdentity, 1), InvalidArgument);
  EXPECT_THROW(planner.plan(blockStart(), Eigen::Vector3d(NAN, 0, 0), kIdentity, 1),
               InvalidArgument);
}

TEST(EdgePlanner, PandaAroundAWall) {
  const auto models = motion_testing::modelsDir(std::filesystem::path(PLACECOVER_SOURCE_DIR) /
                                                ".." / "shared" / "models");
  if (models.empty()) {
    std::fprintf(stderr, "SKIPPED: Panda model missing (set PLACECOVER_MODELS_DIR)\n");
    GTEST_SKIP() << "models dir missing";
  }
  auto validator = motion_testing::pandaScene(models);
  constraints::ValidatorData data(*validator);
  EdgePlannerSettings settings;
  settings.time_limit = 5.0;
  EdgePlanner planner(validator, settings);
  const Eigen::VectorXd a = motion_testing::pandaLeft();
  const Eigen::VectorXd b = motion_testing::pandaRight();
  ASSERT_EQ(validator->check(data, a, kIdentity), Validity::kValid);
  ASSERT_EQ(validator->check(data, b, kIdentity), Validity::kValid);
  ASSERT_FALSE(validatePath(*validator, data, {a, b}, kIdentity, settings.revalidation_step));
  const EdgeResult r = planner.plan(a, b, kIdentity, 11);
  ASSERT_TRUE(r.solved()) << toString(r.status);
  EXPECT_TRUE(validatePath(*validator, data, r.waypoints, kIdentity, settings.revalidation_step));
  EXPECT_LE(r.joint_path_length, r.raw_joint_path_length + 1e-9);
  const EdgeResult again = planner.plan(a, b, kIdentity, 11);
  EXPECT_TRUE(samePath(again.waypoints, r.waypoints));
  std::printf(
      "panda wall: %zu raw -> %zu waypoints, joint %.3f -> %.3f rad, tool %.3f m, "
      "%llu samples, plan %.2f ms, simplify %.2f ms, revalidate %.2f ms\n",
      r.raw_waypoints, r.waypoints.size(), r.raw_joint_path_length, r.joint_path_length,
      r.tool_path_length, static_cast<unsigned long long>(r.samples), 1e3 * r.planning_time,
      1e3 * r.simplification_time, 1e3 * r.revalidation_time);
}

}  // namespace
}  // namespace placecover::motion
