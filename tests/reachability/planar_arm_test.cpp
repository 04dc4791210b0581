// The planar 2R arm against its analytic workspace: the annulus |l1 - l2| <= r <= l1 + l2, and
// the manipulability |l1 l2 sin q2|, a function of r alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "placecover/core/error.hpp"
#include "placecover/core/rng.hpp"
#include "placecover/reachability/map_build.hpp"
#include "placecover/robot/ik.hpp"
#include "reach_test_util.hpp"

namespace placecover::reachability {
namespace {

using testing::kL1;
using testing::kL2;

// Distance range from the origin of the axis-aligned square [x0, x0 + h] x [y0, y0 + h].
std::pair<double, double> distanceRange(double x0, double y0, double h) {
  const double cx = std::clamp(0.0, x0, x0 + h);
  const double cy = std::clamp(0.0, y0, y0 + h);
  const double fx = std::max(std::abs(x0), std::abs(x0 + h));
  const double fy = std::max(std::abs(y0), std::abs(y0 + h));
  return {std::hypot(cx, cy), std::hypot(fx, fy)};
}

// Largest |sin q2| over reach distances in [r0, r1] (clipped to the annulus), i.e. the largest
// normalised manipulability in a voxel with that distance range.
double analyticMaxQuality(double r0, double r1) {
  const double lo = std::max(r0, std::abs(kL1 - kL2));
  const double hi = std::min(r1, kL1 + kL2);
  const double r = std::clamp(std::sqrt(kL1 * kL1 + kL2 * kL2), lo, hi);
  const double c = (r * r - kL1 * kL1 - kL2 * kL2) / (2.0 * kL1 * kL2);
  return std::sqrt(std::max(0.0, 1.0 - c * c));
}

class PlanarArmTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    cm_ = testing::planarArm();
    BuildSettings s = testing::quickSettings(300000);
    s.manipulability.penalize_joint_limits = false;
    map_ = new ReachabilityMap(buildMap(*cm_, s, {}, &report_));
  }
  static void TearDownTestSuite() {
    delete map_;
    cm_.reset();
  }
  static std::shared_ptr<const collision::CollisionModel> cm_;
  static ReachabilityMap* map_;
  static BuildReport report_;
};
std::shared_ptr<const collision::CollisionModel> PlanarArmTest::cm_;
ReachabilityMap* PlanarArmTest::map_ = nullptr;
BuildReport PlanarArmTest::report_;

TEST_F(PlanarArmTest, GridIsOneLayerAroundTheAnnulus) {
  const GridSpec& g = map_->grid();
  EXPECT_EQ(g.dims.z(), 1);
  EXPECT_EQ(g.min_key.z(), 0);
  EXPECT_NEAR(g.minCorner().x(), -1.0, 0.051);
  EXPECT_NEAR(g.maxCorner().y(), 1.0, 0.051);
  EXPECT_EQ(report_.valid_samples, 300000U);
  EXPECT_EQ(report_.self_colliding + report_.limit_violating + report_.out_of_range, 0U);
  EXPECT_NEAR(map_->metadata().max_manipulability, kL1 * kL2, 1e-4);
}

TEST_F(PlanarArmTest, NoVoxelOutsideTheAnnulus) {
  const double h = map_->grid().resolution;
  for (std::size_t v = 0; v < map_->positionCodes().size(); ++v) {
    if (map_->positionCodes()[v] == 0) continue;
    const Eigen::Vector3d c = map_->voxelCenter(v);
    const auto [r0, r1] = distanceRange(c.x() - h / 2, c.y() - h / 2, h);
    EXPECT_LE(r0, kL1 + kL2 + 1e-9) << "voxel at " << c.transpose();
    EXPECT_GE(r1, std::abs(kL1 - kL2) - 1e-9) << "voxel at " << c.transpose();
  }
}

TEST_F(PlanarArmTest, EveryVoxelInsideTheAnnulusIsReached) {
  const double h = map_->grid().resolution;
  int inside = 0, reached = 0;
  for (int i = -25; i < 25; ++i) {
    for (int j = -25; j < 25; ++j) {
      const auto [r0, r1] = distanceRange(i * h, j * h, h);
      if (r0 < std::abs(kL1 - kL2) || r1 > kL1 + kL2) continue;
      ++inside;
      reached += map_->reached({(i + 0.5) * h, (j + 0.5) * h, 0.0}) ? 1 : 0;
    }
  }
  EXPECT_GT(inside, 1000);
  EXPECT_GE(reached, inside * 998 / 1000) << reached << " of " << inside;
}

TEST_F(PlanarArmTest, QualityMatchesTheAnalyticManipulability) {
  const double h = map_->grid().resolution;
  double sum_err = 0.0;
  int n = 0;
  for (std::size_t v = 0; v < map_->positionCodes().size(); ++v) {
    if (map_->positionCodes()[v] == 0) continue;
    const Eigen::Vector3d c = map_->voxelCenter(v);
    const auto [r0, r1] = distanceRange(c.x() - h / 2, c.y() - h / 2, h);
    const double expected = analyticMaxQuality(r0, r1);
    const double q = map_->quality(c);
    EXPECT_LE(q, expected + 0.01) << "voxel at " << c.transpose();
    EXPECT_GE(q, expected - 0.1) << "voxel at " << c.transpose();
    sum_err += std::abs(q - expected);
    ++n;
  }
  EXPECT_LT(sum_err / n, 0.01);
}

TEST_F(PlanarArmTest, DirectionBinsHoldTheToolAxis) {
  const robot::RobotModel& model = cm_->robot();
  robot::RobotData data(model);
  Rng rng(99);
  Eigen::VectorXd q;
  int hits = 0;
  constexpr int kN = 2000;
  for (int i = 0; i < kN; ++i) {
    robot::randomConfiguration(model, rng, q);
    robot::forwardKinematics(model, data, q);
    const Eigen::Vector3d p = data.X_BT.translation();
    const Eigen::Vector3d axis = data.X_BT.linear() * model.tool().axis_T;
    hits += map_->quality(p, axis) > 0.0F ? 1 : 0;
    EXPECT_EQ(map_->quality(p, Eigen::Vector3d::UnitZ()), 0.0F);
    EXPECT_LE(map_->quality(p, axis), map_->quality(p));
    EXPECT_EQ(map_->quality(p, Eigen::Vector3d::UnitZ(), 3.2), map_->quality(p));
  }
  EXPECT_GE(hits, kN * 99 / 100);
}

TEST_F(PlanarArmTest, GrowthReportIsMonotone) {
  const auto& g = map_->metadata().growth;
  ASSERT_GE(g.size(), 10U);
  EXPECT_EQ(g.size(), report_.checkpoint_seconds.size());
  for (std::size_t i = 1; i < g.size(); ++i) {
    EXPECT_GT(g[i].samples, g[i - 1].samples);
    EXPECT_GE(g[i].filled_voxels, g[i - 1].filled_voxels);
  }
  EXPECT_EQ(g.back().samples, 300000U);
  EXPECT_EQ(g.back().filled_voxels, map_->numFilled());
  EXPECT_GE(report_.checkpointReaching(0.99), 0);
  const int k = report_.checkpointReaching(1.0);
  ASSERT_GE(k, 0);
  EXPECT_EQ(g[static_cast<std::size_t>(k)].filled_voxels, g.back().filled_voxels);
  if (k > 0) {
    EXPECT_LT(g[static_cast<std::size_t>(k) - 1].filled_voxels, g.back().filled_voxels);
  }
}

TEST(PlanarArmBuild, JointLimitPenaltyChangesQualityNotCoverage) {
  auto cm = testing::collisionOf(testing::planar2R(kL1, kL2, 1.0));
  BuildSettings s = testing::quickSettings(50000);
  const ReachabilityMap with = buildMap(*cm, s);
  s.manipulability.penalize_joint_limits = false;
  const ReachabilityMap without = buildMap(*cm, s);
  EXPECT_EQ(with.numFilled(), without.numFilled());
  EXPECT_NE(with.positionCodes(), without.positionCodes());
  EXPECT_NE(mapHash(*cm, s), with.metadata().map_hash);
}

TEST(PlanarArmBuild, RejectsBadSettings) {
  auto cm = testing::planarArm();
  BuildSettings s = testing::quickSettings(100);
  s.resolution = 0.0;
  EXPECT_THROW(buildMap(*cm, s), InvalidArgument);
  s = testing::quickSettings(0);
  EXPECT_THROW(buildMap(*cm, s), InvalidArgument);
  s = testing::quickSettings(100);
  s.num_directions = 0;
  EXPECT_THROW(buildMap(*cm, s), InvalidArgument);
}

}  // namespace
}  // namespace placecover::reachability
