#include "placecover/pipeline/registry.hpp"

#include <algorithm>

#include "placecover/core/error.hpp"
#include "placecover/coverage/edge_cost.hpp"

namespace placecover::pipeline {

// The factories of src/pipeline/strategies/.
#define PLACECOVER_GUARDS(name, factory, description) \
  std::shared_ptr<const coverage::GuardSampler> factory(const PlannerConfig&);
#define PLACECOVER_EDGES(name, factory, description) EdgePieces factory(const PlannerConfig&);
#define PLACECOVER_TOUR(name, factory, description) \
  std::shared_ptr<const coverage::TourSolver> factory(const PlannerConfig&);
#define PLACECOVER_RELATION(name, factory, description) \
  std::shared_ptr<const RelationStrategy> factory(const PlannerConfig&);
#define PLACECOVER_SELECTOR(name, factory, description) \
  placement::SelectorKind factory(const PlannerConfig&);
#define PLACECOVER_IMPROVE(name, factory, description) \
  placement::ImproveKind factory(const PlannerConfig&);
#include "strategies.def"
#undef PLACECOVER_GUARDS
#undef PLACECOVER_EDGES
#undef PLACECOVER_TOUR
#undef PLACECOVER_RELATION
#undef PLACECOVER_SELECTOR
#undef PLACECOVER_IMPROVE

// The setting rows of src/pipeline/strategies/ (the PLACECOVER_SETTINGS lines only).
#define PLACECOVER_GUARDS(name, factory, description)
#define PLACECOVER_EDGES(name, factory, description)
#define PLACECOVER_TOUR(name, factory, description)
#define PLACECOVER_RELATION(name, factory, description)
#define PLACECOVER_SELECTOR(name, factory, description)
#define PLACECOVER_IMPROVE(name, factory, description)
#define PLACECOVER_SETTINGS(kind, name, rows) SettingRows rows();
#include "strategies.def"
#undef PLACECOVER_SETTINGS

namespace {
struct DeclaredRows {
  std::string_view kind;
  std::string_view name;
  SettingRows (*rows)();
};
const DeclaredRows kDeclaredRows[] = {
#define PLACECOVER_SETTINGS(kind, name, rows) {kind, name, &(rows)},
#include "strategies.def"
#undef PLACECOVER_SETTINGS
};
}  // namespace
#undef PLACECOVER_GUARDS
#undef PLACECOVER_EDGES
#undef PLACECOVER_TOUR
#undef PLACECOVER_RELATION
#undef PLACECOVER_SELECTOR
#undef PLACECOVER_IMPROVE

const std::vector<StrategyInfo>& strategies() {
  static const std::vector<StrategyInfo> kAll = [] {
    std::vector<StrategyInfo> all = {
#define PLACECOVER_GUARDS(name, factory, description) {"guards", name, description, &(factory)},
#define PLACECOVER_EDGES(name, factory, description) \
  {"edges", name, description, nullptr, &(factory)},
#define PLACECOVER_TOUR(name, factory, description) \
  {"tour", name, description, nullptr, nullptr, &(factory)},
#define PLACECOVER_RELATION(name, factory, description) \
  {"relation", name, description, nullptr, nullptr, nullptr, &(factory)},
#define PLACECOVER_SELECTOR(name, factory, description) \
  {"selector", name, description, nullptr, nullptr, nullptr, nullptr, &(factory)},
#define PLACECOVER_IMPROVE(name, factory, description) \
  {"improve", name, description, nullptr, nullptr, nullptr, nullptr, nullptr, &(factory)},
#include "strategies.def"
#undef PLACECOVER_GUARDS
#undef PLACECOVER_EDGES
#undef PLACECOVER_TOUR
#undef PLACECOVER_RELATION
#undef PLACECOVER_SELECTOR
#undef PLACECOVER_IMPROVE
    };
    const std::vector<std::string_view> order = {"guards",   "edges",    "tour",
                                                 "relation", "selector", "improve"};
    std::stable_sort(all.begin(), all.end(), [&](const StrategyInfo& a, const StrategyInfo& b) {
      return std::find(order.begin(), order.end(), a.kind) <
             std::find(order.begin(), order.end(), b.kind);
    });
    for (StrategyInfo& s : all) {
      for (const DeclaredRows& d : kDeclaredRows) {
        if (d.kind == s.kind && d.name == s.name) s.settings = d.rows();
      }
    }
    return all;
  }();
  return kAll;
}

std::vector<std::string> strategyNames(std::string_view kind) {
  std::vector<std::string> names;
  for (const StrategyInfo& s : strategies()) {
    if (s.kind == kind) names.emplace_back(s.name);
  }
  return names;
}

const StrategyInfo& findStrategy(std::string_view kind, std::string_view name) {
  for (const StrategyInfo& s : strategies()) {
    if (s.kind == kind && s.name == name) return s;
  }
  std::string list;
  for (const auto& n : strategyNames(kind)) list += (list.empty() ? "" : " | ") + n;
  throw InvalidArgument("unknown " + std::string(kind) + " '" + std::string(name) + "' (expected " +
                        list + ")");
}

coverage::CoveragePlanners makePlanners(const PlannerConfig& config) {
  const AlgorithmConfig& al = config.algorithm;
  coverage::CoveragePlanners planners;
  planners.guards = findStrategy("guards", al.guards).guards(config);
  EdgePieces edges = findStrategy("edges", al.edges).edges(config);
  planners.edges = std::move(edges.solver);
  planners.strategy = std::move(edges.strategy);
  planners.tour = findStrategy("tour", al.tour).tour(config);
  planners.prune_guards = al.prune_guards;
  if (al.path_cost == "time") {
    planners.cost = std::make_shared<const coverage::ExecutionTimeCost>(al.blend_deviation);
  }
  return planners;
}

std::shared_ptr<const RelationStrategy> makeRelation(const PlannerConfig& config) {
  return findStrategy("relation", config.algorithm.relation).relation(config);
}

placement::VerifiedPlanSettings verifiedPlanSettings(const PlannerConfig& config) {
  const AlgorithmConfig& al = config.algorithm;
  placement::VerifiedPlanSettings vs;
  vs.selector = findStrategy("selector", al.selector).selector(config);
  vs.improve = findStrategy("improve", al.improve).improve(config);
  vs.verify.reach_dilation = al.reach_dilation;
  vs.verify.ik.max_attempts = al.verify_ik_attempts;
  vs.verify.ik.wrap_continuous = al.continuous_joints == "wrap";  // as the guard sampler's IK
  vs.verify.slack_fraction = al.verify_slack;
  vs.verify.slack_disc = al.verify_slack_disc;
  vs.verify.quick_reject = al.verify_quick_reject;
  vs.prune_redundant = al.prune_redundant;
  vs.ilp_time_limit_s = al.ilp_time_limit;
  return vs;
}

}  // namespace placecover::pipeline
