// The map file: determinism across thread counts, round trip, every corruption kind, the hash.
#include "placecover/reachability/map_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>

#include "../support/temp_dir.hpp"
#include "placecover/core/error.hpp"
#include "placecover/core/rng.hpp"
#include "reach_test_util.hpp"

namespace placecover::reachability {
namespace {

using ::testing::HasSubstr;

const ReachabilityMap& spatialMap() {
  static const auto cm = testing::collisionOf(testing::spatialArm());
  static const ReachabilityMap map = buildMap(*cm, testing::quickSettings(40000));
  return map;
}

TEST(MapDeterminism, SameBytesAtOneAndTwoThreads) {
  const auto cm = testing::collisionOf(testing::spatialArm());
  BuildSettings s = testing::quickSettings(30001, 1);
  const std::string one = serializeMap(buildMap(*cm, s));
  s.threads = 2;
  const std::string two = serializeMap(buildMap(*cm, s));
  EXPECT_EQ(one, two);
  s.seed = 8;
  EXPECT_NE(one, serializeMap(buildMap(*cm, s)));
}

TEST(MapFile, RoundTripKeepsEverything) {
  testing::TempDir dir;
  const ReachabilityMap& map = spatialMap();
  const auto path = dir.path() / "sub" / "spatial.pcrm";
  saveMap(path, map);
  const ReachabilityMap back = loadMap(path, map.metadata().map_hash);
  EXPECT_EQ(serializeMap(back), serializeMap(map));
  EXPECT_EQ(back.metadata().robot_name, "spatial");
  EXPECT_EQ(back.metadata().samples, 40000U);
  EXPECT_EQ(back.metadata().seed, 7U);
  EXPECT_EQ(back.metadata().growth.size(), map.metadata().growth.size());
  EXPECT_EQ(back.grid().min_key, map.grid().min_key);
  EXPECT_EQ(back.grid().dims, map.grid().dims);
  EXPECT_EQ(back.numFilled(), map.numFilled());
  EXPECT_DOUBLE_EQ(back.metadata().max_manipulability, map.metadata().max_manipulability);
  Rng rng(3);
  const Eigen::Vector3d lo = map.grid().minCorner(), hi = map.grid().maxCorner();
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Vector3d p(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()),
                            rng.uniform(lo.z(), hi.z()));
    const Eigen::Vector3d d(rng.normal(), rng.normal(), rng.normal());
    ASSERT_EQ(back.quality(p), map.quality(p));
    ASSERT_EQ(back.quality(p, d), map.quality(p, d));
  }
}

class CorruptFile : public ::testing::Test {
 protected:
  void SetUp() override { bytes_ = serializeMap(spatialMap()); }
  // Writes @p bytes and returns the message loading them throws ("" when none).
  std::string loadError(const std::string& bytes, std::optional<std::uint64_t> hash = {}) {
    const auto path = dir_.write("bad.pcrm", bytes);
    try {
      loadMap(path, hash);
    } catch (const ParseError& e) {
      const std::string msg = e.what();
      EXPECT_THAT(msg, HasSubstr(path.string()));
      EXPECT_EQ(msg.find('\n'), std::string::npos);
      return msg;
    }
    return "";
  }
  testing::TempDir dir_;
  std::string bytes_;
};

TEST_F(CorruptFile, Truncated) {
  EXPECT_THAT(loadError(bytes_.substr(0, bytes_.size() - 1)), HasSubstr("truncated file"));
  EXPECT_THAT(loadError(bytes_.substr(0, bytes_.size() / 2)), HasSubstr("truncated file"));
  EXPECT_THAT(loadError(bytes_.substr(0, 30)), HasSubstr("truncated file"));
  EXPECT_THAT(loadError(bytes_.substr(0, 4)), HasSubstr("bad magic"));
  EXPECT_THAT(loadError(""), HasSubstr("bad magic"));
}

TEST_F(CorruptFile, FlippedPayloadByte) {
  std::string b = bytes_;
  b[b.size() - 20] = static_cast<char>(b[b.size() - 20] ^ 0x10);
  EXPECT_THAT(loadError(b), HasSubstr("checksum mismatch"));
  b = bytes_;
  b[40] = static_cast<char>(b[40] ^ 0x01);  // in the header
  EXPECT_THAT(loadError(b), HasSubstr("checksum mismatch"));
  b = bytes_;
  b.back() = static_cast<char>(b.back() ^ 0x01);  // the checksum itself
  EXPECT_THAT(loadError(b), HasSubstr("checksum mismatch"));
  EXPECT_THAT(loadError(bytes_ + "x"), HasSubstr("unexpected bytes"));
}

TEST_F(CorruptFile, WrongMagic) {
  std::string b = bytes_;
  b[0] = 'X';
  EXPECT_THAT(loadError(b), HasSubstr("not a placecover reachability map (bad magic)"));
}

TEST_F(CorruptFile, WrongVersion) {
  std::string b = bytes_;
  const std::uint32_t v = 99;
  std::memcpy(b.data() + 8, &v, sizeof(v));
  EXPECT_THAT(loadError(b), HasSubstr("unsupported format version 99"));
}

TEST_F(CorruptFile, WrongRobotHash) {
  const std::uint64_t hash = spatialMap().metadata().map_hash;
  EXPECT_EQ(loadError(bytes_, hash), "");
  EXPECT_THAT(loadError(bytes_, hash ^ 1U), HasSubstr("does not match the expected"));
}

TEST_F(CorruptFile, MissingFile) {
  try {
    loadMap(dir_.path() / "absent.pcrm");
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot open"));
  }
}

TEST(MapHash, ChangesWithEverythingTheMapDependsOn) {
  const BuildSettings s = testing::quickSettings(1000);
  const auto base = testing::collisionOf(testing::planar2R(0.6, 0.4));
  const std::uint64_t h = mapHash(*base, s);
  EXPECT_EQ(h, mapHash(*testing::collisionOf(testing::planar2R(0.6, 0.4)), s));

  robot::RobotDescription limit = testing::planar2R(0.6, 0.4);
  limit.joints[1].upper = 2.0;
  EXPECT_NE(h, mapHash(*testing::collisionOf(limit), s));

  robot::RobotDescription tool = testing::planar2R(0.6, 0.4);
  tool.X_LT.translation() = Eigen::Vector3d(0.01, 0.0, 0.0);
  EXPECT_NE(h, mapHash(*testing::collisionOf(tool), s));

  BuildSettings other = s;
  other.resolution = 0.1;
  EXPECT_NE(h, mapHash(*base, other));
  other = s;
  other.num_directions = 32;
  EXPECT_NE(h, mapHash(*base, other));
  other = s;
  other.manipulability.penalize_joint_limits = false;
  EXPECT_NE(h, mapHash(*base, other));
  other = s;
  other.samples = 5;
  other.seed = 99;
  other.threads = 1;
  EXPECT_EQ(h, mapHash(*base, other));
  // Leaving continuous joints out of the penalty changes nothing on a robot without one: the
  // same key (the same cached file).
  other = s;
  other.manipulability.continuous_free = true;
  EXPECT_EQ(h, mapHash(*base, other));
}

// A robot with a continuous planning joint: the map with continuous joints left out of the
// joint-limit penalty (algorithm.continuous_joints: wrap) has a key and qualities of its own, the
// same reached voxels, and its file keeps the setting; without the penalty the setting is moot.
TEST(MapHash, ContinuousJointsLeftOutOfThePenaltyAreAMapOfTheirOwn) {
  robot::RobotDescription d = testing::planar2R(0.6, 0.4);
  d.joints[0].type = robot::JointType::kContinuous;
  const auto cm = testing::collisionOf(d);
  BuildSettings s = testing::quickSettings(20000);
  BuildSettings free = s;
  free.manipulability.continuous_free = true;
  EXPECT_NE(mapHash(*cm, s), mapHash(*cm, free));
  BuildSettings off = s;
  off.manipulability.penalize_joint_limits = false;
  BuildSettings off_free = off;
  off_free.manipulability.continuous_free = true;
  EXPECT_EQ(mapHash(*cm, off), mapHash(*cm, off_free));

  const ReachabilityMap bounded = buildMap(*cm, s);
  const ReachabilityMap wrapped = buildMap(*cm, free);
  ASSERT_EQ(bounded.positionCodes().size(), wrapped.positionCodes().size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < bounded.positionCodes().size(); ++i) {
    EXPECT_EQ(bounded.positionCodes()[i] > 0, wrapped.positionCodes()[i] > 0) << i;
    differ += bounded.positionCodes()[i] != wrapped.positionCodes()[i] ? 1 : 0;
  }
  EXPECT_GT(differ, 0U);
  testing::TempDir dir;
  const auto path = dir.path() / "free.pcrm";
  saveMap(path, wrapped);
  const ReachabilityMap back = loadMap(path, mapHash(*cm, free));
  EXPECT_TRUE(back.metadata().manipulability.continuous_free);
  EXPECT_TRUE(back.metadata().manipulability.penalize_joint_limits);
  EXPECT_EQ(serializeMap(back), serializeMap(wrapped));
  EXPECT_THROW(loadMap(path, mapHash(*cm, s)), ParseError);
}

TEST(MapHash, LoadRejectsAMapOfAnotherRobot) {
  testing::TempDir dir;
  const auto path = dir.path() / "arm.pcrm";
  const BuildSettings s = testing::quickSettings(2000);
  saveMap(path, buildMap(*testing::planarArm(), s));
  robot::RobotDescription changed = testing::planar2R(testing::kL1, testing::kL2);
  changed.joints[0].lower = -1.0;
  EXPECT_THROW(loadMap(path, mapHash(*testing::collisionOf(changed), s)), ParseError);
  EXPECT_NO_THROW(loadMap(path, mapHash(*testing::planarArm(), s)));
}

}  // namespace
}  // namespace placecover::reachability
