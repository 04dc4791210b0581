// Queries (single, batched, world frame), direction sets, slices and pictures, the cache.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "../support/temp_dir.hpp"
#include "placecover/core/error.hpp"
#include "placecover/core/rng.hpp"
#include "placecover/reachability/map_cache.hpp"
#include "placecover/reachability/map_file.hpp"
#include "placecover/reachability/map_slice.hpp"
#include "reach_test_util.hpp"

namespace placecover::reachability {
namespace {

const ReachabilityMap& armMap() {
  static const ReachabilityMap map = buildMap(*testing::planarArm(), testing::quickSettings(60000));
  return map;
}

std::vector<Eigen::Vector3d> randomPoints(int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < n; ++i) {
    p.emplace_back(rng.uniform(-1.2, 1.2), rng.uniform(-1.2, 1.2), rng.uniform(-0.05, 0.1));
  }
  return p;
}

TEST(DirectionSet, FibonacciDirectionsAreUnitAndSpread) {
  const DirectionSet dirs(48);
  ASSERT_EQ(dirs.size(), 48);
  double min_angle = 10.0;
  for (int i = 0; i < dirs.size(); ++i) {
    EXPECT_NEAR(dirs[i].norm(), 1.0, 1e-12);
    EXPECT_EQ(dirs.nearest(dirs[i]), i);
    EXPECT_EQ(dirs.nearest(3.0 * dirs[i]), i);
    for (int j = 0; j < i; ++j) min_angle = std::min(min_angle, std::acos(dirs[i].dot(dirs[j])));
  }
  EXPECT_GT(min_angle, 0.35);
  EXPECT_NEAR(dirs.binRadius(), std::acos(1.0 - 2.0 / 48.0), 1e-12);
  EXPECT_THROW(DirectionSet(0), InvalidArgument);
  EXPECT_THROW(DirectionSet(kMaxDirections + 1), InvalidArgument);
}

TEST(DirectionSet, TableLookupEqualsExhaustiveSearch) {
  Rng rng(11);
  for (int n : {1, 2, 7, 32, 48, 64, 100, kMaxDirections}) {
    const DirectionSet dirs(n);
    for (int i = 0; i < 20000; ++i) {
      const Eigen::Vector3d d(rng.normal(), rng.normal(), rng.normal());
      ASSERT_EQ(dirs.nearest(d), dirs.nearestExhaustive(d)) << n << " dirs, d " << d.transpose();
    }
    // Cube-map face and cell boundaries, axes, bin centres.
    for (int i = 0; i < 2000; ++i) {
      const double a = rng.uniform(-1.0, 1.0), b = std::round(rng.uniform(-16, 16)) / 16.0;
      for (const Eigen::Vector3d& d :
           {Eigen::Vector3d(1, a, b), Eigen::Vector3d(-a, -1, b), Eigen::Vector3d(b, a, 1),
            Eigen::Vector3d(1, 1, a), Eigen::Vector3d(a, -1, -1)}) {
        ASSERT_EQ(dirs.nearest(d), dirs.nearestExhaustive(d)) << n << " dirs, d " << d.transpose();
      }
    }
    for (int i = 0; i < n; ++i) ASSERT_EQ(dirs.nearest(dirs[i]), i);
  }
  const DirectionSet dirs(48);
  EXPECT_EQ(dirs.nearest(Eigen::Vector3d::Zero()), 0);
  EXPECT_EQ(dirs.nearest(Eigen::Vector3d(std::nan(""), 1, 0)), 0);
  EXPECT_EQ(dirs.nearest(Eigen::Vector3d(INFINITY, 1, 0)), 0);
}

TEST(MapQuery, EmptyMapAnswersZero) {
  const ReachabilityMap empty;
  EXPECT_EQ(empty.quality(Eigen::Vector3d::Zero()), 0.0F);
  EXPECT_EQ(empty.numFilled(), 0U);
}

TEST(MapQuery, BatchedEqualsSingle) {
  const ReachabilityMap& map = armMap();
  const auto p = randomPoints(3000, 1);
  std::vector<Eigen::Vector3d> d;
  Rng rng(2);
  for (std::size_t i = 0; i < p.size(); ++i) d.emplace_back(rng.normal(), rng.normal(), 0.1);
  std::vector<float> q(p.size()), qd(p.size());
  map.quality(p, q);
  map.quality(p, d, qd);
  int reached = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_EQ(q[i], map.quality(p[i]));
    ASSERT_EQ(qd[i], map.quality(p[i], d[i]));
    reached += q[i] > 0.0F ? 1 : 0;
  }
  EXPECT_GT(reached, 500);
  std::vector<float> wrong(3);
  EXPECT_THROW(map.quality(p, wrong), InvalidArgument);
}

TEST(MapQuery, ConeQueryIsTheBestBinWithinTheAngle) {
  const auto cm = testing::collisionOf(testing::spatialArm());
  const ReachabilityMap map = buildMap(*cm, testing::quickSettings(20000));
  const DirectionSet& dirs = map.directions();
  Rng rng(4);
  const Eigen::Vector3d lo = map.grid().minCorner(), hi = map.grid().maxCorner();
  int checked = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d p(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()),
                            rng.uniform(lo.z(), hi.z()));
    const Eigen::Vector3d d(rng.normal(), rng.normal(), rng.normal());
    const double angle = rng.uniform(0.0, 1.0);
    const std::int64_t v = map.voxelIndex(p);
    if (v < 0 || map.positionCodes()[static_cast<std::size_t>(v)] == 0) {
      ASSERT_EQ(map.quality(p, d, angle), 0.0F);
      continue;
    }
    // Reference: the nearest bin, and every bin within the angle.
    float expected = map.quality(p, d);
    for (int b = 0; b < dirs.size(); ++b) {
      if (std::acos(std::clamp(dirs[b].dot(d.normalized()), -1.0, 1.0)) <= angle - 1e-9) {
        expected = std::max(expected, map.quality(p, dirs[b]));
      }
    }
    ASSERT_EQ(map.quality(p, d, angle), expected);
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(MapQuery, WorldFrameHelpersTransformByTheBasePose) {
  const ReachabilityMap& map = armMap();
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_WB.translation() = Eigen::Vector3d(3.0, -2.0, 0.5);
  const auto p_B = randomPoints(2000, 5);
  std::vector<Eigen::Vector3d> p_W, d_W, d_B;
  Rng rng(6);
  for (const auto& p : p_B) {
    p_W.push_back(X_WB * p);
    d_B.emplace_back(rng.normal(), rng.normal(), rng.normal());
    d_W.push_back(X_WB.linear() * d_B.back());
  }
  std::vector<float> q(p_W.size()), qd(p_W.size());
  map.qualityWorld(X_WB, p_W, q);
  map.qualityWorld(X_WB, p_W, d_W, qd);
  int mismatches = 0;
  for (std::size_t i = 0; i < p_B.size(); ++i) {
    // Round-off of the transform can move a point across a voxel face: allow a few.
    mismatches += q[i] != map.quality(p_B[i]) ? 1 : 0;
    mismatches += qd[i] != map.quality(p_B[i], d_B[i]) ? 1 : 0;
    EXPECT_EQ(q[i], map.qualityWorld(X_WB, p_W[i]));
  }
  EXPECT_LE(mismatches, 4);
}

TEST(MapQuery, HistogramCountsEveryReachedVoxel) {
  const ReachabilityMap& map = armMap();
  const auto h = map.histogram(10);
  std::uint64_t sum = 0;
  for (auto c : h) sum += c;
  EXPECT_EQ(sum, map.numFilled());
  EXPECT_GT(h.back(), 0U);
  EXPECT_GT(map.memoryBytes(), map.positionCodes().size());
}

TEST(MapSlice, CutAndPictures) {
  const ReachabilityMap& map = armMap();
  const MapSlice s = sliceMap(map, SliceAxis::kZ, 0.01);
  EXPECT_EQ(s.width, map.grid().dims.x());
  EXPECT_EQ(s.height, map.grid().dims.y());
  EXPECT_EQ(s.filled, map.numFilled());
  EXPECT_THROW(sliceMap(map, SliceAxis::kZ, 2.0), InvalidArgument);
  const MapSlice sx = sliceMap(map, SliceAxis::kX, 0.5);
  EXPECT_EQ(sx.width, map.grid().dims.y());
  EXPECT_EQ(sx.height, 1);
  EXPECT_GT(sx.filled, 0U);
  testing::TempDir dir;
  writeSliceImage(dir.path() / "cut.svg", s);
  writeSliceImage(dir.path() / "cut.png", s);
  std::ifstream svg(dir.path() / "cut.svg");
  const std::string text((std::istreambuf_iterator<char>(svg)), {});
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
  std::ifstream png(dir.path() / "cut.png", std::ios::binary);
  const std::string bin((std::istreambuf_iterator<char>(png)), {});
  EXPECT_EQ(bin.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_THROW(writeSliceImage(dir.path() / "cut.jpg", s), InvalidArgument);
  EXPECT_EQ(parseSliceAxis("y"), SliceAxis::kY);
  EXPECT_THROW(parseSliceAxis("w"), InvalidArgument);
}

TEST(MapSlice, JetColours) {
  EXPECT_EQ(qualityColor(0.0F), (std::array<std::uint8_t, 3>{0, 0, 128}));
  EXPECT_EQ(qualityColor(1.0F), (std::array<std::uint8_t, 3>{128, 0, 0}));
  EXPECT_EQ(qualityColor(0.5F), (std::array<std::uint8_t, 3>{128, 255, 128}));
}

TEST(MapCache, BuildsOnceThenLoads) {
  testing::TempDir dir;
  CacheSettings cache;
  cache.dir = dir.path();
  const auto cm = testing::planarArm();
  const BuildSettings s = testing::quickSettings(5000);
  const CachedMap first = loadOrBuildMap(*cm, s, cache);
  EXPECT_FALSE(first.from_cache);
  EXPECT_TRUE(std::filesystem::exists(first.file));
  EXPECT_EQ(first.file.parent_path(), dir.path());
  const CachedMap second = loadOrBuildMap(*cm, s, cache);
  EXPECT_TRUE(second.from_cache);
  EXPECT_EQ(serializeMap(*first.map), serializeMap(*second.map));
  BuildSettings more = s;
  more.samples = 6000;
  EXPECT_NE(cacheFile(*cm, more, cache), first.file);
  EXPECT_FALSE(loadOrBuildMap(*cm, more, cache).from_cache);
  dir.write(first.file.filename().string(), "garbage");
  const CachedMap rebuilt = loadOrBuildMap(*cm, s, cache);
  EXPECT_FALSE(rebuilt.from_cache);
  EXPECT_EQ(serializeMap(*rebuilt.map), serializeMap(*first.map));
  EXPECT_TRUE(loadOrBuildMap(*cm, s, cache).from_cache);
}

}  // namespace
}  // namespace placecover::reachability
