#pragma once
// Robots built in code for tests: no files needed.

#include <cstdlib>
#include <filesystem>
#include <string>

#include "placecover/robot/robot_model.hpp"

namespace placecover::testing {

/// Models dir (env PLACECOVER_MODELS_DIR, default <source>/../shared/models); empty if absent.
inline std::filesystem::path modelsDir() {
  const char* env = std::getenv("PLACECOVER_MODELS_DIR");
  std::filesystem::path p =
      env != nullptr ? std::filesystem::path(env)
                     : std::filesystem::path(PLACECOVER_SOURCE_DIR) / ".." / "shared" / "models";
  std::error_code ec;
  return std::filesystem::is_directory(p, ec) ? p : std::filesystem::path();
}

/// A link with a box collision of @p size centred at @p center (link frame) and a mass.
inline robot::Link makeLink(const std::string& name, double mass = 1.0,
                            const Eigen::Vector3d& com = Eigen::Vector3d::Zero()) {
  robot::Link l;
  l.name = name;
  l.inertial.mass = mass;
  l.inertial.p_LC = com;
  return l;
}

inline robot::Joint makeJoint(const std::string& name, robot::JointType type, int parent, int child,
                              const Eigen::Vector3d& xyz, const Eigen::Vector3d& axis, double lower,
                              double upper) {
  robot::Joint j;
  j.name = name;
  j.type = type;
  j.parent_link = parent;
  j.child_link = child;
  j.X_PJ = Eigen::Isometry3d::Identity();
  j.X_PJ.translation() = xyz;
  j.axis = axis;
  j.lower = lower;
  j.upper = upper;
  return j;
}

/// Planar 2R arm in the x-y plane: joints about z, link lengths l1, l2; tool at the tip.
inline robot::RobotDescription planar2R(double l1 = 1.0, double l2 = 0.5, double lim = 3.14159) {
  using robot::JointType;
  robot::RobotDescription d;
  d.name = "planar2r";
  d.links = {makeLink("base"), makeLink("l1"), makeLink("l2"), makeLink("tip", 0.0)};
  d.joints = {makeJoint("j1", JointType::kRevolute, 0, 1, {0, 0, 0}, {0, 0, 1}, -lim, lim),
              makeJoint("j2", JointType::kRevolute, 1, 2, {l1, 0, 0}, {0, 0, 1}, -lim, lim),
              makeJoint("tipj", JointType::kFixed, 2, 3, {l2, 0, 0}, {0, 0, 1}, 0, 0)};
  d.base_link = "base";
  d.tool_link = "tip";
  d.tool_axis_T = Eigen::Vector3d::UnitX();
  d.planning_joints = {"j1", "j2"};
  return d;
}

/// A spatial 7-joint arm (6 revolute + 1 prismatic, with a coupled 8th joint and a mimic) used
/// to exercise every joint kind; tool offset and axes are deliberately irregular.
inline robot::RobotDescription spatialArm() {
  using robot::JointType;
  robot::RobotDescription d;
  d.name = "spatial";
  for (int i = 0; i <= 10; ++i) d.links.push_back(makeLink("l" + std::to_string(i), 1.0 + i));
  const double pi = 3.14159265358979;
  d.joints = {makeJoint("a1", JointType::kRevolute, 0, 1, {0, 0, 0.3}, {0, 0, 1}, -pi, pi),
              makeJoint("a2", JointType::kRevolute, 1, 2, {0.05, 0, 0.1}, {0, 1, 0}, -2, 2),
              makeJoint("a3", JointType::kPrismatic, 2, 3, {0, 0, 0.4}, {0, 0, 1}, 0, 0.3),
              makeJoint("a4", JointType::kRevolute, 3, 4, {0.02, 0.01, 0.1}, {1, 0, 0}, -2.5, 2.5),
              makeJoint("a5", JointType::kContinuous, 4, 5, {0, 0, 0.3}, {0, 0.6, 0.8}, 0, 0),
              makeJoint("a6", JointType::kRevolute, 5, 6, {0, 0.1, 0.1}, {0, 1, 0}, -2, 2),
              makeJoint("c7", JointType::kRevolute, 6, 7, {0, 0, 0.1}, {0, 1, 0}, -6, 6),
              makeJoint("a8", JointType::kRevolute, 7, 8, {0.1, 0, 0}, {1, 0, 0}, -3, 3),
              makeJoint("m9", JointType::kRevolute, 8, 9, {0, 0.05, 0.05}, {0, 0, 1}, -6, 6),
              makeJoint("tool", JointType::kFixed, 9, 10, {0, 0, 0.08}, {0, 0, 1}, 0, 0)};
  d.joints[1].X_PJ.linear() =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  d.joints[8].mimic_joint = "a8";
  d.joints[8].mimic_multiplier = -0.5;
  d.joints[8].mimic_offset = 0.1;
  d.base_link = "l0";
  d.tool_link = "l10";
  d.X_LT.translation() = Eigen::Vector3d(0.01, -0.02, 0.05);
  d.X_LT.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()).toRotationMatrix();
  d.planning_joints = {"a1", "a2", "a3", "a4", "a5", "a6", "a8"};
  robot::JointCoupling c;
  c.joint = "c7";
  c.terms = {{"a2", -1.0}, {"a6", 0.5}};
  c.offset = 0.2;
  d.couplings = {c};
  return d;
}

}  // namespace placecover::testing
