#include "placecover/collision/collision.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "../support/temp_dir.hpp"
#include "collision_fixtures.hpp"
#include "placecover/core/error.hpp"
#include "placecover/core/rng.hpp"
#include "placecover/geometry/se3.hpp"
#include "placecover/robot/ik.hpp"
#include "placecover/robot/kinematics.hpp"

namespace placecover::collision {
namespace {

using testing::asciiStlBox;
using testing::boxAt;
using testing::columnArm;
using testing::loadPanda;
using testing::noSampling;
using testing::objBox;
using testing::pandaReady;
using testing::q2;
using testing::translation;

TEST(SelfCollision, PandaSrdfStatesAreFreeAndFoldedArmCollides) {
  PLACECOVER_REQUIRE_MODELS();
  auto panda = loadPanda();
  const CollisionModel model(panda, {}, noSampling());
  robot::RobotData rd(*panda);
  CollisionData data(model);

  robot::forwardKinematics(*panda, rd, pandaReady());
  CollisionReport report;
  EXPECT_FALSE(selfCollision(model, data, rd, &report)) << report.first << " / " << report.second;

  Eigen::VectorXd extended(7);  // SRDF "extended"
  extended << 0, 0, 0, 0, 0, 1.571, 0.785;
  robot::forwardKinematics(*panda, rd, extended);
  EXPECT_FALSE(selfCollision(model, data, rd));

  Eigen::VectorXd folded(7);  // elbow fully bent, wrist folded: the hand hits the base
  folded << 0, 0.5, 0, -3.0, 0, 2.5, 0;
  robot::forwardKinematics(*panda, rd, folded);
  ASSERT_TRUE(selfCollision(model, data, rd, &report));
  EXPECT_EQ(report.first, "panda_link0");
  EXPECT_EQ(report.second, "panda_hand");
}

TEST(SelfCollision, ColumnArmFoldsIntoItsColumn) {
  auto robot = std::make_shared<const robot::RobotModel>(columnArm());
  const CollisionModel model(robot, {}, noSampling());
  robot::RobotData rd(*robot);
  CollisionData data(model);
  robot::forwardKinematics(*robot, rd, q2(0.0, 0.0));
  EXPECT_FALSE(selfCollision(model, data, rd));
  robot::forwardKinematics(*robot, rd, q2(0.0, 2.6));
  CollisionReport report;
  ASSERT_TRUE(selfCollision(model, data, rd, &report));
  EXPECT_EQ(report.first, "base");
  EXPECT_EQ(report.second, "l2");
  // l1-l2 and base-l1 are adjacent: never reported even though they overlap at the joints.
  EXPECT_EQ(model.checkedLinkPairs().size(), 1U);
}

TEST(EnvironmentCollision, PandaBoxAtTheHandCollidesFarBoxDoesNot) {
  PLACECOVER_REQUIRE_MODELS();
  auto panda = loadPanda();
  robot::RobotData rd(*panda);
  robot::forwardKinematics(*panda, rd, pandaReady());
  const Eigen::Isometry3d X_WB = geometry::planarPose(2.0, 1.0, 0.5);
  const Eigen::Isometry3d X_WH = X_WB * rd.X_BT * translation(0, 0, 0.03);

  const CollisionModel at_hand(panda, {boxAt("cube", {0.08, 0.08, 0.08}, X_WH)}, noSampling());
  CollisionData data(at_hand);
  CollisionReport report;
  ASSERT_TRUE(environmentCollision(at_hand, data, rd, X_WB, &report));
  EXPECT_EQ(report.second, "cube");
  EXPECT_TRUE(report.first == "panda_hand" || report.first.find("finger") != std::string::npos)
      << report.first;
  // The same box seen from a base at the world origin is 2 m away.
  EXPECT_FALSE(environmentCollision(at_hand, data, rd, Eigen::Isometry3d::Identity()));

  auto far = at_hand.withEnvironment({boxAt("cube", {0.08, 0.08, 0.08}, translation(0, 0, 2))});
  CollisionData far_data(*far);
  EXPECT_FALSE(environmentCollision(*far, far_data, rd, X_WB));
  EXPECT_EQ(&far->acm(), &at_hand.acm());  // robot geometry and ACM are shared
}

TEST(EnvironmentCollision, IgnoredLinksAreNotCheckedAgainstTheEnvironment) {
  PLACECOVER_REQUIRE_MODELS();
  auto panda = loadPanda();
  robot::RobotData rd(*panda);
  robot::forwardKinematics(*panda, rd, pandaReady());
  const auto floor = boxAt("floor", {4, 4, 0.06}, translation(0, 0, -0.02));
  const CollisionModel touching(panda, {floor}, noSampling());
  CollisionData data(touching);
  CollisionReport report;
  ASSERT_TRUE(environmentCollision(touching, data, rd, Eigen::Isometry3d::Identity(), &report));
  EXPECT_EQ(report.first, "panda_link0");

  CollisionSettings s = noSampling();
  s.environment_ignored_links = {"panda_link0"};
  const CollisionModel ignoring(panda, {floor}, s);
  CollisionData data2(ignoring);
  EXPECT_FALSE(environmentCollision(ignoring, data2, rd, Eigen::Isometry3d::Identity()));

  s.environment_ignored_links = {"no_such_link"};
  EXPECT_THROW(CollisionModel(panda, {floor}, s), InvalidArgument);
}

TEST(EnvironmentDistance, ColumnArmDistanceToABoxIsExact) {
  auto robot = std::make_shared<const robot::RobotModel>(columnArm());
  robot::RobotData rd(*robot);
  robot::forwardKinematics(*robot, rd, q2(-M_PI / 2, 0.0));  // arm straight up
  const CollisionModel model(robot, {boxAt("block", {0.2, 0.2, 0.2}, translation(1.0, 0, 0.5))},
                             noSampling());
  CollisionData data(model);
  CollisionReport report;
  EXPECT_FALSE(environmentCollision(model, data, rd, Eigen::Isometry3d::Identity()));
  EXPECT_NEAR(environmentDistance(model, data, rd, Eigen::Isometry3d::Identity(), &report), 0.8,
              1e-6);
  EXPECT_EQ(report.first, "base");
  EXPECT_EQ(report.second, "block");
  EXPECT_NEAR(report.distance, 0.8, 1e-6);
  // Base moved 0.5 m towards the block.
  EXPECT_NEAR(environmentDistance(model, data, rd, translation(0.5, 0, 0)), 0.3, 1e-6);
  // Horizontal arm reaches x = 1.2 at z = 1: it passes above the block (top at z = 0.6).
  robot::forwardKinematics(*robot, rd, q2(0.0, 0.0));
  EXPECT_NEAR(environmentDistance(model, data, rd, Eigen::Isometry3d::Identity()), 0.375, 1e-6);
  // Tilted down towards the block centre (1, 0.5) the forearm pierces the block: distance 0.
  robot::forwardKinematics(*robot, rd, q2(std::atan2(0.5, 1.0), 0.0));
  EXPECT_TRUE(environmentCollision(model, data, rd, Eigen::Isometry3d::Identity()));
  EXPECT_EQ(environmentDistance(model, data, rd, Eigen::Isometry3d::Identity()), 0.0);

  const CollisionModel empty(robot, {}, noSampling());
  CollisionData empty_data(empty);
  EXPECT_TRUE(
      std::isinf(environmentDistance(empty, empty_data, rd, Eigen::Isometry3d::Identity())));
}

TEST(EnvironmentCollision, LoadedStlMeshIsAnObstacle) {
  testing::TempDir tmp;
  const auto file = tmp.write("wall.stl", asciiStlBox(0.05, 1.0, 1.0));
  geometry::TriangleMesh wall = geometry::loadMesh(file);
  ASSERT_EQ(wall.size(), 12U);
  wall.transform(translation(1.0, 0, 1.0));  // a wall at x = 1 in front of the arm
  auto robot = std::make_shared<const robot::RobotModel>(columnArm());
  const CollisionModel model(robot, {{"wall", wall}}, noSampling());
  robot::RobotData rd(*robot);
  CollisionData data(model);
  robot::forwardKinematics(*robot, rd, q2(0.0, 0.0));  // horizontal: reaches x = 1.2
  CollisionReport report;
  ASSERT_TRUE(environmentCollision(model, data, rd, Eigen::Isometry3d::Identity(), &report));
  EXPECT_EQ(report.first, "l2");
  EXPECT_EQ(report.second, "wall");
  robot::forwardKinematics(*robot, rd, q2(-M_PI / 2, 0.0));  // up
  EXPECT_FALSE(environmentCollision(model, data, rd, Eigen::Isometry3d::Identity()));
  EXPECT_EQ(model.environmentTriangles(), 12U);
  EXPECT_EQ(model.environmentName(0), "wall");
}

TEST(RobotGeometry, ScaledObjMeshLinkAndPrimitives) {
  testing::TempDir tmp;
  const auto obj = tmp.write("unit.obj", objBox(0.5, 0.5, 0.5));  // unit cube
  robot::RobotDescription d = columnArm();
  // Forearm as the unit cube mesh scaled to 0.6 x 0.05 x 0.05 (same as the box).
  robot::Shape mesh;
  mesh.type = robot::ShapeType::kMesh;
  mesh.mesh_path = obj;
  mesh.scale = Eigen::Vector3d(0.6, 0.05, 0.05);
  mesh.X_LS.translation() = Eigen::Vector3d(0.3, 0, 0);
  d.links[2].collisions = {mesh};
  // Tip: a cylinder along the local z axis (radius 0.02, length 0.4) and a sphere at +x.
  robot::Shape cyl;
  cyl.type = robot::ShapeType::kCylinder;
  cyl.size = Eigen::Vector3d(0.02, 0.4, 0);
  robot::Shape sphere;
  sphere.type = robot::ShapeType::kSphere;
  sphere.size = Eigen::Vector3d(0.05, 0, 0);
  sphere.X_LS.translation() = Eigen::Vector3d(0.3, 0, 0);
  d.links[3].collisions = {cyl, sphere};
  auto robot = std::make_shared<const robot::RobotModel>(d);
  robot::RobotData rd(*robot);
  robot::forwardKinematics(*robot, rd, q2(0.0, 0.0));  // tip at (1.2, 0, 1)

  auto check = [&](const Eigen::Vector3d& p, double size) {
    const CollisionModel m(
        robot, {boxAt("probe", Eigen::Vector3d::Constant(size), translation(p.x(), p.y(), p.z()))},
        noSampling());
    CollisionData data(m);
    CollisionReport r;
    return environmentCollision(m, data, rd, Eigen::Isometry3d::Identity(), &r) ? r.first : "";
  };
  EXPECT_EQ(check({0.9, 0, 1.02}, 0.02), "l2");   // inside the scaled mesh's top face region
  EXPECT_EQ(check({0.9, 0, 1.06}, 0.02), "");     // above it (top face at z = 1.025)
  EXPECT_EQ(check({1.2, 0, 1.18}, 0.02), "tip");  // cylinder end along local z (1 + 0.2)
  EXPECT_EQ(check({1.2, 0.18, 1.0}, 0.02), "");   // the cylinder is thin along y
  EXPECT_EQ(check({1.54, 0, 1.0}, 0.02), "tip");  // sphere: centre x = 1.5, radius 0.05
  EXPECT_EQ(check({1.58, 0, 1.0}, 0.02), "");
}

TEST(CollisionData, RejectsDataOfAnotherModel) {
  auto robot = std::make_shared<const robot::RobotModel>(columnArm());
  const CollisionModel a(robot, {}, noSampling());
  const CollisionModel b(robot, {}, noSampling());
  robot::RobotData rd(*robot);
  robot::forwardKinematics(*robot, rd, q2(0, 0));
  CollisionData data_b(b);
  EXPECT_THROW(selfCollision(a, data_b, rd), InvalidArgument);
  CollisionData empty;
  EXPECT_THROW(selfCollision(a, empty, rd), InvalidArgument);
  CollisionData copy = data_b;  // copies keep working on their model
  EXPECT_FALSE(selfCollision(b, copy, rd));
  CollisionData moved = std::move(copy);
  EXPECT_FALSE(selfCollision(b, moved, rd));
}

TEST(CollisionData, ThreadsWithTheirOwnDataAgreeWithOneThread) {
  PLACECOVER_REQUIRE_MODELS();
  auto panda = loadPanda();
  const CollisionModel model(panda, {boxAt("cube", {0.4, 0.4, 0.4}, translation(0.5, 0, 0.5))},
                             noSampling());
  constexpr int kN = 400;
  auto run = [&](int begin, int end, std::vector<int>& out) {
    robot::RobotData rd(*panda);
    CollisionData data(model);
    Eigen::VectorXd q;
    for (int i = begin; i < end; ++i) {
      Rng rng(deriveSeed(11, {static_cast<std::uint64_t>(i)}));
      robot::randomConfiguration(*panda, rng, q);
      robot::forwardKinematics(*panda, rd, q);
      out[static_cast<std::size_t>(i)] =
          (selfCollision(model, data, rd) ? 1 : 0) +
          (environmentCollision(model, data, rd, Eigen::Isometry3d::Identity()) ? 2 : 0);
    }
  };
  std::vector<int> serial(kN), parallel(kN);
  run(0, kN, serial);
  std::thread t1([&] { run(0, kN / 2, parallel); });
  std::thread t2([&] { run(kN / 2, kN, parallel); });
  t1.join();
  t2.join();
  EXPECT_EQ(serial, parallel);
  int self = 0, env = 0;
  for (int r : serial) {
    self += r & 1;
    env += (r & 2) ? 1 : 0;
  }
  EXPECT_GT(self, 0);
  EXPECT_LT(self, kN);
  EXPECT_GT(env, 0);
  EXPECT_LT(env, kN);
}

TEST(CollisionModel, RejectsBadInput) {
  auto robot = std::make_shared<const robot::RobotModel>(columnArm());
  EXPECT_THROW(CollisionModel(nullptr, {}, noSampling()), InvalidArgument);
  EXPECT_THROW(CollisionModel(robot, {EnvironmentMesh{"empty", {}}}, noSampling()),
               InvalidArgument);
  CollisionSettings s = noSampling();
  s.allowed_pairs = {{"base", "nope"}};
  EXPECT_THROW(CollisionModel(robot, {}, s), InvalidArgument);
  s.allowed_pairs = {{"base", "l2"}};
  const CollisionModel allowed(robot, {}, s);
  EXPECT_EQ(allowed.acm().reason(0, robot->linkIndex("l2")), AllowReason::kUser);
  EXPECT_TRUE(allowed.checkedLinkPairs().empty());
}

}  // namespace
}  // namespace placecover::collision
