#pragma once
/// @file
/// The one typed settings tree of a planner run (every setting once, with its unit and default)
/// and the rules that tie settings together (modes, strategy names).

#include <cstdint>
#include <string>

#include "placecover/coverage/coverage_types.hpp"

namespace placecover::pipeline {

/// Algorithm settings (the paper's names; units in the comments). The defaults are mode best's;
/// applyMode() sets a mode's defaults.
struct AlgorithmConfig {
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
  std::string guards = "random";      ///< guard sampler (registry kind "guards")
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

/// How a reachability map is built (when it is not given).
struct MapConfig {
  double resolution = 0.05;  ///< m, voxel edge
  std::uint64_t samples = 1000000;
  int directions = 48;
  std::uint64_t seed = 0;
};

/// Environment clearance (m) of mode best when no task.clearance is given.
inline constexpr double kBestModeClearance = 0.01;

/// Every setting of a run.
struct PlannerConfig {
  std::uint64_t seed = 1;  ///< run seed: target points and every random choice of the planner
  coverage::TaskSettings task{0.1, 0.35, 0.0, kBestModeClearance};
  AlgorithmConfig algorithm;
  MapConfig map;
};

/// Sets algorithm.mode to @p mode ("paper" | "best") with that mode's strategy and pruning
/// defaults; the clearance too unless @p keep_clearance. @throws InvalidArgument for another
/// name.
void applyMode(PlannerConfig& config, const std::string& mode, bool keep_clearance = false);

/// Checks the rules between settings (a name's strategy exists, mode paper uses the paper's
/// pieces, a selector other than greedy needs the verified relation, ...). @return the key
/// (e.g. "algorithm.selector") and the problem of the first broken rule, or an empty key.
struct ConfigProblem {
  std::string key;
  std::string what;
};
ConfigProblem checkConfig(const PlannerConfig& config);

/// checkConfig() as an exception. @throws InvalidArgument "key: what".
void validateConfig(const PlannerConfig& config);

}  // namespace placecover::pipeline
