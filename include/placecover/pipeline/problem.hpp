#pragma once
/// @file
/// A planning problem as plain data (no file paths), its prepared form, and plan(): the composition
/// root that the CLI (through io) and the Python module call.

#include <filesystem>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "placecover/collision/collision_model.hpp"
#include "placecover/constraints/state_validator.hpp"
#include "placecover/coverage/coverage_types.hpp"
#include "placecover/coverage/swept_coverage.hpp"
#include "placecover/geometry/mesh.hpp"
#include "placecover/mission/mission.hpp"
#include "placecover/motion/time_parameterization.hpp"
#include "placecover/pipeline/config.hpp"
#include "placecover/placement/candidates.hpp"
#include "placecover/placement/combined_planner.hpp"
#include "placecover/placement/verified_planner.hpp"
#include "placecover/reachability/map_build.hpp"
#include "placecover/reachability/reachability_map.hpp"
#include "placecover/robot/robot_model.hpp"

namespace placecover::pipeline {

/// Status lines for the user (stderr), e.g. "building reachability map ...".
using StatusCallback = std::function<void(const std::string&)>;

/// What to plan: the robot, its world, the points to cover, where the base may stand and the
/// robot's reachability map, as plain data (no settings; the settings are a PlannerConfig).
struct Problem {
  std::shared_ptr<const robot::RobotModel> robot;
  std::vector<collision::EnvironmentMesh> environment;  ///< obstacles, world frame
  /// T, world frame; unset: algorithm.target_points points drawn from target_surface with the
  /// run seed (sampleTargets).
  std::shared_ptr<const coverage::TargetPoints> targets;
  geometry::TriangleMesh target_surface;  ///< world frame (used when targets is unset)
  std::vector<Eigen::Isometry3d> poses;   ///< candidate base poses X_WB
  /// More candidate poses on ground grids (after poses; placement::gridPoses).
  std::vector<placement::GroundRegion> regions;
  /// The reachability map: this one, else the file map_file, else the map cache's map of the
  /// config's reachability settings (loaded or built). A given map or file is checked against the
  /// robot, its allowed-collision pairs, the map version and the reachability.* settings in
  /// given_keys (checkMap).
  std::shared_ptr<const reachability::ReachabilityMap> map;
  std::filesystem::path map_file;
  /// Dotted setting keys the user set explicitly (e.g. "reachability.resolution").
  GivenKeys given_keys;
  /// The scenario's `mission:` section (start, return, objective; mission.given false: none).
  mission::MissionSpec mission;
  /// The file the problem and its settings came from ("" for none): errors about the problem
  /// (no valid candidate pose, a map that does not match) name it.
  std::string source;
};

/// Where the map of a prepared world came from.
enum class MapOrigin {
  kGiven,   ///< the problem's map or map file (named by the user)
  kCached,  ///< the map cache's file
  kBuilt,   ///< built now (and stored in the cache)
};

/// "given", "cached" or "built".
const char* toString(MapOrigin origin);

/// The world a query is planned in (OMPL's SpaceInformation): the robot, the collision model
/// padded for the task's clearances, the state validator and the reachability map. A run per
/// seed, or another query with the same clearances and map, reuses it.
struct PreparedWorld {
  std::shared_ptr<const robot::RobotModel> robot;
  std::shared_ptr<const collision::CollisionModel> collision;
  std::shared_ptr<const constraints::StateValidator> validator;
  std::shared_ptr<const reachability::ReachabilityMap> map;
  /// The planning joints' velocity and acceleration limits (motion::limitsOf), scaled.
  motion::TimingLimits timing_limits;
  /// Hash of the environment meshes and their clearances (the relation cache's key).
  std::uint64_t environment_hash = 0;
  coverage::TaskSettings task;  ///< the clearances the collision model is padded for
  MapConfig map_config;         ///< the reachability settings the map was asked with
  /// The map was asked with continuous joints left out of its joint-limit penalty
  /// (algorithm.continuous_joints: wrap; robot::ManipulabilitySettings::continuous_free).
  bool map_continuous_free = false;
  MapOrigin map_origin = MapOrigin::kBuilt;
  std::string map_file;      ///< the map's file ("" for a map given as an object)
  double map_seconds = 0.0;  ///< loading or building the map (s)
};

/// What is asked in a world (OMPL's ProblemDefinition): the target points, the candidate poses
/// valid in the transport configuration, and the run seed.
struct PreparedQuery {
  std::size_t candidates_total = 0;  ///< candidate poses before the transport filter
  std::vector<Eigen::Isometry3d> G;  ///< candidate poses valid in the transport configuration
  std::shared_ptr<const coverage::TargetPoints> targets;
  std::uint64_t seed = 1;
  mission::MissionSpec mission;  ///< Problem::mission
  /// Problem::target_surface cut into cells for the swept-coverage figures (null: no surface),
  /// and the footprint width they were cut for (m; robot config tool.width, else 2 x
  /// coverage_radius).
  std::shared_ptr<const coverage::SurfaceCells> surface_cells;
  /// Problem::target_surface (null: none), sliced by the raster step (pipeline/raster.hpp).
  std::shared_ptr<const geometry::TriangleMesh> target_surface;
  double footprint_width = 0.0;
};

/// A world and a query: everything plan() needs, built once and shared read-only.
struct PreparedProblem : PreparedWorld, PreparedQuery {
  double prepare_seconds = 0.0;  ///< everything in prepare() (s)
};

/// The collision model's padding for @p task: clearance for the links, tool_clearance for the
/// end effector (clearance_exempt_links, unset: the tool link's rigid body).
collision::PaddingSettings paddingOf(const coverage::TaskSettings& task);

/// True when @p a and @p b build the same world (the same clearance settings), so a prepared
/// problem of one serves the other.
bool sameWorldTask(const coverage::TaskSettings& a, const coverage::TaskSettings& b);

/// Builds the collision model (padded by @p task's clearances, paddingOf) and the state
/// validator, after motion::limitsOf. The map stays unset (attachMap).
/// @throws InvalidArgument for a missing robot; ParseError naming the robot config (or
/// InvalidArgument for a robot built in code) and the first planning joint without a usable
/// velocity or acceleration limit.
PreparedWorld prepareWorld(std::shared_ptr<const robot::RobotModel> robot,
                           std::vector<collision::EnvironmentMesh> environment,
                           const coverage::TaskSettings& task);

/// Sets @p world's map: @p problem's map or map file (checked, checkMap), else the map cache's
/// map for @p map (loaded or built and stored). @p continuous_free (prepare: algorithm.
/// continuous_joints wrap): a built map leaves continuous joints out of its joint-limit penalty
/// (a map of its own in the cache when the robot has continuous planning joints).
/// @throws ParseError naming the map file for a map that does not match (checkMap)
void attachMap(PreparedWorld& world, const Problem& problem, const MapConfig& map,
               const StatusCallback& status = {}, bool continuous_free = false);

/// A map given by the user must have been built for @p collision's robot, with its
/// allowed-collision pairs and this map version, and with every reachability.* setting of
/// @p given_keys as @p wanted says. @p file names the map in the error ("" for a map object),
/// @p source the settings' file.
/// @throws ParseError (file) or InvalidArgument (no file) naming what differs
void checkMap(const reachability::ReachabilityMap& map, const collision::CollisionModel& collision,
              const MapConfig& wanted, const GivenKeys& given_keys, const std::string& file,
              const std::string& source);

/// The candidate poses of @p problem: its poses, then its grids' poses.
std::vector<Eigen::Isometry3d> candidatePoses(const Problem& problem);

/// The query of @p poses in @p world: the poses where the robot in its transport configuration
/// is valid, and @p targets. @throws ParseError (@p source) or InvalidArgument (no source) when
/// none of the poses is valid.
PreparedQuery prepareQuery(const PreparedWorld& world, const std::vector<Eigen::Isometry3d>& poses,
                           std::shared_ptr<const coverage::TargetPoints> targets,
                           std::uint64_t seed, const std::string& source = "");

/// The target points of @p problem for @p config's seed: its points, else
/// algorithm.target_points drawn from its target surface. @throws InvalidArgument for none.
std::shared_ptr<const coverage::TargetPoints> targetsOf(const Problem& problem,
                                                        const PlannerConfig& config);

/// Options of prepare().
struct PrepareOptions {
  StatusCallback status;
  /// A problem prepared before: its world (and candidate poses) are reused when it was built for
  /// the same robot, environment, clearances and map settings (the caller guarantees that the
  /// Problem is the same); only the targets are drawn anew.
  const PreparedProblem* previous = nullptr;
};

/// The world and the query of @p problem with @p config's settings, in this order: collision
/// model and validator, candidate poses (ParseError or InvalidArgument when none is valid),
/// target points for config.seed, map (attachMap). The CLI and the Python module both call it.
/// @throws InvalidArgument for a missing robot or targets; as attachMap, prepareQuery
PreparedProblem prepare(const Problem& problem, const PlannerConfig& config,
                        const PrepareOptions& options = {});

/// @p prepared for another seed: only the target points depend on the seed, so the world and
/// the candidate poses are shared.
PreparedProblem reseed(const PreparedProblem& prepared, const Problem& problem,
                       const PlannerConfig& config);

/// @p count target points drawn area-weighted from @p surface with the run seed @p seed (the
/// same points the CLI plans for that seed).
std::shared_ptr<const coverage::TargetPoints> sampleTargets(const geometry::TriangleMesh& surface,
                                                            int count, std::uint64_t seed);

/// Builds the reachability map of @p collision with @p map settings (no cache).
std::shared_ptr<const reachability::ReachabilityMap> buildMapOf(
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

/// Algorithm 1's settings in @p config (the map relation's orientation is the relation
/// strategy's).
placement::CombinedSettings combinedSettings(const PlannerConfig& config);

}  // namespace placecover::pipeline
