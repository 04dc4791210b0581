#pragma once
/// @file
/// pipeline::PlannerConfig <-> JSON ({"seed": 1, "task": {...}, "algorithm": {...},
/// "reachability": {...}}), every key from the settings table (pipeline/settings.hpp).

#include <nlohmann/json.hpp>
#include <string>

#include "placecover/pipeline/config.hpp"

namespace placecover::io {

/// Every setting of @p config, grouped by section.
nlohmann::json plannerConfigToJson(const pipeline::PlannerConfig& config);

/// Sets the settings @p doc names on @p config (others keep their values) by
/// pipeline::applySettings: a given algorithm.mode is applied first (its defaults), so
/// {"algorithm": {"mode": "paper"}} is mode paper; ranges, names and the rules between settings
/// are checked. @p given (optional) gains the keys @p doc sets and counts as given before.
/// @throws ParseError "source: key 'algorithm.n_guards': ..." for an unknown key, a value of the
///         wrong type, out of range or not a registered name, or a broken rule between settings
void plannerConfigFromJson(const nlohmann::json& doc, pipeline::PlannerConfig& config,
                           const std::string& source, pipeline::GivenKeys* given = nullptr);

}  // namespace placecover::io
