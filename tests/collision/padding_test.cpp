// Clearance by padding (PaddingSettings): the padded contact check against the exact FCL
// distance query as its oracle, the end-effector rule and per-item clearances.

#include <gtest/gtest.h>

#include "../support/temp_dir.hpp"
#include "collision_fixtures.hpp"
#include "placecover/collision/collision.hpp"
#include "placecover/core/error.hpp"
#include "placecover/core/rng.hpp"
#include "placecover/robot/kinematics.hpp"

namespace placecover::collision {
namespace {

using testing::boxAt;
using testing::columnArm;
using testing::noSampling;
using testing::q2;
using testing::translation;

// A concave L-shaped prism (0.6 long, 0.12 wide with a notch, 0.06 thick) along +x.
geometry::TriangleMesh lPrism() {
  const double xy[6][2] = {{0, -0.06}, {0.6, -0.06}, {0.6, 0.0},
                           {0.3, 0.0}, {0.3, 0.06},  {0, 0.06}};
  geometry::TriangleMesh m;
  for (const auto& v : xy) {
    m.vertices.emplace_back(v[0], v[1], -0.03);
    m.vertices.emplace_back(v[0], v[1], 0.03);
  }
  // Bottom and top as fans of the L (split into two convex quads), then the side walls.
  const int quads[2][4] = {{0, 1, 2, 3}, {0, 3, 4, 5}};
  for (const auto& q : quads) {
    for (int k = 1; k < 3; ++k) {
      m.triangles.emplace_back(2 * q[0], 2 * q[k + 1], 2 * q[k]);
      m.triangles.emplace_back(2 * q[0] + 1, 2 * q[k] + 1, 2 * q[k + 1] + 1);
    }
  }
  for (int i = 0; i < 6; ++i) {
    const int j = (i + 1) % 6;
    m.triangles.emplace_back(2 * i, 2 * j, 2 * j + 1);
    m.triangles.emplace_back(2 * i, 2 * j + 1, 2 * i + 1);
  }
  return m;
}

// The column arm with its forearm as the concave L mesh and a mirrored copy of it at the tool,
// a cylinder and a sphere: every shape type the padding handles.
robot::RobotDescription meshArm(const testing::TempDir& tmp) {
  robot::RobotDescription d = columnArm(10.0);
  const auto file = tmp.write("l.obj", testing::obj(lPrism()));
  robot::Shape l;
  l.type = robot::ShapeType::kMesh;
  l.mesh_path = file;
  d.links[2].collisions = {l};
  robot::Shape mirrored = l;
  mirrored.scale = Eigen::Vector3d(-0.3, 1.0, 1.0);  // negative product: a mirror
  mirrored.X_LS.translation() = Eigen::Vector3d(0.18, 0, 0);
  robot::Shape cyl;
  cyl.type = robot::ShapeType::kCylinder;
  cyl.size = Eigen::Vector3d(0.03, 0.2, 0);
  robot::Shape sphere;
  sphere.type = robot::ShapeType::kSphere;
  sphere.size = Eigen::Vector3d(0.04, 0, 0);
  sphere.X_LS.translation() = Eigen::Vector3d(0.1, 0, 0);
  d.links[3].collisions = {mirrored, cyl, sphere};
  return d;
}

std::vector<EnvironmentMesh> clutter() {
  return {boxAt("wall", {0.05, 2.0, 2.0}, translation(1.35, 0, 1.0)),
          boxAt("shelf", {0.5, 0.5, 0.04}, translation(0.9, 0, 1.3)),
          boxAt("post", {0.06, 0.06, 1.0}, translation(0.7, 0.15, 0.6))};
}

struct OracleCounts {
  int free = 0;       // padded shapes clear
  int near = 0;       // a padded shape touches, the shapes themselves are clear
  int touching = 0;   // a shape itself touches
  int mesh_near = 0;  // near, reported for a link with a mesh
};

// Samples states near the clutter; checks "padded contact-free => distance >= clearance".
OracleCounts checkOracle(const std::shared_ptr<const robot::RobotModel>& robot, double clearance) {
  CollisionSettings s = noSampling();
  s.padding.links = clearance;
  s.padding.tool_links = std::vector<std::string>{};  // nothing exempt: every shape padded
  const CollisionModel model(robot, clutter(), s);
  EXPECT_EQ(model.numPaddedShapes(), model.numRobotShapes());
  CollisionData data(model);
  robot::RobotData rd(*robot);
  Rng rng(11);
  OracleCounts n;
  for (int i = 0; i < 3000; ++i) {
    robot::forwardKinematics(*robot, rd, q2(rng.uniform(-1.6, 1.2), rng.uniform(-2.5, 2.5)));
    const Eigen::Isometry3d X_WB = translation(rng.uniform(-0.1, 0.3), rng.uniform(-0.2, 0.2), 0);
    CollisionReport report;
    const EnvironmentContact c = environmentContact(model, data, rd, X_WB, &report);
    const double d = environmentDistance(model, data, rd, X_WB);
    if (c == EnvironmentContact::kNone) {
      ++n.free;
      EXPECT_GE(d, clearance - 1e-5) << "state " << i;
      continue;
    }
    EXPECT_EQ(c, EnvironmentContact::kPadding);  // every shape is padded
    EXPECT_DOUBLE_EQ(report.padding, clearance);
    if (d > 0.0) {
      ++n.near;
      if (report.first == "l2" || report.first == "tip") ++n.mesh_near;
    } else {
      ++n.touching;
    }
  }
  return n;
}

TEST(Padding, ContactFreePaddedShapesKeepTheClearanceMeshesAndPrimitives) {
  testing::TempDir tmp;
  const auto robot = std::make_shared<const robot::RobotModel>(meshArm(tmp));
  for (const double clearance : {0.01, 0.05}) {
    const OracleCounts n = checkOracle(robot, clearance);
    // The sample reaches all three outcomes, padded mesh contacts included.
    EXPECT_GT(n.free, 100) << clearance;
    EXPECT_GT(n.near, 10) << clearance;
    EXPECT_GT(n.touching, 100) << clearance;
    EXPECT_GT(n.mesh_near, 0) << clearance;
  }
}

TEST(Padding, PaddedBoxesAreNotMuchLargerThanTheClearance) {
  // Boxes are padded with bevelled edges and corners: farther than 1.15 x clearance is clear
  // (grown per face only, a box would need sqrt(3) x clearance at its corners).
  const auto robot = std::make_shared<const robot::RobotModel>(columnArm(10.0));
  CollisionSettings s = noSampling();
  s.padding.links = 0.02;
  s.padding.tool_links = std::vector<std::string>{};
  const CollisionModel model(robot, clutter(), s);
  CollisionData data(model);
  robot::RobotData rd(*robot);
  Rng rng(5);
  int far = 0;
  for (int i = 0; i < 2000; ++i) {
    robot::forwardKinematics(*robot, rd, q2(rng.uniform(-1.6, 1.2), rng.uniform(-2.5, 2.5)));
    const double d = environmentDistance(model, data, rd, Eigen::Isometry3d::Identity());
    const bool hit = environmentCollision(model, data, rd, Eigen::Isometry3d::Identity());
    if (!hit) {
      EXPECT_GE(d, 0.02 - 1e-6);
    }
    if (d > 0.02 * 1.15 + 1e-6) {
      ++far;
      EXPECT_FALSE(hit) << "distance " << d;
    }
  }
  EXPECT_GT(far, 100);
}

TEST(Padding, ASmallObjectInsideAPaddedMeshHullIsFound) {
  // A padded mesh is checked as its hull's triangles; a 4 mm cube 5 mm above the L mesh's top
  // face touches none of them, and is found inside the hull. One piercing the mesh, too.
  testing::TempDir tmp;
  const auto robot = std::make_shared<const robot::RobotModel>(meshArm(tmp));
  robot::RobotData rd(*robot);
  robot::forwardKinematics(*robot, rd, q2(0, 0));  // l2 along x from 0.6, top face at z = 1.03
  CollisionSettings s = noSampling();
  s.padding.links = 0.01;
  s.padding.tool_links = std::vector<std::string>{"tip"};
  for (const double z : {1.035, 1.03}) {
    const CollisionModel m(robot, {boxAt("pebble", {0.004, 0.004, 0.004}, translation(0.8, 0, z))},
                           s);
    CollisionData data(m);
    CollisionReport r;
    EXPECT_EQ(environmentContact(m, data, rd, Eigen::Isometry3d::Identity(), &r),
              EnvironmentContact::kPadding)
        << z;
    EXPECT_EQ(r.first, "l2");
  }
  const CollisionModel far(robot,
                           {boxAt("pebble", {0.004, 0.004, 0.004}, translation(0.8, 0, 1.06))}, s);
  CollisionData data(far);
  EXPECT_EQ(environmentContact(far, data, rd, Eigen::Isometry3d::Identity()),
            EnvironmentContact::kNone);
}

TEST(Padding, EndEffectorIsTheRigidBodyOfTheToolLink) {
  // tip hangs on l2 through the fixed joint tipj; flap hangs on l2 through j3, which no planning
  // joint moves unless it is coupled to j2.
  const auto names = [](const robot::RobotModel& m) {
    std::vector<std::string> out;
    for (int l : endEffectorLinks(m)) out.push_back(m.links()[static_cast<std::size_t>(l)].name);
    std::sort(out.begin(), out.end());
    return out;
  };
  EXPECT_EQ(names(robot::RobotModel(columnArm())), (std::vector<std::string>{"flap", "l2", "tip"}));
  EXPECT_EQ(names(robot::RobotModel(columnArm(1.0, true))),
            (std::vector<std::string>{"l2", "tip"}));
}

TEST(Padding, ToolClearanceExemptLinksAndPerItemClearance) {
  const auto robot = std::make_shared<const robot::RobotModel>(columnArm(10.0));
  robot::RobotData rd(*robot);
  robot::forwardKinematics(*robot, rd, q2(0, 0));  // l2 (the end effector) ends at x = 1.2
  const auto contact = [&](const CollisionSettings& s, std::optional<double> item) {
    auto box = boxAt("cube", {0.1, 0.1, 0.1}, translation(1.255, 0, 1.0));  // 5 mm from l2's end
    box.clearance = item;
    const CollisionModel m(robot, {box}, s);
    CollisionData data(m);
    CollisionReport r;
    return environmentContact(m, data, rd, Eigen::Isometry3d::Identity(), &r);
  };
  CollisionSettings s = noSampling();
  s.padding.links = 0.01;
  EXPECT_EQ(contact(s, std::nullopt), EnvironmentContact::kNone);  // the end effector is exempt
  s.padding.tool = 0.004;
  EXPECT_EQ(contact(s, std::nullopt), EnvironmentContact::kNone);
  s.padding.tool = 0.006;
  EXPECT_EQ(contact(s, std::nullopt), EnvironmentContact::kPadding);
  s.padding.tool = 0.0;
  s.padding.tool_links = std::vector<std::string>{"tip"};  // l2 is padded again
  EXPECT_EQ(contact(s, std::nullopt), EnvironmentContact::kPadding);
  EXPECT_EQ(contact(s, 0.004), EnvironmentContact::kNone);  // the item's own clearance
  EXPECT_EQ(contact(s, 0.0), EnvironmentContact::kNone);
  s.padding.links = 0.0;
  EXPECT_EQ(contact(s, 0.006), EnvironmentContact::kPadding);
  // Two items of different clearances: each is checked with its own.
  auto near = boxAt("near", {0.1, 0.1, 0.1}, translation(1.255, 0, 1.0));
  auto far = boxAt("far", {0.1, 0.1, 0.1}, translation(0.3, 0, 1.1));  // 2.5 cm above l1
  near.clearance = 0.001;
  far.clearance = 0.03;
  const CollisionModel two(robot, {near, far}, s);
  CollisionData data(two);
  CollisionReport r;
  EXPECT_EQ(environmentContact(two, data, rd, Eigen::Isometry3d::Identity(), &r),
            EnvironmentContact::kPadding);
  EXPECT_EQ(r.second, "far");
  EXPECT_DOUBLE_EQ(two.padding(0, 1), 0.03);
  s.padding.tool_links = std::vector<std::string>{"no_such_link"};
  EXPECT_THROW(CollisionModel(robot, {near}, s), InvalidArgument);
  s.padding.tool_links.reset();
  s.padding.links = -0.01;
  EXPECT_THROW(CollisionModel(robot, {near}, s), InvalidArgument);
  s.padding.links = 0.0;
  near.clearance = std::nan("");
  EXPECT_THROW(CollisionModel(robot, {near}, s), InvalidArgument);
}

}  // namespace
}  // namespace placecover::collision
