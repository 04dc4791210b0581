#pragma once
/// @file
/// Planner strategies by name. Each strategy has a factory in a file of src/pipeline/strategies/,
/// registered by one line of src/pipeline/strategies.def (docs/extending.md shows the steps); the
/// algorithms themselves live in their layer (coverage, placement). Kinds: "guards"
/// (GuardSampler), "edges" (EdgeSolver + EdgeStrategy), "tour" (TourSolver), "relation" (a
/// RelationStrategy: Algorithm 1 on the map relation or the verified planner), "selector" and
/// "improve" (the verified planner's placement choice). A name that is not registered is an
/// error, never a default.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "placecover/coverage/coverage_planner.hpp"
#include "placecover/pipeline/config.hpp"
#include "placecover/pipeline/settings.hpp"
#include "placecover/placement/combined_planner.hpp"
#include "placecover/placement/verified_planner.hpp"

namespace placecover::pipeline {

/// What an "edges" strategy provides: the solver of one edge and the order edges are planned in.
struct EdgePieces {
  std::shared_ptr<const coverage::EdgeSolver> solver;
  std::shared_ptr<const coverage::EdgeStrategy> strategy;
};

using GuardFactory = std::shared_ptr<const coverage::GuardSampler> (*)(const PlannerConfig&);
using EdgeFactory = EdgePieces (*)(const PlannerConfig&);
using TourFactory = std::shared_ptr<const coverage::TourSolver> (*)(const PlannerConfig&);

/// What a "relation" strategy does: plans the placements of a problem on its reachability
/// relation (the paper's Algorithm 1 on the map, or the verified planner).
class RelationStrategy {
 public:
  virtual ~RelationStrategy() = default;
  virtual placement::Solution plan(const placement::CombinedProblem& problem,
                                   const PlannerConfig& config,
                                   const coverage::CoveragePlanners& planners,
                                   const placement::CombinedProgress& progress) const = 0;
};

using RelationFactory = std::shared_ptr<const RelationStrategy> (*)(const PlannerConfig&);
/// A "selector" names how the verified planner chooses placements.
using SelectorFactory = placement::SelectorKind (*)(const PlannerConfig&);
/// An "improve" strategy names the verified planner's step after the selector.
using ImproveFactory = placement::ImproveKind (*)(const PlannerConfig&);

/// One registered strategy.
struct StrategyInfo {
  std::string_view kind;          ///< "guards", "edges", "tour", "relation", "selector", "improve"
  std::string_view name;          ///< the config value, e.g. "exact_2opt"
  std::string_view description;   ///< one line for `plan --list`
  GuardFactory guards = nullptr;  ///< set for kind "guards"
  EdgeFactory edges = nullptr;    ///< set for kind "edges"
  TourFactory tour = nullptr;     ///< set for kind "tour"
  RelationFactory relation = nullptr;  ///< set for kind "relation"
  SelectorFactory selector = nullptr;  ///< set for kind "selector"
  ImproveFactory improve = nullptr;    ///< set for kind "improve"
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

/// The relation strategy @p config names (algorithm.relation). @throws InvalidArgument for a
/// name that is not registered.
std::shared_ptr<const RelationStrategy> makeRelation(const PlannerConfig& config);

/// The verified planner's settings @p config names (algorithm.selector, .improve through the
/// registry; reach dilation, IK attempts, pruning, ILP time limit).
/// @throws InvalidArgument for a selector or improve name that is not registered.
placement::VerifiedPlanSettings verifiedPlanSettings(const PlannerConfig& config);

}  // namespace placecover::pipeline
