#include "placecover/io/robot_config.hpp"

#include <gtest/gtest.h>

#include "../support/temp_dir.hpp"
#include "placecover/core/error.hpp"
#include "placecover/robot/kinematics.hpp"

namespace placecover::io {
namespace {

using placecover::testing::TempDir;

const char* kUrdf = R"(<?xml version="1.0"?>
<robot name="two">
  <link name="base"><inertial><mass value="2"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link>
  <link name="l1"><collision><origin xyz="0.25 0 0"/><geometry><cylinder radius="0.05" length="0.5"/></geometry></collision></link>
  <link name="l2"><visual><geometry><sphere radius="0.05"/></geometry></visual></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="LOWER" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/><origin xyz="0.5 0 0"/><axis xyz="0 0 1"/></joint>
</robot>)";

std::string urdf(const std::string& lower = "-1") {
  std::string s = kUrdf;
  s.replace(s.find("LOWER"), 5, lower);
  return s;
}

const char* kConfig = R"(urdf: two.urdf
base_link: base
tool: {link: l2, xyz: [0.1, 0, 0], axis: [1, 0, 0]}
planning_joints: [j1, j2]
transport: {j1: 0.5}
)";

std::string errorOf(const std::filesystem::path& p) {
  try {
    loadRobotConfig(p);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RobotConfig, LoadsUrdfAndConfig) {
  TempDir dir;
  dir.write("two.urdf", urdf());
  const auto model = loadRobotConfig(dir.write("robot.yaml", kConfig));
  EXPECT_EQ(model->name(), "two");
  EXPECT_EQ(model->numPlanning(), 2);
  EXPECT_DOUBLE_EQ(model->transport()[0], 0.5);
  EXPECT_DOUBLE_EQ(model->totalMass(), 2.0);
  robot::RobotData data(*model);
  robot::forwardKinematics(*model, data, Eigen::Vector2d(0.0, 0.0));
  EXPECT_NEAR(data.X_BT.translation().x(), 0.6, 1e-12);
  EXPECT_EQ(model->links()[1].collisions.size(), 1U);
}

TEST(RobotConfigErrors, MalformedUrdf) {
  TempDir dir;
  const auto u = dir.write("two.urdf", "<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n");
  const auto c = dir.write("robot.yaml", kConfig);
  EXPECT_EQ(errorOf(c), u.string() +
                            ": malformed XML at line 2: mismatched element "
                            "(XMLElement name=link)");
}

TEST(RobotConfigErrors, MissingMeshFile) {
  TempDir dir;
  std::string s = urdf();
  s.replace(s.find("<sphere radius=\"0.05\"/>"), 23, "<mesh filename=\"meshes/nope.stl\"/>");
  const auto u = dir.write("two.urdf", s);
  const auto c = dir.write("robot.yaml", kConfig);
  EXPECT_EQ(errorOf(c), u.string() + ": mesh file 'meshes/nope.stl' not found (looked for " +
                            (dir.path() / "meshes/nope.stl").string() + ")");
}

TEST(RobotConfigErrors, UnknownToolLink) {
  TempDir dir;
  dir.write("two.urdf", urdf());
  std::string cfg = kConfig;
  cfg.replace(cfg.find("link: l2"), 8, "link: hand");
  const auto c = dir.write("robot.yaml", cfg);
  EXPECT_EQ(errorOf(c), c.string() + ": unknown tool link 'hand'");
}

TEST(RobotConfigErrors, LowerAboveUpperLimit) {
  TempDir dir;
  const auto u = dir.write("two.urdf", urdf("2"));
  const auto c = dir.write("robot.yaml", kConfig);
  EXPECT_EQ(errorOf(c), u.string() + ": joint 'j1' has lower limit 2 > upper limit 1");
}

TEST(RobotConfigErrors, NanInConfig) {
  TempDir dir;
  dir.write("two.urdf", urdf());
  std::string cfg = kConfig;
  cfg.replace(cfg.find("j1: 0.5"), 7, "j1: .nan");
  const auto c = dir.write("robot.yaml", cfg);
  EXPECT_EQ(errorOf(c), c.string() + ": key 'transport.j1': expected a finite number, got '.nan'");
}

TEST(RobotConfigErrors, CouplingToUnknownJoint) {
  TempDir dir;
  dir.write("two.urdf", urdf());
  std::string cfg = kConfig;
  cfg.replace(cfg.find("planning_joints: [j1, j2]"), 25,
              "planning_joints: [j1]\ncouplings:\n  - {joint: j2, terms: {elbow: 1.0}}");
  const auto c = dir.write("robot.yaml", cfg);
  EXPECT_EQ(errorOf(c), c.string() + ": coupling of 'j2' refers to unknown joint 'elbow'");
}

TEST(RobotConfigErrors, EmptyYaml) {
  TempDir dir;
  const auto c = dir.write("robot.yaml", "\n# nothing\n");
  EXPECT_EQ(errorOf(c), c.string() + ": file is empty");
}

TEST(RobotConfigErrors, UnknownKeyAndWrongType) {
  TempDir dir;
  dir.write("two.urdf", urdf());
  const auto c1 = dir.write("a.yaml", std::string(kConfig) + "colour: red\n");
  EXPECT_EQ(errorOf(c1), c1.string() + ": unknown key 'colour'");
  std::string cfg = kConfig;
  cfg.replace(cfg.find("[j1, j2]"), 8, "j1");
  const auto c2 = dir.write("b.yaml", cfg);
  EXPECT_EQ(errorOf(c2), c2.string() + ": key 'planning_joints': expected a list of strings");
}

TEST(RobotConfigErrors, FloatingJointRejected) {
  TempDir dir;
  std::string s = urdf();
  s.replace(s.find("type=\"continuous\""), 17, "type=\"floating\"");
  const auto u = dir.write("two.urdf", s);
  const auto c = dir.write("robot.yaml", kConfig);
  EXPECT_EQ(errorOf(c), u.string() +
                            ": joint 'j2' is floating; placecover models the base pose "
                            "itself (make the joint fixed)");
}

TEST(RobotConfigErrors, TransportOutsideLimits) {
  TempDir dir;
  dir.write("two.urdf", urdf());
  std::string cfg = kConfig;
  cfg.replace(cfg.find("j1: 0.5"), 7, "j1: 3");
  const auto c = dir.write("robot.yaml", cfg);
  EXPECT_EQ(errorOf(c), c.string() + ": transport value 3 of 'j1' is outside its limits [-1, 1]");
}

}  // namespace
}  // namespace placecover::io
