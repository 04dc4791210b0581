#pragma once
/// @file
/// Small edits of planned partial solutions shared by the verified planner's pruning and the
/// mission's local search (pipeline/mission_search.hpp).

#include "placecover/coverage/coverage_types.hpp"
#include "placecover/placement/combined_planner.hpp"

namespace placecover::placement {

/// Adds one coverage planning call's counters and times to @p sol's totals.
void addPlanTotals(Solution& sol, const coverage::CoveragePlan& plan);

/// Hands point @p t to the guard of @p plan nearest to it (that guard's and the plan's covered
/// lists), unless the plan lists it already.
void handToNearestGuard(coverage::CoveragePlan& plan, int t, const coverage::TargetPoints& targets);

}  // namespace placecover::placement
