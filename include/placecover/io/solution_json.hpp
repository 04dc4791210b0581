#pragma once
/// @file
/// solution.json (fields listed in docs/solution-format.md and the DESIGN's CLI contract).

#include <nlohmann/json.hpp>

#include "placecover/io/scenario_run.hpp"

namespace placecover::io {

/// The resolved settings of @p scenario (solution.json key `config`).
nlohmann::json configToJson(const Scenario& scenario);

/// The solution document: metrics, partial solutions (base pose, guards, trajectory), target
/// points, candidate poses with their initial reachable-point counts.
nlohmann::json solutionToJson(const PreparedScenario& prepared, const placement::Solution& sol);

/// Writes @p doc to @p path atomically (temp file + rename).
void writeJson(const std::filesystem::path& path, const nlohmann::json& doc);

}  // namespace placecover::io
