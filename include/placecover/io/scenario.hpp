#pragma once
/// @file
/// Scenario YAML (docs/scenario-format.md) -> Scenario.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "placecover/collision/collision_model.hpp"
#include "placecover/coverage/coverage_types.hpp"
#include "placecover/pipeline/config.hpp"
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

/// Algorithm parameters (pipeline::AlgorithmConfig: the one definition, with units).
using AlgorithmSettings = pipeline::AlgorithmConfig;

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

using pipeline::kBestModeClearance;

/// A loaded, validated scenario.
struct Scenario {
  std::string name;
  std::filesystem::path file;
  std::string text;  ///< the scenario file as read (solution.json keeps it)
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

/// Loads a scenario from its YAML @p text, as loadScenario(@p path) would from a file holding
/// that text: relative files (robot config, meshes, map) resolve against @p path's folder and
/// errors name @p path (the file itself need not exist). Used by `placecover report` to rebuild
/// the scenario a plan recorded in solution.json (`inputs.scenario.text`).
/// @throws ParseError as loadScenario; also for malformed or empty @p text
Scenario loadScenarioText(const std::string& text, const std::filesystem::path& path);

}  // namespace placecover::io
