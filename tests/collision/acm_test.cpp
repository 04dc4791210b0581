#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../support/temp_dir.hpp"
#include "collision_fixtures.hpp"
#include "placecover/collision/collision.hpp"
#include "placecover/core/error.hpp"

namespace placecover::collision {
namespace {

using testing::columnArm;
using testing::loadPanda;
using testing::makeJoint;
using testing::makeLink;

AllowReason reasonOf(const CollisionModel& m, const std::string& a, const std::string& b) {
  const int ia = m.robot().linkIndex(a), ib = m.robot().linkIndex(b);
  EXPECT_GE(ia, 0) << a;
  EXPECT_GE(ib, 0) << b;
  return m.acm().reason(ia, ib);
}

std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::shared_ptr<const robot::RobotModel> pandaWithoutSrdf() {
  const auto dir = testing::modelsDir() / "panda";
  robot::RobotDescription d = robot::loadUrdf(dir / "panda.urdf");
  d.base_link = "panda_link0";
  d.tool_link = "panda_hand";
  d.planning_joints.clear();
  for (int i = 1; i <= 7; ++i) d.planning_joints.push_back("panda_joint" + std::to_string(i));
  return std::make_shared<const robot::RobotModel>(std::move(d));
}

TEST(Acm, MatrixKeepsTheFirstReason) {
  AllowedCollisionMatrix m(3);
  EXPECT_FALSE(m.allowed(0, 1));
  EXPECT_TRUE(m.allowed(2, 2));
  m.allow(1, 0, AllowReason::kAdjacent);
  m.allow(0, 1, AllowReason::kNever);
  EXPECT_EQ(m.reason(0, 1), AllowReason::kAdjacent);
  EXPECT_EQ(m.reason(1, 0), AllowReason::kAdjacent);
  EXPECT_EQ(m.count(AllowReason::kAdjacent), 1);
  ASSERT_EQ(m.pairs().size(), 1U);
  EXPECT_EQ(m.pairs()[0].link_a, 0);
  EXPECT_EQ(m.pairs()[0].link_b, 1);
  EXPECT_THROW(m.allow(0, 3, AllowReason::kUser), InvalidArgument);
  EXPECT_THROW(m.allow(0, 2, AllowReason::kChecked), InvalidArgument);
  EXPECT_STREQ(toString(AllowReason::kNever), "never");
}

TEST(Acm, PandaStructuralAndSrdfPairs) {
  PLACECOVER_REQUIRE_MODELS();
  CollisionSettings s;
  s.acm_samples = 0;
  const CollisionModel m(loadPanda(), {}, s);
  EXPECT_EQ(reasonOf(m, "panda_link0", "panda_link1"), AllowReason::kAdjacent);
  // panda_link8 has no geometry: link7 and the hand are adjacent through it.
  EXPECT_EQ(reasonOf(m, "panda_link7", "panda_hand"), AllowReason::kAdjacent);
  EXPECT_EQ(reasonOf(m, "panda_link0", "panda_link2"), AllowReason::kSrdf);
  EXPECT_EQ(reasonOf(m, "panda_leftfinger", "panda_rightfinger"), AllowReason::kSrdf);
  EXPECT_EQ(reasonOf(m, "panda_link0", "panda_hand"), AllowReason::kChecked);
  EXPECT_FALSE(m.acmInfo().sampled);
}

TEST(Acm, PandaWithoutSrdfFindsStaticFingerPairs) {
  PLACECOVER_REQUIRE_MODELS();
  CollisionSettings s;
  s.acm_samples = 0;
  const CollisionModel m(pandaWithoutSrdf(), {}, s);
  // The fingers are not planned (locked at 0): their poses relative to the hand are constant.
  EXPECT_EQ(reasonOf(m, "panda_link7", "panda_leftfinger"), AllowReason::kStatic);
  EXPECT_EQ(reasonOf(m, "panda_leftfinger", "panda_rightfinger"),
            AllowReason::kStaticColliding);  // closed fingers touch
  EXPECT_EQ(reasonOf(m, "panda_link0", "panda_link2"), AllowReason::kChecked);
}

TEST(Acm, FixedChainsAreRigidAndGeometryLessLinksAreSkipped) {
  using robot::JointType;
  robot::RobotDescription d;
  d.name = "chain";
  // base -fixed- a -fixed- b ; base -fixed- hub(no geometry) -revolute- arm ; hub -fixed- c
  d.links = {makeLink("base"), makeLink("a"),   makeLink("b"),
             makeLink("hub"),  makeLink("arm"), makeLink("c")};
  for (int l : {0, 1, 2, 4, 5}) {
    d.links[static_cast<std::size_t>(l)].collisions = {
        testing::boxShape({0.1, 0.1, 0.1}, {0, 0, 0})};
  }
  d.joints = {makeJoint("fa", JointType::kFixed, 0, 1, {0, 0, 1}, {0, 0, 1}, 0, 0),
              makeJoint("fb", JointType::kFixed, 1, 2, {0, 0, 1}, {0, 0, 1}, 0, 0),
              makeJoint("fh", JointType::kFixed, 0, 3, {1, 0, 0}, {0, 0, 1}, 0, 0),
              makeJoint("rj", JointType::kRevolute, 3, 4, {1, 0, 0}, {0, 0, 1}, -1, 1),
              makeJoint("fc", JointType::kFixed, 3, 5, {0, 1, 0}, {0, 0, 1}, 0, 0)};
  d.base_link = "base";
  d.tool_link = "arm";
  d.planning_joints = {"rj"};
  CollisionSettings s;
  s.acm_samples = 0;
  const CollisionModel m(std::make_shared<const robot::RobotModel>(d), {}, s);
  EXPECT_EQ(reasonOf(m, "base", "a"), AllowReason::kAdjacent);
  EXPECT_EQ(reasonOf(m, "base", "b"), AllowReason::kRigid);
  EXPECT_EQ(reasonOf(m, "base", "arm"), AllowReason::kAdjacent);  // through the hub
  EXPECT_EQ(reasonOf(m, "c", "arm"), AllowReason::kAdjacent);     // siblings through the hub
  EXPECT_EQ(reasonOf(m, "a", "arm"), AllowReason::kChecked);
  EXPECT_EQ(reasonOf(m, "b", "arm"), AllowReason::kChecked);
}

TEST(Acm, DefaultCollidingPairsAreOptional) {
  robot::RobotDescription d = columnArm();
  d.transport = {{"j1", 0.0}, {"j2", 2.6}};  // folded into the column
  auto robot = std::make_shared<const robot::RobotModel>(d);
  CollisionSettings s;
  s.acm_samples = 0;
  EXPECT_EQ(CollisionModel(robot, {}, s).checkedLinkPairs().size(), 1U);
  s.disable_default_colliding = true;
  const CollisionModel m(robot, {}, s);
  EXPECT_EQ(reasonOf(m, "base", "l2"), AllowReason::kDefault);
  EXPECT_TRUE(m.checkedLinkPairs().empty());
}

TEST(Acm, SampledPairsAreCachedReusedAndRebuiltWhenCorrupt) {
  PLACECOVER_REQUIRE_MODELS();
  testing::TempDir tmp;
  auto panda = pandaWithoutSrdf();
  CollisionSettings s;
  s.acm_samples = 1000;
  s.acm_seed = 5;
  s.cache_dir = tmp.path() / "cache";

  const CollisionModel first(panda, {}, s);
  const AcmInfo& info = first.acmInfo();
  ASSERT_TRUE(info.sampled);
  EXPECT_FALSE(info.from_cache);
  ASSERT_TRUE(std::filesystem::exists(info.cache_file)) << info.cache_file;
  EXPECT_EQ(info.cache_file.parent_path(), s.cache_dir);
  const int never = first.acm().count(AllowReason::kNever);
  EXPECT_GT(never, 5);  // e.g. panda_link0 - panda_link2 (the SRDF says "Never" too)
  EXPECT_EQ(reasonOf(first, "panda_link0", "panda_link2"), AllowReason::kNever);
  EXPECT_EQ(reasonOf(first, "panda_link0", "panda_hand"), AllowReason::kChecked);
  const std::string contents = readFile(info.cache_file);

  const CollisionModel second(panda, {}, s);
  EXPECT_TRUE(second.acmInfo().from_cache);
  EXPECT_EQ(second.acmInfo().cache_file, info.cache_file);
  EXPECT_EQ(second.checkedLinkPairs(), first.checkedLinkPairs());
  EXPECT_EQ(second.acm().count(AllowReason::kNever), never);

  for (const std::string& garbage :
       {std::string("not an acm cache\n"), contents.substr(0, contents.size() / 2),
        contents.substr(0, contents.find("end")) + "pair panda_link0 nope never\nend 1\n"}) {
    std::ofstream(info.cache_file, std::ios::trunc) << garbage;
    const CollisionModel rebuilt(panda, {}, s);  // warns "corrupt ACM cache", rebuilds
    EXPECT_FALSE(rebuilt.acmInfo().from_cache);
    EXPECT_EQ(rebuilt.checkedLinkPairs(), first.checkedLinkPairs());
    EXPECT_EQ(readFile(info.cache_file), contents);
  }

  CollisionSettings other = s;
  other.acm_seed = 6;
  const CollisionModel reseeded(panda, {}, other);
  EXPECT_FALSE(reseeded.acmInfo().from_cache);
  EXPECT_NE(reseeded.acmInfo().cache_file, info.cache_file);

  CollisionSettings no_cache = s;
  no_cache.use_cache = false;
  const CollisionModel uncached(panda, {}, no_cache);
  EXPECT_TRUE(uncached.acmInfo().cache_file.empty());
  EXPECT_EQ(uncached.checkedLinkPairs(), first.checkedLinkPairs());
}

TEST(Acm, SampledPairsNeverDisableAPairThatCanCollide) {
  // The column arm's base-l2 pair collides only when folded: it must stay checked.
  testing::TempDir tmp;
  CollisionSettings s;
  s.acm_samples = 500;
  s.cache_dir = tmp.path();
  const CollisionModel m(std::make_shared<const robot::RobotModel>(columnArm()), {}, s);
  EXPECT_EQ(reasonOf(m, "base", "l2"), AllowReason::kChecked);
}

// Two arms on one base, 5 m apart: their links never touch. Link names have white space.
std::shared_ptr<const robot::RobotModel> twoArms(robot::AcmMode mode) {
  using robot::JointType;
  robot::RobotDescription d;
  d.name = "two arms";
  d.links = {makeLink("base"), makeLink("upper arm"), makeLink("far\tlink 100%")};
  d.links[0].collisions = {testing::boxShape({0.2, 0.2, 0.2}, {0, 0, 0})};
  d.links[1].collisions = {testing::boxShape({0.5, 0.05, 0.05}, {0.25, 0, 0})};
  d.links[2].collisions = {testing::boxShape({0.5, 0.05, 0.05}, {0.25, 0, 0})};
  d.joints = {makeJoint("j1", JointType::kRevolute, 0, 1, {0, 0, 1}, {0, 0, 1}, -3, 3),
              makeJoint("j2", JointType::kRevolute, 0, 2, {5, 0, 1}, {0, 0, 1}, -3, 3)};
  d.base_link = "base";
  d.tool_link = "upper arm";
  d.planning_joints = {"j1", "j2"};
  d.acm_mode = mode;
  return std::make_shared<const robot::RobotModel>(std::move(d));
}

TEST(Acm, ConservativeModeChecksEveryPairTheStructureAllows) {
  testing::TempDir tmp;
  CollisionSettings s;
  s.acm_samples = 200;
  s.cache_dir = tmp.path();
  const CollisionModel sampled(twoArms(robot::AcmMode::kSampled), {}, s);
  EXPECT_EQ(reasonOf(sampled, "upper arm", "far\tlink 100%"), AllowReason::kNever);
  EXPECT_TRUE(sampled.checkedLinkPairs().empty());

  const CollisionModel conservative(twoArms(robot::AcmMode::kConservative), {}, s);
  EXPECT_FALSE(conservative.acmInfo().sampled);
  EXPECT_TRUE(conservative.acmInfo().cache_file.empty());
  EXPECT_EQ(reasonOf(conservative, "upper arm", "far\tlink 100%"), AllowReason::kChecked);
  EXPECT_EQ(reasonOf(conservative, "base", "upper arm"), AllowReason::kAdjacent);
  EXPECT_EQ(conservative.checkedLinkPairs().size(), 1U);
  EXPECT_EQ(conservative.acm().count(AllowReason::kNever), 0);
}

TEST(Acm, CacheWorksForLinkNamesWithWhiteSpace) {
  testing::TempDir tmp;
  CollisionSettings s;
  s.acm_samples = 200;
  s.cache_dir = tmp.path();
  const auto robot = twoArms(robot::AcmMode::kSampled);
  const CollisionModel first(robot, {}, s);
  ASSERT_TRUE(first.acmInfo().sampled);
  EXPECT_FALSE(first.acmInfo().from_cache);
  ASSERT_TRUE(std::filesystem::exists(first.acmInfo().cache_file)) << first.acmInfo().cache_file;
  const std::string contents = readFile(first.acmInfo().cache_file);
  EXPECT_NE(contents.find("pair upper%20arm far%09link%20100%25 never\n"), std::string::npos)
      << contents;
  const CollisionModel second(robot, {}, s);
  EXPECT_TRUE(second.acmInfo().from_cache);
  EXPECT_EQ(reasonOf(second, "upper arm", "far\tlink 100%"), AllowReason::kNever);
  EXPECT_EQ(second.checkedLinkPairs(), first.checkedLinkPairs());

  // A malformed escape is a corrupt cache: rebuilt.
  std::string bad = contents;
  bad.replace(bad.find("%25"), 3, "%G5");
  std::ofstream(first.acmInfo().cache_file, std::ios::trunc) << bad;
  const CollisionModel rebuilt(robot, {}, s);
  EXPECT_FALSE(rebuilt.acmInfo().from_cache);
  EXPECT_EQ(readFile(first.acmInfo().cache_file), contents);
}

TEST(Acm, DefaultCacheDirFollowsTheEnvironment) {
  const char* old = std::getenv("PLACECOVER_CACHE_DIR");
  const std::string saved = old ? old : "";
  ::setenv("PLACECOVER_CACHE_DIR", "/tmp/pc-cache-test", 1);
  EXPECT_EQ(defaultCacheDir(), std::filesystem::path("/tmp/pc-cache-test"));
  ::unsetenv("PLACECOVER_CACHE_DIR");
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg != nullptr && *xdg != '\0') {
    EXPECT_EQ(defaultCacheDir(), std::filesystem::path(xdg) / "placecover");
  } else {
    EXPECT_EQ(defaultCacheDir().filename(), "placecover");
  }
  if (old != nullptr) ::setenv("PLACECOVER_CACHE_DIR", saved.c_str(), 1);
}

}  // namespace
}  // namespace placecover::collision
