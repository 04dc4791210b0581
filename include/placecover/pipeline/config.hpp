#pragma once
/// @file
/// The one typed settings tree of a planner run (every setting once, with its unit and default)
/// and the rules that tie settings together (modes, strategy names).

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "placecover/coverage/coverage_types.hpp"

namespace placecover::pipeline {

/// Algorithm settings (the paper's names). Units, defaults per mode, ranges and meanings are the
/// rows of the settings table (src/pipeline/settings.cpp and the rows strategies declare);
/// PlannerConfig() sets mode best's defaults from them.
struct AlgorithmConfig {
  int target_points{};  ///< |T|
  double lambda{};      ///< reachability-map quality threshold
  /// Algorithm 2 queries the map by position only, as in the paper (false), or with the tool
  /// facing the surface (true; needs a densely sampled map).
  bool orientation_aware{};
  int n_guards{};              ///< guard candidates per sampled point (guards random)
  int f_max{};                 ///< consecutive guard failures before stopping (random)
  double guard_align{};        ///< rad: guards this far from their seeds are re-solved (0: off)
  double edge_time_limit{};    ///< s, per BiRRT edge (edges birrt_*)
  int simplification_steps{};  ///< OMPL shortcutting effort (edges birrt_*)
  int max_placements{};        ///< 0: no limit
  double coverage_target{};    ///< stop at this fraction of the points (1: all)
  std::uint64_t edge_max_samples{};  ///< BiRRT sample budget per edge (edges birrt_*)
  double edge_check_step{};          ///< rad or m: dense re-validation step of edge paths
  double blend_deviation{};  ///< rad or m per joint: largest blend deviation of the timing step
  /// stop | blend: the timing step passes every guard exactly, or blends a guard where the blend
  /// keeps the guard's share of the coverage (pipeline::TimingStepSettings::blend_guards).
  std::string guard_pass;
  /// s: the timing step checks every timed trajectory at this sampling step under the state
  /// validator (0: no check); pipeline::TimingStepSettings::sample_dt.
  double sample_check{};
  /// the timing step repairs invalid samples (shrinks the blend, or routes a detour around a
  /// thin contact on a straight segment); pipeline::TimingStepSettings::repair.
  bool sample_repair{};
  /// "paper": the published method bit for bit (map relation, greedy); "best" (default): the
  /// verified relation with the lazy greedy selector and redundancy pruning.
  std::string mode;
  std::string guards;        ///< guard sampler (registry kind "guards")
  std::string selector;      ///< registry kind "selector"
  std::string relation;      ///< registry kind "relation"
  std::string improve;       ///< registry kind "improve": the step after the selector
  std::string edges;         ///< registry kind "edges"
  std::string tour;          ///< registry kind "tour"
  bool prune_guards{};       ///< drop redundant guards before edges
  int reach_dilation{};      ///< voxels added to the map's reach bound (relation verified)
  int verify_ik_attempts{};  ///< IK attempts per verified pair (relation verified)
  /// fraction of coverage_radius: where the last IK attempt of a verified pair aims (relation
  /// verified; 0: at the point)
  double verify_slack{};
  /// the slack attempt aims at the whole slack disc around the point (relation verified)
  bool verify_slack_disc{};
  /// fewer IK attempts for verified pairs the first attempts show infeasible (relation verified)
  bool verify_quick_reject{};
  bool prune_redundant{};   ///< drop redundant partial solutions
  double ilp_time_limit{};  ///< s, CBC limit (selector ilp, improve ilp)
  /// joint | tool: edge shortcuts must shorten the joint-space path or the tool path (the
  /// length the tour uses); with path_cost time they reduce the execution time instead.
  std::string shortcut_cost;
  /// length | time: tours minimise the edges' tool path length, or their execution time
  /// (coverage::ExecutionTimeCost; shortcuts then reduce the execution time too).
  std::string path_cost;
  /// wrap | bounded: continuous planning joints wrap (SO(2): the short way round across +-pi,
  /// robot::JointSpace) or are planned as revolute joints inside [-pi, pi] (mode paper).
  std::string continuous_joints;
};

/// How a reachability map is built (when it is not given): scenario section `reachability`.
struct MapConfig {
  double resolution{};  ///< m, voxel edge
  std::uint64_t samples{};
  int directions{};
  std::uint64_t seed{};
};

/// The task type and its raster settings (issue 25): rows of section `task` (task.process,
/// task.overlap, task.process_speed, task.process_width, task.raster_direction,
/// task.max_joint_step), kept out of coverage::TaskSettings, which the guards read.
struct ProcessConfig {
  std::string kind;  ///< points | raster
  double overlap{};  ///< fraction of the width two neighbouring lines share
  double speed{};    ///< m/s: tool speed along the surface in raster passes
  double width{};    ///< m: footprint across a pass (0: robot config tool.width, else 2 delta)
  /// unset or [auto]: the patch's principal axis; [x, y, z]: the line direction
  std::optional<std::vector<std::string>> direction;
  double max_joint_step{};  ///< rad or m: largest joint change between two line samples
};

/// Environment clearance (m) of mode best when no task.clearance is given.
inline constexpr double kBestModeClearance = 0.01;

/// Every setting of a run.
struct PlannerConfig {
  /// Mode best's defaults (the rows of the settings table).
  PlannerConfig();
  std::uint64_t seed{};  ///< run seed: target points and every random choice of the planner
  coverage::TaskSettings task;
  AlgorithmConfig algorithm;
  MapConfig map;
  ProcessConfig process;
};

/// The keys of a config that the user gave ("task.clearance", "reachability.resolution").
using GivenKeys = std::set<std::string, std::less<>>;

/// Sets algorithm.mode to @p mode ("paper" | "best") and every setting a mode change sets to
/// that mode's default (the rows' ModeRule: the strategy choices and pruning; task.clearance
/// unless in @p given). In mode paper the relation is map_oriented when orientation_aware is set.
/// @throws InvalidArgument for another name.
void applyMode(PlannerConfig& config, const std::string& mode, const GivenKeys& given = {});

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
