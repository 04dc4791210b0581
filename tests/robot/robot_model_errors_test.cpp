// Mistakes the robot model and the URDF loader used to accept silently.
#include <gtest/gtest.h>

#include <filesystem>

#include "../support/test_robots.hpp"
#include "placecover/core/error.hpp"
#include "placecover/robot/urdf_loader.hpp"

namespace placecover::robot {
namespace {

std::string errorOf(RobotDescription d) {
  try {
    RobotModel m(std::move(d));
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RobotModelErrors, MimicJointCannotBeAPlanningJoint) {
  RobotDescription d = testing::spatialArm();
  d.source = "arm.yaml";
  d.planning_joints.push_back("m9");  // m9 mimics a8
  EXPECT_EQ(errorOf(d),
            "arm.yaml: planning joint 'm9' is a URDF mimic joint of 'a8' (planning it would drop "
            "the mimic relation): plan 'a8' instead, or use a coupling");
}

TEST(RobotModelErrors, LockedJointCannotBePlannedOrCoupled) {
  RobotDescription d = testing::spatialArm();
  d.source = "arm.yaml";
  d.locked_values = {{"a2", 0.1}};
  EXPECT_EQ(errorOf(d), "arm.yaml: joint 'a2' is both a planning joint and a locked joint");
  d.locked_values = {{"c7", 0.1}};
  EXPECT_EQ(errorOf(d), "arm.yaml: joint 'c7' is both a coupled joint and a locked joint");
  d.locked_values = {};
  EXPECT_EQ(errorOf(d), "(no error)");
}

TEST(RobotModel, AcmModeIsCarriedThrough) {
  RobotDescription d = testing::planar2R();
  EXPECT_EQ(RobotModel(d).acmMode(), AcmMode::kSampled);
  d.acm_mode = AcmMode::kConservative;
  EXPECT_EQ(RobotModel(d).acmMode(), AcmMode::kConservative);
}

const char* kOne = R"(<robot name="one">
  <link name="base"/>
  <link name="l1"><visual><geometry><mesh filename="MESH"/></geometry></visual></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin rpy="0 0 RPY"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)";

std::string one(const std::string& mesh, const std::string& rpy = "0") {
  std::string s = kOne;
  s.replace(s.find("MESH"), 4, mesh);
  s.replace(s.find("RPY"), 3, rpy);
  return s;
}

TEST(UrdfLoader, MissingFileInAFoundPackageSaysSo) {
  const auto root = std::filesystem::temp_directory_path() / "placecover-test-pkg-root";
  std::filesystem::create_directories(root / "arm_description" / "meshes");
  UrdfOptions opt;
  opt.package_roots = {root};
  try {
    parseUrdf(one("package://arm_description/meshes/link1.stl"), "one.urdf", root, opt);
    FAIL() << "expected an error";
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()),
              "one.urdf: cannot resolve mesh 'package://arm_description/meshes/link1.stl': "
              "package 'arm_description' found at " +
                  (root / "arm_description").string() +
                  ", but it has no file 'meshes/link1.stl' (looked for " +
                  (root / "arm_description" / "meshes/link1.stl").string() + ")");
  }
  try {
    parseUrdf(one("package://arm_description/meshes/link1.stl"), "one.urdf", root, {});
    FAIL() << "expected an error";
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()),
              "one.urdf: cannot resolve mesh 'package://arm_description/meshes/link1.stl' "
              "(package 'arm_description' not found: no package_roots given in the robot "
              "config)");
  }
  std::filesystem::remove_all(root);
}

TEST(UrdfLoader, OriginAnglesThatLookLikeDegreesWarn) {
  UrdfOptions opt;
  opt.require_meshes = false;
  ::testing::internal::CaptureStderr();
  parseUrdf(one("x.stl", "90"), "one.urdf", ".", opt);
  std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(err,
            "[warning] one.urdf: joint 'j1' <origin rpy=\"0 0 90\">: an angle above 2 pi in "
            "magnitude looks like degrees (URDF rpy is in radians)\n");
  ::testing::internal::CaptureStderr();
  parseUrdf(one("x.stl", "-6.28"), "one.urdf", ".", opt);
  err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(err, "");
}

}  // namespace
}  // namespace placecover::robot
