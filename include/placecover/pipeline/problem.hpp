#pragma once
/// @file
/// A planning problem as plain data (no file paths), its prepared form, and plan(): the composition
/// root that the CLI (through io) and the Python module call.

#include <memory>
#include <vector>

#include "placecover/collision/collision_model.hpp"
#include "placecover/constraints/state_validator.hpp"
#include "placecover/coverage/coverage_types.hpp"
#include "placecover/geometry/mesh.hpp"
#include "placecover/pipeline/config.hpp"
#include "placecover/placement/combined_planner.hpp"
#include "placecover/placement/verified_planner.hpp"
#include "placecover/reachability/map_build.hpp"
#include "placecover/reachability/reachability_map.hpp"
#include "placecover/robot/robot_model.hpp"

namespace placecover::pipeline {

/// What to plan: the robot, its world, the points to cover, where the base may stand and the
/// robot's reachability map.
struct Problem {
  std::shared_ptr<const robot::RobotModel> robot;
  std::vector<collision::EnvironmentMesh> environment;    ///< obstacles, world frame
  std::shared_ptr<const coverage::TargetPoints> targets;  ///< T, world frame
  std::vector<Eigen::Isometry3d> poses;                   ///< candidate base poses X_WB
  std::shared_ptr<const reachability::ReachabilityMap> map;
};

/// A problem with its shared read-only pieces built once (a run per seed reuses them).
struct PreparedProblem {
  std::shared_ptr<const robot::RobotModel> robot;
  std::shared_ptr<const collision::CollisionModel> collision;
  std::shared_ptr<const constraints::StateValidator> validator;
  std::size_t candidates_total = 0;  ///< candidate poses before the transport filter
  std::vector<Eigen::Isometry3d> G;  ///< candidate poses valid in the transport configuration
  std::shared_ptr<const coverage::TargetPoints> targets;
  std::shared_ptr<const reachability::ReachabilityMap> map;
};

/// The collision model's padding for @p task: clearance for the links, tool_clearance for the
/// end effector (clearance_exempt_links, unset: the tool link's rigid body).
collision::PaddingSettings paddingOf(const coverage::TaskSettings& task);

/// True when @p a and @p b build the same world (the same clearance settings), so a prepared
/// problem of one serves the other.
bool sameWorldTask(const coverage::TaskSettings& a, const coverage::TaskSettings& b);

/// Builds the collision model (padded by @p task's clearances, paddingOf) and the state
/// validator and keeps the
/// @p poses where the robot in its transport configuration is valid. Targets and map stay unset.
PreparedProblem prepareWorld(std::shared_ptr<const robot::RobotModel> robot,
                             std::vector<collision::EnvironmentMesh> environment,
                             const std::vector<Eigen::Isometry3d>& poses,
                             const coverage::TaskSettings& task);

/// prepareWorld() plus the problem's targets and map.
/// @throws InvalidArgument for a missing robot, targets or map.
PreparedProblem prepare(const Problem& problem, const coverage::TaskSettings& task);

/// @p count target points drawn area-weighted from @p surface with the run seed @p seed (the
/// same points the CLI plans for that seed).
std::shared_ptr<const coverage::TargetPoints> sampleTargets(const geometry::TriangleMesh& surface,
                                                            int count, std::uint64_t seed);

/// Builds the reachability map of @p collision's robot with @p map settings (no cache).
std::shared_ptr<const reachability::ReachabilityMap> buildMap(
    const collision::CollisionModel& collision, const MapConfig& map,
    const reachability::BuildProgress& progress = {});

/// The combined placement and coverage planner with the strategies @p config names: Algorithm 1
/// on the map relation (relations map, map_oriented) or the verified planner (relation verified).
/// @throws InvalidArgument for a config that checkConfig() rejects, or a problem without valid
///         candidate poses, targets or map.
placement::Solution plan(const PreparedProblem& problem, const PlannerConfig& config,
                         const placement::CombinedProgress& progress = {});

/// plan() with the coverage pieces given instead of made from the registry (tests, custom
/// strategies); the placement choices still come from @p config.
placement::Solution plan(const PreparedProblem& problem, const PlannerConfig& config,
                         const coverage::CoveragePlanners& planners,
                         const placement::CombinedProgress& progress = {});

/// Algorithm 1's settings in @p config.
placement::CombinedSettings combinedSettings(const PlannerConfig& config);

/// The verified planner's settings in @p algorithm (relation verified).
placement::VerifiedPlanSettings verifiedSettings(const AlgorithmConfig& algorithm);

}  // namespace placecover::pipeline
