#pragma once
/// @file
/// bound.json and solution.json's `bound` (the bound itself is pipeline::computeBound).

#include <nlohmann/json.hpp>

#include "placecover/io/scenario_run.hpp"
#include "placecover/pipeline/bound.hpp"

namespace placecover::io {

/// The short form embedded in solution.json by `plan --bound` (key `bound`): status,
/// best_placements, optimum_placements (null unless proven), lower_bound, coverable_points,
/// pairs_checked, runtime_s.
nlohmann::json boundSummaryJson(const pipeline::BoundResult& result);

/// bound.json: format "placecover-bound", optimum_placements, lower_bound, status, coverage,
/// coverable_points, pairs_checked, runtime_s, the chosen poses, and the partial target.
nlohmann::json boundToJson(const PreparedScenario& prepared, const pipeline::BoundResult& result);

}  // namespace placecover::io
