#pragma once
// Robots for the collision and constraints tests: Panda/Fetch from the shared models dir and a
// small column-and-arm robot built in code.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "../support/test_robots.hpp"
#include "placecover/collision/collision_model.hpp"
#include "placecover/geometry/mesh.hpp"
#include "placecover/robot/robot_model.hpp"
#include "placecover/robot/urdf_loader.hpp"

namespace placecover::testing {

/// Skips the test (loudly) when the shared models dir is absent.
#define PLACECOVER_REQUIRE_MODELS()                                                      \
  do {                                                                                   \
    if (::placecover::testing::modelsDir().empty()) {                                    \
      std::fprintf(stderr, "SKIPPED: models dir missing (set PLACECOVER_MODELS_DIR)\n"); \
      GTEST_SKIP() << "models dir missing";                                              \
    }                                                                                    \
  } while (false)

/// Collision settings without ACM sampling or cache (fast, deterministic).
inline collision::CollisionSettings noSampling() {
  collision::CollisionSettings s;
  s.acm_samples = 0;
  s.use_cache = false;
  return s;
}

/// A box mesh of full extents @p size, centred at @p X_WC (world frame).
inline collision::EnvironmentMesh boxAt(const std::string& name, const Eigen::Vector3d& size,
                                        const Eigen::Isometry3d& X_WC) {
  collision::EnvironmentMesh m{name, geometry::makeBox(size)};
  m.mesh.transform(X_WC);
  return m;
}

inline Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

inline Eigen::VectorXd q2(double a, double b) {
  Eigen::VectorXd q(2);
  q << a, b;
  return q;
}

/// ASCII STL text of @p mesh.
inline std::string asciiStl(const geometry::TriangleMesh& mesh) {
  std::string s = "solid m\n";
  for (const Eigen::Vector3i& t : mesh.triangles) {
    s += " facet normal 0 0 0\n  outer loop\n";
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& v = mesh.vertices[static_cast<std::size_t>(t[k])];
      s += "   vertex " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " +
           std::to_string(v.z()) + "\n";
    }
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid m\n";
}

/// ASCII STL text of a box with half extents (hx, hy, hz) centred at the origin.
inline std::string asciiStlBox(double hx, double hy, double hz) {
  return asciiStl(geometry::makeBox({2 * hx, 2 * hy, 2 * hz}));
}

/// OBJ text of @p mesh.
inline std::string obj(const geometry::TriangleMesh& mesh) {
  std::string s = "# mesh\n";
  for (const Eigen::Vector3d& v : mesh.vertices) {
    s += "v " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) +
         "\n";
  }
  for (const Eigen::Vector3i& t : mesh.triangles) {
    s += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " +
         std::to_string(t[2] + 1) + "\n";
  }
  return s;
}

/// OBJ text of a box with half extents (hx, hy, hz) centred at the origin.
inline std::string objBox(double hx, double hy, double hz) {
  return obj(geometry::makeBox({2 * hx, 2 * hy, 2 * hz}));
}

/// The SRDF "ready" state of the Panda arm (panda.srdf group_state "ready").
inline Eigen::VectorXd pandaReady() {
  Eigen::VectorXd q(7);
  q << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
  return q;
}

/// Panda (URDF + SRDF pairs), base panda_link0, tool panda_hand, the 7 arm joints planned,
/// transport = ready.
inline std::shared_ptr<const robot::RobotModel> loadPanda() {
  const auto dir = modelsDir() / "panda";
  robot::RobotDescription d = robot::loadUrdf(dir / "panda.urdf");
  d.base_link = "panda_link0";
  d.tool_link = "panda_hand";
  d.planning_joints.clear();
  const Eigen::VectorXd ready = pandaReady();
  for (int i = 1; i <= 7; ++i) {
    d.planning_joints.push_back("panda_joint" + std::to_string(i));
    d.transport.emplace_back(d.planning_joints.back(), ready[i - 1]);
  }
  d.disabled_collisions = robot::loadSrdfDisabledCollisions(dir / "panda.srdf");
  return std::make_shared<const robot::RobotModel>(std::move(d));
}

/// Fetch (URDF + SRDF pairs), base base_link, tool gripper_link, torso + 7 arm joints planned.
inline std::shared_ptr<const robot::RobotModel> loadFetch() {
  const auto dir = modelsDir() / "fetch";
  robot::RobotDescription d = robot::loadUrdf(dir / "fetch.urdf");
  d.base_link = "base_link";
  d.tool_link = "gripper_link";
  d.planning_joints = {"torso_lift_joint",    "shoulder_pan_joint", "shoulder_lift_joint",
                       "upperarm_roll_joint", "elbow_flex_joint",   "forearm_roll_joint",
                       "wrist_flex_joint",    "wrist_roll_joint"};
  d.disabled_collisions = robot::loadSrdfDisabledCollisions(dir / "fetch.srdf");
  return std::make_shared<const robot::RobotModel>(std::move(d));
}

/// A box shape of full extents @p size centred at @p center in the link frame.
inline robot::Shape boxShape(const Eigen::Vector3d& size, const Eigen::Vector3d& center) {
  robot::Shape s;
  s.type = robot::ShapeType::kBox;
  s.size = size;
  s.X_LS.translation() = center;
  return s;
}

/// Column-and-arm robot (base frame "base", z up):
/// - base: a 0.2 x 0.2 x 1.0 column (z in [0, 1]), mass @p base_mass at (0, 0, 0.5);
/// - j1 (revolute about y, limits +-2) at the column top (0, 0, 1); upper arm l1 along +x,
///   0.6 m, mass 1 at its middle; j2 (revolute about y, limits +-2.8) at its end; forearm l2
///   along +x, 0.6 m, mass 1 at its middle; tool "tip" at the forearm end, tool axis +x;
/// - "flap": a geometry-less link on l2 through j3 (revolute, URDF limits +-1), coupled
///   q_j3 = 2 q_j2 (so |q_j2| > 0.5 violates j3's limits);
/// - support polygon: the square [-0.3, 0.3]^2.
/// At q = 0 the arm is horizontal (COM x = 1.2 / (base_mass + 2)); at q = (-pi/2, 0) it points
/// up; at q = (0, 2.6) the forearm folds back into the column.
inline robot::RobotDescription columnArm(double base_mass = 1.0, bool couple_flap = false) {
  using robot::JointType;
  robot::RobotDescription d;
  d.name = "column_arm";
  d.links = {makeLink("base", base_mass, {0, 0, 0.5}), makeLink("l1", 1.0, {0.3, 0, 0}),
             makeLink("l2", 1.0, {0.3, 0, 0}), makeLink("tip", 0.0), makeLink("flap", 0.0)};
  d.links[0].collisions = {boxShape({0.2, 0.2, 1.0}, {0, 0, 0.5})};
  d.links[1].collisions = {boxShape({0.6, 0.05, 0.05}, {0.3, 0, 0})};
  d.links[2].collisions = {boxShape({0.6, 0.05, 0.05}, {0.3, 0, 0})};
  d.joints = {makeJoint("j1", JointType::kRevolute, 0, 1, {0, 0, 1.0}, {0, 1, 0}, -2, 2),
              makeJoint("j2", JointType::kRevolute, 1, 2, {0.6, 0, 0}, {0, 1, 0}, -2.8, 2.8),
              makeJoint("tipj", JointType::kFixed, 2, 3, {0.6, 0, 0}, {0, 0, 1}, 0, 0),
              makeJoint("j3", JointType::kRevolute, 2, 4, {0.3, 0, 0}, {0, 0, 1}, -1, 1)};
  d.base_link = "base";
  d.tool_link = "tip";
  d.tool_axis_T = Eigen::Vector3d::UnitX();
  d.planning_joints = {"j1", "j2"};
  if (couple_flap) {
    robot::JointCoupling c;
    c.joint = "j3";
    c.terms = {{"j2", 2.0}};
    d.couplings = {c};
  }
  d.support_polygon = {{-0.3, -0.3}, {0.3, -0.3}, {0.3, 0.3}, {-0.3, 0.3}};
  return d;
}

}  // namespace placecover::testing
