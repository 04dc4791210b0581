#pragma once
/// @file
/// Turning a Scenario into a planning problem (collision model, validator, candidate poses,
/// target points, reachability map) and running the combined planner on it.

#include <functional>
#include <memory>
#include <string>

#include "placecover/io/scenario.hpp"
#include "placecover/pipeline/problem.hpp"
#include "placecover/placement/combined_planner.hpp"
#include "placecover/placement/verified_planner.hpp"
#include "placecover/reachability/reachability_map.hpp"

namespace placecover::io {

/// A scenario ready to plan: everything built once and shared read-only.
/// The pipeline::PreparedProblem part is what the planner sees; the rest is where it came from.
struct PreparedScenario : pipeline::PreparedProblem {
  Scenario scenario;
  std::uint64_t seed = 1;
  bool map_from_cache = false;
  std::string map_file;
  double map_seconds = 0.0;      ///< loading or building the map (s)
  double prepare_seconds = 0.0;  ///< everything in prepareScenario (s)
};

/// Status lines for the user (stderr), e.g. "building reachability map ...".
using StatusCallback = std::function<void(const std::string&)>;

/// Builds the problem of @p scenario with target points drawn from @p seed.
/// @throws Error when no candidate placement is valid in the transport configuration.
PreparedScenario prepareScenario(Scenario scenario, std::uint64_t seed,
                                 const StatusCallback& status = {});

/// The same problem for another seed: only the target points depend on the seed, so the
/// collision model, validator, candidate poses and map are shared with @p prepared.
PreparedScenario reseedScenario(const PreparedScenario& prepared, std::uint64_t seed);

/// The planner pieces the scenario's settings name (pipeline::makePlanners).
coverage::CoveragePlanners paperPlanners(const Scenario& scenario);

/// Settings of Algorithm 1 from the scenario.
placement::CombinedSettings combinedSettings(const Scenario& scenario, std::uint64_t seed);

/// Settings of the verified planner (mode best) from the scenario.
placement::VerifiedPlanSettings verifiedSettings(const Scenario& scenario);

/// Why @p solution covers no target point (empty when it covers some): one line naming the phase
/// that came up empty and its likely cause. Phases: "reachability relation" (no candidate pose
/// reaches a point according to the map, or the reach bound), "verification" (mode best: the
/// reach bound allows pairs but IK + validator found no valid configuration), "guard sampling"
/// (points reachable, but IK + validator found no guard), "trajectory planning" (guards found,
/// but no edge connected them to the transport configuration).
std::string noCoverageReason(const PreparedScenario& prepared, const placement::Solution& solution);

/// pipeline::plan() on a prepared scenario with @p planners, for its seed.
placement::Solution runPlanner(const PreparedScenario& prepared,
                               const coverage::CoveragePlanners& planners,
                               const placement::CombinedProgress& progress = {});

}  // namespace placecover::io
