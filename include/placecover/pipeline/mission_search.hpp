#pragma once
/// @file
/// The mission step after timing (issue 24): the mission over the timed partial solutions, and
/// with `mission.objective: time` a local search over the cover that lowers setup + base travel
/// + arm time while every covered point stays covered.

#include "placecover/coverage/coverage_planner.hpp"
#include "placecover/pipeline/config.hpp"
#include "placecover/pipeline/problem.hpp"
#include "placecover/pipeline/timing.hpp"
#include "placecover/placement/combined_planner.hpp"

namespace placecover::pipeline {

/// Budgets of the local search (objective time).
struct MissionSearchSettings {
  int max_moves = 24;           ///< candidate moves planned (coverage planned, tour re-solved)
  int max_verified = 240;       ///< candidate poses verified (IK + validator) in all
  int candidates_per_spot = 8;  ///< best-estimate poses tried per placement or pair
  double min_gain_s = 1e-3;     ///< s a move's estimate must gain to be tried, and to be kept
};

/// The mission settings of @p p's runs: legs sampled in the box of every candidate pose (and the
/// start), so that a leg depends only on its endpoints and the seed.
mission::MissionSettings missionSettingsOf(const PreparedProblem& p);

/// Plans Solution::mission over the partials' base poses and execution times (pipeline::plan,
/// after timing): when the robot has a base model and the run was not interrupted, in mode best,
/// or in mode paper only with a scenario `mission:` section.
void planMissionOf(placement::Solution& solution, const PreparedProblem& p,
                   const PlannerConfig& config);

/// Objective time, instead of planMissionOf (same conditions): the mission of the plan's cover,
/// then a local search over the cover of @p solution on
/// setup_time x |S| + base travel + arm time. Moves: swap (a placement's points planned from
/// another candidate pose) and merge (two placements consecutive in the tour replaced by one
/// pose, which may be either's, planned for both point sets: a drop). A move is tried only when
/// its travel estimate with the new legs at their lower bounds (in the current order) gains
/// @p s.min_gain_s, best estimates first, at most s.candidates_per_spot poses per placement or
/// pair, s.max_verified poses verified and s.max_moves planned in all; the candidate pose must be
/// verified coverable for every point (the verified relation of mode best, same seed), its plan
/// must cover every point (coverage never drops), it is timed like the others and the tour is
/// re-solved (legs cached). A move is kept when the total falls by min_gain_s (first improvement);
/// the search ends when no move is left. Deterministic from the seed at any thread count; never
/// raises the total.
void improveMissionTime(placement::Solution& solution, const PreparedProblem& p,
                        const PlannerConfig& config, const coverage::CoveragePlanners& planners,
                        const TimingStepSettings& timing, const MissionSearchSettings& s = {});

}  // namespace placecover::pipeline
