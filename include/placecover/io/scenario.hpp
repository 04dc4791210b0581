#pragma once
/// @file
/// Scenario YAML (docs/scenario-format.md) -> Scenario.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "placecover/collision/collision_model.hpp"
#include "placecover/coverage/coverage_types.hpp"
#include "placecover/placement/candidates.hpp"
#include "placecover/robot/robot_model.hpp"

namespace placecover::io {

/// A named target surface (world frame).
struct TargetSurface {
  std::string name;
  geometry::TriangleMesh mesh;
  /// The surface is solid: a box or mesh target (unless `obstacle: false`) or a rectangle with
  /// `obstacle: true` was added to Scenario::environment under its name; a `part` target is an
  /// environment item anyway.
  bool obstacle = false;
};

/// Algorithm parameters (the paper's names; units in the comments).
struct AlgorithmSettings {
  int target_points = 1200;  ///< |T|
  double lambda = 0.05;      ///< reachability-map quality threshold in [0, 1)
  /// Algorithm 2 queries the map by position only, as in the paper (false), or with the tool
  /// facing the surface (true; needs a densely sampled map).
  bool orientation_aware = false;
  int n_guards = 10;                       ///< guard candidates per sampled point
  int f_max = 10;                          ///< consecutive guard failures before stopping
  double edge_time_limit = 1.0;            ///< s, per BiRRT edge
  int simplification_steps = 0;            ///< OMPL shortcutting effort (0: OMPL's default)
  int max_placements = 0;                  ///< 0: no limit
  double coverage_target = 1.0;            ///< stop at this fraction of the points (1: all)
  std::uint64_t edge_max_samples = 20000;  ///< BiRRT sample budget per edge (0: time only)
  double edge_check_step = 0.01;           ///< rad or m: dense re-validation step of edge paths
  /// "paper": the published method bit for bit (map relation, greedy); "best" (default): the
  /// verified relation with the lazy greedy selector and redundancy pruning.
  std::string mode = "best";
  std::string selector = "lazy";      ///< greedy | lazy | ilp (mode paper: greedy)
  std::string relation = "verified";  ///< map | map_oriented | verified (mode paper: map*)
  std::string improve = "ilp";        ///< none | ilp: set-cover step after the greedy (verified)
  std::string edges = "birrt_lazy";   ///< birrt_eager (every pair, paper) | birrt_lazy
  std::string tour = "exact_2opt";    ///< mst (paper) | exact_2opt
  bool prune_guards = true;           ///< drop redundant guards before edges (mode best)
  int reach_dilation = 1;             ///< voxels added to the map's reach bound (verified)
  int verify_ik_attempts = 4;         ///< IK attempts per verified pair
  bool prune_redundant = true;        ///< drop redundant partial solutions (mode best)
  double ilp_time_limit = 10.0;       ///< s, CBC limit of selector ilp
  /// joint (paper) | tool (best): edge shortcuts must shorten the joint-space path or the tool
  /// path (the length the tour uses).
  std::string shortcut_cost = "tool";
};

/// How to obtain the reachability map.
struct ReachabilitySource {
  std::filesystem::path path;  ///< explicit map file; empty: use the cache
  double resolution = 0.05;    ///< m
  std::uint64_t samples = 1000000;
  int directions = 48;
  std::uint64_t seed = 0;
  /// Which of resolution, samples, directions, seed the scenario gives explicitly (an explicit
  /// map file must then have been built with that value).
  bool resolution_given = false;
  bool samples_given = false;
  bool directions_given = false;
  bool seed_given = false;
};

/// Environment clearance (m) of mode best when the scenario sets no task.clearance.
inline constexpr double kBestModeClearance = 0.01;

/// A loaded, validated scenario.
struct Scenario {
  std::string name;
  std::filesystem::path file;
  std::filesystem::path robot_file;
  std::shared_ptr<const robot::RobotModel> robot;
  /// World frame: the `environment` items, then the solid targets (TargetSurface::obstacle).
  std::vector<collision::EnvironmentMesh> environment;
  std::vector<TargetSurface> targets;             ///< world frame
  std::vector<Eigen::Isometry3d> explicit_poses;  ///< placements.poses
  std::vector<placement::GroundRegion> regions;   ///< placements.grid
  coverage::TaskSettings task;
  /// task.clearance was given; otherwise it is the mode's default (kBestModeClearance in mode
  /// best, 0 in mode paper, which had none).
  bool clearance_given = false;
  AlgorithmSettings algorithm;
  ReachabilitySource reachability;
  std::uint64_t seed = 1;
};

/// Loads a scenario. @throws ParseError naming the file and key for any bad input: missing
/// files, unknown keys, wrong types, non-finite or out-of-range values, empty targets, no
/// placement given.
Scenario loadScenario(const std::filesystem::path& path);

}  // namespace placecover::io
