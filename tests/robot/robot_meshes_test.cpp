// Link meshes as the robot sees them: Collada files in the authored link frame (the Robotiq
// FT300 of the husky_dual_ur5 model is Z_UP) and a robot hash that follows the mesh bytes.

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "../support/temp_dir.hpp"
#include "../support/test_robots.hpp"
#include "placecover/geometry/mesh.hpp"
#include "placecover/robot/robot_model.hpp"
#include "placecover/robot/urdf_loader.hpp"

namespace placecover::robot {
namespace {

const Link* findLink(const RobotDescription& d, const std::string& name) {
  for (const auto& l : d.links) {
    if (l.name == name) return &l;
  }
  return nullptr;
}

TEST(RobotMeshes, Ft300ColladaIsThinAlongTheLinkZ) {
  const auto dir = testing::modelsDir();
  if (dir.empty()) GTEST_SKIP() << "SKIPPED: models dir not found (set PLACECOVER_MODELS_DIR)";
  const auto urdf = dir / "husky_dual_ur5" / "husky_dual_ur5.urdf";
  if (!std::filesystem::is_regular_file(urdf)) GTEST_SKIP() << "SKIPPED: no " << urdf;
  const RobotDescription d = loadUrdf(urdf);
  for (const char* side : {"l", "r"}) {
    const Link* link = findLink(d, std::string(side) + "_robotiq_fts300_fts_robotside");
    ASSERT_NE(link, nullptr) << side;
    ASSERT_EQ(link->collisions.size(), 1U);
    const Shape& s = link->collisions.front();
    ASSERT_EQ(s.type, ShapeType::kMesh);
    EXPECT_EQ(s.mesh_path.extension(), ".dae");
    geometry::TriangleMesh m = geometry::loadMesh(s.mesh_path, s.scale);
    m.transform(s.X_LS);
    const auto [lo, hi] = m.bounds();
    const Eigen::Vector3d extent = hi - lo;
    // The URDF puts the sensor's 37.5 mm between the robot side (z = 0) and the tool side
    // (fts_toolside at z = 0.0375); its 75 mm disc lies in x-y, the cable connector along +-x.
    EXPECT_NEAR(extent.z(), 0.0375, 1e-3) << extent.transpose();
    EXPECT_NEAR(lo.z(), 0.0, 1e-3);
    EXPECT_NEAR(hi.z(), 0.0375, 1e-3);
    EXPECT_GT(extent.x(), 0.075) << extent.transpose();
    EXPECT_NEAR(extent.y(), 0.075, 1e-3) << extent.transpose();
  }
}

/// A URDF of a link holding the mesh file @p mesh and a tip on a revolute joint.
std::string meshArmUrdf(const std::string& mesh) {
  return R"(<robot name="mesh_arm">
  <link name="base">
    <collision><geometry><mesh filename=")" +
         mesh + R"("/></geometry></collision>
  </link>
  <link name="tip"/>
  <joint name="j" type="revolute">
    <parent link="base"/><child link="tip"/><origin xyz="0 0 1"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
)";
}

std::uint64_t meshArmHash(const std::filesystem::path& urdf) {
  RobotDescription d = loadUrdf(urdf);
  d.base_link = "base";
  d.tool_link = "tip";
  d.planning_joints = {"j"};
  return RobotModel(std::move(d)).hash();
}

TEST(RobotHash, FollowsTheBytesOfCollisionMeshes) {
  testing::TempDir dir;
  const auto urdf = dir.write("arm.urdf", meshArmUrdf("meshes/part.obj"));
  dir.write("meshes/part.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::uint64_t before = meshArmHash(urdf);
  EXPECT_EQ(meshArmHash(urdf), before) << "the hash is stable";
  // Same file name, same folder, other contents: a cache keyed by the old hash must not match.
  dir.write("meshes/part.obj", "v 0 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::uint64_t edited = meshArmHash(urdf);
  EXPECT_NE(edited, before);
  // The bytes matter, not where the robot folder lives.
  testing::TempDir other;
  const auto moved = other.write("arm.urdf", meshArmUrdf("meshes/part.obj"));
  other.write("meshes/part.obj", "v 0 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(meshArmHash(moved), edited);
}

}  // namespace
}  // namespace placecover::robot
