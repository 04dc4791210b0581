#pragma once
/// @file
/// Planner strategies by name. Each strategy is one file in src/pipeline/strategies/ with a
/// factory, registered by one line of src/pipeline/strategies.def (docs/architecture.md shows the
/// steps). Kinds: "guards" (GuardSampler), "edges" (EdgeSolver + EdgeStrategy), "tour"
/// (TourSolver), and the placement choices "relation", "selector" and "improve", which the
/// pipeline's plan() dispatches on.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "placecover/coverage/coverage_planner.hpp"
#include "placecover/pipeline/config.hpp"
#include "placecover/pipeline/settings.hpp"

namespace placecover::pipeline {

/// What an "edges" strategy provides: the solver of one edge and the order edges are planned in.
struct EdgePieces {
  std::shared_ptr<const coverage::EdgeSolver> solver;
  std::shared_ptr<const coverage::EdgeStrategy> strategy;
};

using GuardFactory = std::shared_ptr<const coverage::GuardSampler> (*)(const PlannerConfig&);
using EdgeFactory = EdgePieces (*)(const PlannerConfig&);
using TourFactory = std::shared_ptr<const coverage::TourSolver> (*)(const PlannerConfig&);

/// One registered strategy.
struct StrategyInfo {
  std::string_view kind;          ///< "guards", "edges", "tour", "relation", "selector", "improve"
  std::string_view name;          ///< the config value, e.g. "exact_2opt"
  std::string_view description;   ///< one line for `plan --list`
  GuardFactory guards = nullptr;  ///< set for kind "guards"
  EdgeFactory edges = nullptr;    ///< set for kind "edges"
  TourFactory tour = nullptr;     ///< set for kind "tour"
  /// The setting rows the strategy declares (strategies.def: PLACECOVER_SETTINGS), listed by
  /// `plan --list` under its name; several strategies may share rows.
  SettingRows settings = {};
};

/// Every registered strategy, kinds in the order above, names in registration order.
const std::vector<StrategyInfo>& strategies();

/// The names registered for @p kind.
std::vector<std::string> strategyNames(std::string_view kind);

/// The strategy @p kind / @p name. @throws InvalidArgument "unknown <kind> '<name>' (expected
/// a | b)".
const StrategyInfo& findStrategy(std::string_view kind, std::string_view name);

/// The coverage planner pieces @p config names (algorithm.guards, .edges, .tour, .prune_guards).
/// @throws InvalidArgument for a name that is not registered.
coverage::CoveragePlanners makePlanners(const PlannerConfig& config);

}  // namespace placecover::pipeline
