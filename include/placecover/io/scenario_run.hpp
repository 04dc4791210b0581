#pragma once
/// @file
/// A Scenario as the pipeline's problem and settings, and its prepared form (pipeline::prepare
/// does the work).

#include <memory>
#include <string>

#include "placecover/io/scenario.hpp"
#include "placecover/pipeline/problem.hpp"

namespace placecover::io {

using pipeline::StatusCallback;

/// A scenario ready to plan: the pipeline's prepared problem plus the scenario, the problem and
/// the settings it was prepared from (config.seed is the run's seed).
struct PreparedScenario : pipeline::PreparedProblem {
  Scenario scenario;
  pipeline::Problem problem;
  pipeline::PlannerConfig config;
};

/// The scenario as the pipeline's problem: robot, environment, the target surfaces (sampled per
/// seed), the candidate poses (placements.poses, then the grid), the map file and the
/// reachability keys the scenario gives; errors name the scenario file.
pipeline::Problem problemOf(const Scenario& scenario);

/// The names of the scenario's solid targets (the no-coverage diagnosis names them).
std::vector<std::string> solidTargets(const Scenario& scenario);

/// pipeline::prepare() of @p scenario with target points drawn from @p seed; @p previous (a
/// preparation of the same scenario file, maybe other settings) lends its world when its
/// clearances and map settings are the same.
/// @throws ParseError naming the scenario file when no candidate placement is valid in the
///         transport configuration, or naming the map file for a map that does not match
PreparedScenario prepareScenario(Scenario scenario, std::uint64_t seed,
                                 const StatusCallback& status = {},
                                 const PreparedScenario* previous = nullptr);

/// The same problem for another seed: only the target points depend on the seed, so the
/// collision model, validator, candidate poses and map are shared with @p prepared.
PreparedScenario reseedScenario(const PreparedScenario& prepared, std::uint64_t seed);

}  // namespace placecover::io
