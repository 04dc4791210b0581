#pragma once
/// @file
/// Why a plan covers nothing: the phase that came up empty and its likely cause.

#include <string>
#include <vector>

#include "placecover/pipeline/problem.hpp"

namespace placecover::pipeline {

/// Why @p solution covers no target point (empty when it covers some): one line naming the phase
/// that came up empty and its likely cause. Phases: "reachability relation" (no candidate pose
/// reaches a point according to the map, or the reach bound), "verification" (mode best: the
/// reach bound allows pairs but IK + validator found no valid configuration), "guard sampling"
/// (points reachable, but IK + validator found no guard), "trajectory planning" (guards found,
/// but no edge connected them to the transport configuration). @p solid_targets: names of target
/// surfaces that are obstacles too (named as a likely cause of invalid guards).
std::string noCoverageReason(const PreparedProblem& prepared, const PlannerConfig& config,
                             const placement::Solution& solution,
                             const std::vector<std::string>& solid_targets = {});

}  // namespace placecover::pipeline
