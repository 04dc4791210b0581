#pragma once
// The conveyor scenario's belt A (4 x 0.6 x 0.8 m) with the humanoid 0.8 m south of the belt's
// axis facing it, 1 cm clearance: the placement context of the coverage tests beside a belt
// (guard sampler, raster). The targets are the caller's.

#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <numbers>
#include <vector>

#include "placecover/collision/collision.hpp"
#include "placecover/constraints/state_validator.hpp"
#include "placecover/coverage/coverage_types.hpp"
#include "placecover/geometry/mesh.hpp"
#include "placecover/io/robot_config.hpp"

namespace placecover::testing {

/// Loads the humanoid into @p robot and returns the context: validator over the belt, base pose,
/// coverage_radius 0.1, normal_tolerance 0.5, standoff 0.05, seed 1 and @p stream.
inline coverage::PlacementContext beltContext(std::shared_ptr<const robot::RobotModel>& robot,
                                              std::uint64_t stream) {
  robot = io::loadRobotConfig(std::filesystem::path(PLACECOVER_SOURCE_DIR) /
                              "robots/humanoid/robot.yaml");
  geometry::TriangleMesh belt = geometry::makeBox(Eigen::Vector3d(4.0, 0.6, 0.8));
  for (auto& v : belt.vertices) v.z() += 0.4;
  collision::CollisionSettings cs;
  cs.padding.links = 0.01;
  auto model = std::make_shared<const collision::CollisionModel>(
      robot, std::vector<collision::EnvironmentMesh>{{"belt_a", belt}}, cs);
  coverage::PlacementContext ctx;
  ctx.validator = std::make_shared<const constraints::StateValidator>(robot, model);
  ctx.X_WB.translation() = Eigen::Vector3d(0.0, -0.8, 0.0);
  ctx.X_WB.linear() =
      Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  ctx.task.coverage_radius = 0.1;
  ctx.task.normal_tolerance = 0.5;
  ctx.task.standoff = 0.05;
  ctx.seed = 1;
  ctx.stream = stream;
  return ctx;
}

}  // namespace placecover::testing
