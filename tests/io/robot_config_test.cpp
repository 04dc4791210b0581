#include "placecover/io/robot_config.hpp"

#include <gtest/gtest.h>

#include "../support/temp_dir.hpp"
#include "placecover/collision/collision.hpp"
#include "placecover/core/error.hpp"
#include "placecover/geometry/mesh.hpp"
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

// @p s with the first @p from replaced by @p to.
std::string sub(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) s.replace(pos, from.size(), to);
  return s;
}

// Loads the config and returns what it logged on stderr (warnings).
std::string warningsOf(const std::filesystem::path& p) {
  ::testing::internal::CaptureStderr();
  try {
    loadRobotConfig(p);
  } catch (...) {
    ::testing::internal::GetCapturedStderr();
    throw;
  }
  return ::testing::internal::GetCapturedStderr();
}

TEST(RobotConfigErrors, MimicJointAsPlanningJoint) {
  TempDir dir;
  dir.write("two.urdf", sub(urdf(), "</joint>\n</robot>",
                            "<mimic joint=\"j1\" multiplier=\"2\"/></joint>\n</robot>"));
  const auto c = dir.write("robot.yaml", kConfig);
  EXPECT_EQ(errorOf(c), c.string() +
                            ": planning joint 'j2' is a URDF mimic joint of 'j1' (planning it "
                            "would drop the mimic relation): plan 'j1' instead, or use a coupling");
  const auto ok = dir.write("ok.yaml", sub(kConfig, "[j1, j2]", "[j1]"));
  const auto model = loadRobotConfig(ok);
  EXPECT_EQ(model->numPlanning(), 1);
  EXPECT_DOUBLE_EQ(model->couplingMatrix()(1, 0), 2.0);  // the mimic relation is kept
}

TEST(RobotConfigErrors, JointBothPlannedAndLocked) {
  TempDir dir;
  dir.write("two.urdf", urdf());
  const auto c = dir.write("robot.yaml", std::string(kConfig) + "locked_joints: {j2: 0.1}\n");
  EXPECT_EQ(errorOf(c), c.string() + ": joint 'j2' is both a planning joint and a locked joint");
  const auto c2 = dir.write("coupled.yaml", sub(kConfig, "[j1, j2]", "[j1]") +
                                                "locked_joints: {j2: 0.1}\n"
                                                "couplings: [{joint: j2, terms: {j1: 1.0}}]\n");
  EXPECT_EQ(errorOf(c2), c2.string() + ": joint 'j2' is both a coupled joint and a locked joint");
}

TEST(RobotConfigWarnings, ContinuousPlanningJointNoLongerWarns) {
  // Continuous joints wrap (algorithm.continuous_joints, docs/robot-config.md): nothing to warn.
  TempDir dir;
  dir.write("two.urdf", urdf());
  EXPECT_EQ(warningsOf(dir.write("robot.yaml", kConfig)), "");
}

TEST(RobotConfigWarnings, MasslessRobotWarnsAndIsNotCheckedForStability) {
  TempDir dir;
  std::string s = urdf();
  const auto b = s.find("<inertial>");
  s.erase(b, s.find("</inertial>") + 11 - b);
  dir.write("two.urdf", s);
  const std::string cfg = sub(kConfig, "[j1, j2]", "[j1]");
  const auto c =
      dir.write("robot.yaml", cfg + "support_polygon: [[1, 1], [2, 1], [2, 2], [1, 2]]\n");
  const std::string err = warningsOf(c);
  EXPECT_NE(err.find("[warning] " + c.string() +
                     ": robot 'two' has no mass (no <inertial> in the URDF): its centre of mass "
                     "is undefined and static stability is not checked\n"),
            std::string::npos)
      << err;
  EXPECT_EQ(loadRobotConfig(c)->totalMass(), 0.0);
  // With a payload, its mass is all that counts.
  const auto p = dir.write("payload.yaml", cfg +
                                               "support_polygon: [[1, 1], [2, 1], [2, 2], [1, 2]]\n"
                                               "payload: {mass: 5}\n");
  EXPECT_NE(warningsOf(p).find(": no link of robot 'two' has a mass (no <inertial> in the URDF): "
                               "static stability counts only the payload\n"),
            std::string::npos);
}

TEST(RobotConfigWarnings, AnglesThatLookLikeDegrees) {
  TempDir dir;
  std::string s =
      sub(urdf(), "<origin xyz=\"0.5 0 0\"/>", "<origin xyz=\"0.5 0 0\" rpy=\"0 0 90\"/>");
  s = sub(s, "<origin xyz=\"0.25 0 0\"/>", "<origin xyz=\"0.25 0 0\" rpy=\"-180 0 0\"/>");
  const auto u = dir.write("two.urdf", s);
  const auto c = dir.write("robot.yaml",
                           sub(kConfig, "xyz: [0.1, 0, 0]", "xyz: [0.1, 0, 0], rpy: [0, 45, 0]"));
  const std::string err = warningsOf(c);
  EXPECT_NE(err.find("[warning] " + u.string() +
                     ": link 'l1' <collision> <origin rpy=\"-180 0 0\"> and 1 more origins: an "
                     "angle above 2 pi in magnitude looks like degrees (URDF rpy is in radians)"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("[warning] " + c.string() +
                     ": key 'tool.rpy': angle 45 is above 2 pi in magnitude and looks like "
                     "degrees (angles are in radians)"),
            std::string::npos)
      << err;
  // 2 pi itself is a legal angle.
  const std::string fine = sub(sub(kConfig, "[j1, j2]", "[j1]"), "xyz: [0.1, 0, 0]",
                               "xyz: [0.1, 0, 0], rpy: [0, 6.2831853, -3]");
  dir.write("two.urdf", urdf());
  EXPECT_EQ(warningsOf(dir.write("fine.yaml", fine)), "");
}

TEST(RobotConfigErrors, PackageFoundButMeshMissing) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "models" / "pkg" / "meshes");
  const std::string s = sub(urdf(), "<sphere radius=\"0.05\"/>",
                            "<mesh filename=\"package://pkg/meshes/nope.stl\"/>");
  const auto u = dir.write("two.urdf", s);
  const auto c = dir.write("robot.yaml", std::string(kConfig) + "package_roots: [models]\n");
  const auto pkg = dir.path() / "models" / "pkg";
  EXPECT_EQ(errorOf(c), u.string() +
                            ": cannot resolve mesh 'package://pkg/meshes/nope.stl': package 'pkg' "
                            "found at " +
                            pkg.string() + ", but it has no file 'meshes/nope.stl' (looked for " +
                            (pkg / "meshes/nope.stl").string() + ")");
  dir.write("two.urdf", sub(s, "package://pkg/", "package://gone/"));
  EXPECT_EQ(errorOf(c), u.string() +
                            ": cannot resolve mesh 'package://gone/meshes/nope.stl' (package "
                            "'gone' not found in 1 package roots)");
}

TEST(RobotConfig, AcmMode) {
  TempDir dir;
  dir.write("two.urdf", urdf());
  EXPECT_EQ(loadRobotConfig(dir.write("a.yaml", kConfig))->acmMode(), robot::AcmMode::kSampled);
  EXPECT_EQ(
      loadRobotConfig(dir.write("b.yaml", std::string(kConfig) + "acm: conservative\n"))->acmMode(),
      robot::AcmMode::kConservative);
  const auto c = dir.write("c.yaml", std::string(kConfig) + "acm: fast\n");
  EXPECT_EQ(errorOf(c),
            c.string() + ": key 'acm': unknown name 'fast' (expected sampled | conservative)");
}

TEST(RobotConfig, ToolGeometryIsCollisionChecked) {
  TempDir dir;
  dir.write("two.urdf", urdf());
  const auto plain = loadRobotConfig(dir.write("plain.yaml", kConfig));
  std::string cfg = kConfig;
  const std::string tool = "axis: [1, 0, 0]}";
  // A 0.1 m cube centred 5 cm beyond the tool frame (x = 0.65 at q = 0).
  cfg.replace(cfg.find(tool), tool.size(),
              "axis: [1, 0, 0], geometry: {box: {size: [0.1, 0.1, 0.1]}, xyz: [0.05, 0, 0]}}");
  const auto boxed = loadRobotConfig(dir.write("boxed.yaml", cfg));
  EXPECT_NE(plain->hash(), boxed->hash());  // caches (ACM, maps) keep them apart
  ASSERT_EQ(boxed->links()[2].collisions.size(), 1U);
  EXPECT_NEAR(boxed->links()[2].collisions[0].X_LS.translation().x(), 0.15, 1e-12);

  // An obstacle spanning x in [0.68, 0.78]: free for the bare robot, hit by the tool box.
  collision::EnvironmentMesh wall{"wall", geometry::makeBox({0.1, 0.4, 0.4})};
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.73, 0, 0);
  wall.mesh.transform(X);
  collision::CollisionSettings settings;
  settings.acm_samples = 0;
  settings.use_cache = false;
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  for (const auto& [model, hits] : {std::pair{plain, false}, std::pair{boxed, true}}) {
    const collision::CollisionModel cm(model, {wall}, settings);
    collision::CollisionData cd(cm);
    robot::RobotData rd(*model);
    robot::forwardKinematics(*model, rd, Eigen::Vector2d(0.0, 0.0));
    collision::CollisionReport report;
    EXPECT_EQ(collision::environmentCollision(cm, cd, rd, I, &report), hits);
    if (hits) {
      EXPECT_EQ(report.first, "l2");
    }
    EXPECT_FALSE(collision::selfCollision(cm, cd, rd));
  }

  // Placed back onto the base (not adjacent to l2), the tool sphere collides with it.
  cfg = kConfig;
  cfg.replace(cfg.find(tool), tool.size(),
              "axis: [1, 0, 0], geometry: {sphere: {radius: 0.05}, xyz: [-0.6, 0, 0]}}");
  const auto back = loadRobotConfig(dir.write("back.yaml", cfg));
  const collision::CollisionModel cm(back, {}, settings);
  collision::CollisionData cd(cm);
  robot::RobotData rd(*back);
  robot::forwardKinematics(*back, rd, Eigen::Vector2d(0.0, 0.0));
  collision::CollisionReport report;
  EXPECT_TRUE(collision::selfCollision(cm, cd, rd, &report));
  EXPECT_EQ(report.first, "base");
  EXPECT_EQ(report.second, "l2");
}

TEST(RobotConfigErrors, BadToolGeometry) {
  TempDir dir;
  dir.write("two.urdf", urdf());
  const std::string tool = "axis: [1, 0, 0]}";
  int n = 0;
  auto err = [&](const std::string& geometry) {
    std::string cfg = kConfig;
    cfg.replace(cfg.find(tool), tool.size(), "axis: [1, 0, 0], geometry: " + geometry + "}");
    const auto c = dir.write("g" + std::to_string(n++) + ".yaml", cfg);
    return errorOf(c).substr(c.string().size());
  };
  EXPECT_EQ(err("{box: {size: [0.1, -0.1, 0.1]}}"),
            ": key 'tool.geometry.box.size[1]': must be in (0, 10000] (m; docs/limits.md), got "
            "-0.1");
  EXPECT_EQ(err("{cylinder: {radius: 0.1}}"),
            ": missing required key 'tool.geometry.cylinder.length'");
  EXPECT_EQ(err("{sphere: {radius: 0}}"),
            ": key 'tool.geometry.sphere.radius': must be in (0, 10000] (m; docs/limits.md), got "
            "0");
  EXPECT_EQ(err("{cone: {radius: 1}}"), ": unknown key 'tool.geometry.cone'");
  EXPECT_EQ(err("{xyz: [0, 0, 0]}"),
            ": key 'tool.geometry': needs exactly one of 'box', 'cylinder' or 'sphere'");
  EXPECT_EQ(err("box"),
            ": key 'tool.geometry': expected a mapping with one of 'box', 'cylinder' or 'sphere'");
}

TEST(RobotConfig, ToolWidth) {
  TempDir dir;
  dir.write("two.urdf", urdf());
  EXPECT_DOUBLE_EQ(loadRobotConfig(dir.write("robot.yaml", kConfig))->toolWidth(), 0.0);
  const std::string tool = "axis: [1, 0, 0]}";
  int n = 0;
  auto config = [&](const std::string& width) {
    std::string cfg = kConfig;
    cfg.replace(cfg.find(tool), tool.size(), "axis: [1, 0, 0], width: " + width + "}");
    return dir.write("w" + std::to_string(n++) + ".yaml", cfg);
  };
  const auto model = loadRobotConfig(config("0.3"));
  EXPECT_DOUBLE_EQ(model->toolWidth(), 0.3);
  // Not part of the hash: the width changes no kinematics or geometry (no map is rebuilt).
  EXPECT_EQ(model->hash(), loadRobotConfig(dir.write("robot.yaml", kConfig))->hash());
  for (const std::string bad : {"0", "-0.1", "nan", "[1]"}) {
    const auto c = config(bad);
    EXPECT_NE(errorOf(c).find(c.string() + ": key 'tool.width'"), std::string::npos)
        << bad << ": " << errorOf(c);
  }
}

}  // namespace
}  // namespace placecover::io
