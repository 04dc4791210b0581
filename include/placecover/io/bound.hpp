#pragma once
/// @file
/// `placecover bound`: the verified relation over every valid candidate pose (eager, cached on
/// disk) and the minimum number of placements that cover its coverable points (COIN-OR CBC).

#include <nlohmann/json.hpp>
#include <optional>

#include "placecover/io/scenario_run.hpp"
#include "placecover/placement/set_cover.hpp"
#include "placecover/placement/verified_relation.hpp"

namespace placecover::io {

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

/// Verifies every pose of @p prepared (scenario settings: reach dilation, IK attempts; the
/// effort of @p settings) and solves the set cover. The relation is cached under the cache folder
/// by a hash of everything it depends on (robot, environment, target points, poses, task,
/// verification settings and effort, map grid, seed); a corrupt cache file is ignored and
/// rewritten.
/// @throws InvalidArgument for a coverage outside (0, 1] or a time limit <= 0
BoundResult computeBound(const PreparedScenario& prepared, const BoundSettings& settings,
                         const StatusCallback& status = {});

/// The short form embedded in solution.json by `plan --bound` (key `bound`): status,
/// best_placements, optimum_placements (null unless proven), lower_bound, coverable_points,
/// pairs_checked, runtime_s.
nlohmann::json boundSummaryJson(const BoundResult& result);

/// bound.json: format "placecover-bound", optimum_placements, lower_bound, status, coverage,
/// coverable_points, pairs_checked, runtime_s, the chosen poses, and the partial target.
nlohmann::json boundToJson(const PreparedScenario& prepared, const BoundResult& result);

}  // namespace placecover::io
