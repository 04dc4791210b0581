#pragma once
/// @file
/// The bound: the verified relation over every valid candidate pose (eager, cached on disk beside
/// it here) and the minimum number of placements that cover its coverable points (COIN-OR CBC).
/// `placecover bound`, `plan --bound`, `evaluate --bound` and Python's pc.bound call it; io only
/// writes bound.json.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "placecover/pipeline/problem.hpp"
#include "placecover/pipeline/settings.hpp"
#include "placecover/placement/set_cover.hpp"
#include "placecover/placement/verified_relation.hpp"

namespace placecover::pipeline {

/// Settings of computeBound.
struct BoundSettings {
  /// Extra coverage target as a fraction of all target points in (0, 1] (e.g. the paper's
  /// 0.967); 1 or unset: only the 100 %-of-coverable optimum.
  std::optional<double> coverage;
  double time_limit_s = 60.0;  ///< CBC limit per solve (s)
  bool use_cache = true;       ///< read/write the relation cache file
  /// kExhaustive: IK for every bound pair with many restarts (a reference for the default).
  placement::VerifyEffort effort = placement::VerifyEffort::kDefault;
};

/// The optimum (or bounds) for one coverage target.
struct CoverBound {
  double coverage = 1.0;  ///< target as a fraction of all target points
  bool feasible = true;   ///< false: fewer points are coverable than the target needs
  placement::SetCoverResult cover;
};

/// Result of computeBound.
struct BoundResult {
  CoverBound full;                    ///< every coverable point
  std::optional<CoverBound> partial;  ///< the extra coverage target
  std::size_t target_points = 0;
  std::size_t coverable_points = 0;  ///< points coverable from at least one pose
  std::size_t candidate_poses = 0;
  std::size_t bound_pairs = 0;    ///< pairs the reach bound allows
  std::size_t pairs_checked = 0;  ///< IK checks (0 when the relation came from the cache)
  std::size_t pairs_coverable = 0;
  bool from_cache = false;
  placement::VerifyEffort effort = placement::VerifyEffort::kDefault;
  std::string cache_file;
  double relation_s = 0.0;  ///< computing or loading the relation (s)
  double solve_s = 0.0;     ///< CBC (s)
  double total_s = 0.0;
};

/// @throws InvalidArgument for a coverage outside (0, 1] or a time limit <= 0 (checked before
/// any work, so the CLI can fail fast).
void checkBoundSettings(const BoundSettings& settings);

/// Hash of the values in @p config of the rows of @p table the verified relation depends on
/// (affectsRelation: every row of sections "", "task", "reachability" and the algorithm rows marked
/// `verification`), each by its key and value. A new such row changes the key by itself.
std::uint64_t relationSettingsKey(const PlannerConfig& config,
                                  const std::vector<const SettingRow*>& table = allSettings());

/// The relation cache key of @p prepared with @p config and @p effort: the robot, its
/// allowed-collision pairs, the environment, the target points, the candidate poses, the map
/// grid, relationSettingsKey() of @p config and the verification's fixed settings.
std::uint64_t relationKey(const PreparedProblem& prepared, const PlannerConfig& config,
                          placement::VerifyEffort effort);

/// Verifies every pose of @p prepared (@p config's verification settings, the effort of
/// @p settings) and solves the set cover. The relation is cached in the cache folder as
/// relation-<relationKey>.pcvr; a corrupt cache file is ignored and rewritten.
/// @throws InvalidArgument as checkBoundSettings, or for an unprepared problem
BoundResult computeBound(const PreparedProblem& prepared, const PlannerConfig& config,
                         const BoundSettings& settings, const StatusCallback& status = {});

}  // namespace placecover::pipeline
