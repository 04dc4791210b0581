#include "placecover/motion/shortcut.hpp"

#include <gtest/gtest.h>

#include "motion_scenes.hpp"
#include "placecover/core/error.hpp"

namespace placecover::motion {
namespace {

const Eigen::Isometry3d kIdentity = Eigen::Isometry3d::Identity();

// A valid detour around the block: fold, swing, unfold, with redundant zig-zag waypoints.
JointPath detour() {
  return {motion_testing::blockStart(),    Eigen::Vector3d(-1.2, 1.0, 0.5),
          Eigen::Vector3d(-1.0, 2.2, 1.2), Eigen::Vector3d(-0.5, 2.0, 1.0),
          Eigen::Vector3d(0.0, 2.3, 0.8),  Eigen::Vector3d(0.6, 2.0, 1.1),
          Eigen::Vector3d(1.2, 2.2, 1.0),  Eigen::Vector3d(1.1, 0.9, 0.2),
          motion_testing::blockGoal()};
}

TEST(Shortcut, ShortensAValidPathKeepingItValidAndItsEnds) {
  auto validator = motion_testing::blockScene();
  constraints::ValidatorData data(*validator);
  const double step = 0.02;
  const JointPath original = detour();
  ASSERT_TRUE(validatePath(*validator, data, original, kIdentity, step));
  for (bool vertices : {false, true}) {
    JointPath path = original;
    ShortcutSettings s;
    s.reduce_vertices = vertices;
    Rng rng(3);
    const ShortcutStats stats = shortcutPath(*validator, data, path, kIdentity, step, s, rng);
    EXPECT_GT(stats.accepted + stats.removed_by_vertex_pass, 0);
    EXPECT_LT(jointPathLength(path), jointPathLength(original) - 0.1);
    EXPECT_EQ(path.front(), original.front());
    EXPECT_EQ(path.back(), original.back());
    EXPECT_TRUE(validatePath(*validator, data, path, kIdentity, step));
  }
}

TEST(Shortcut, SameStreamSameResult) {
  auto validator = motion_testing::blockScene();
  constraints::ValidatorData data(*validator);
  JointPath a = detour(), b = detour(), c = detour();
  ShortcutSettings s;
  s.reduce_vertices = false;
  Rng r1(8), r2(8), r3(9);
  shortcutPath(*validator, data, a, kIdentity, 0.02, s, r1);
  shortcutPath(*validator, data, b, kIdentity, 0.02, s, r2);
  shortcutPath(*validator, data, c, kIdentity, 0.02, s, r3);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]);
  EXPECT_NE(jointPathLength(a), jointPathLength(c));
}

TEST(Shortcut, StraightLineWhenFree) {
  auto validator = motion_testing::blockScene();
  constraints::ValidatorData data(*validator);
  JointPath path = {Eigen::Vector3d(-1.2, 0, 0), Eigen::Vector3d(-1.0, 0.5, 0),
                    Eigen::Vector3d(-0.8, 0.0, 0.3)};
  Rng rng(1);
  shortcutPath(*validator, data, path, kIdentity, 0.02, {}, rng);
  EXPECT_EQ(path.size(), 2U);
}

TEST(Shortcut, RejectsBadSettings) {
  auto validator = motion_testing::blockScene();
  constraints::ValidatorData data(*validator);
  JointPath path = detour();
  Rng rng(1);
  ShortcutSettings s;
  EXPECT_THROW(shortcutPath(*validator, data, path, kIdentity, 0.0, s, rng), InvalidArgument);
  s.min_gain = 0.0;
  EXPECT_THROW(shortcutPath(*validator, data, path, kIdentity, 0.02, s, rng), InvalidArgument);
  JointPath wrong = {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(2, 0)};
  EXPECT_THROW(shortcutPath(*validator, data, wrong, kIdentity, 0.02, {}, rng), InvalidArgument);
}

}  // namespace
}  // namespace placecover::motion
