// Edge strategies "birrt_eager" (every guard pair, the paper) and "birrt_lazy" (lazy multi-goal
// planning), both over the BiRRT edge solver.
#include "placecover/coverage/birrt_edge_solver.hpp"
#include "placecover/coverage/guard_graph.hpp"
#include "placecover/pipeline/registry.hpp"

namespace placecover::pipeline {

namespace {
std::shared_ptr<const coverage::EdgeSolver> biRrt(const AlgorithmConfig& al) {
  coverage::BiRrtEdgeSettings es;
  es.time_limit = al.edge_time_limit;
  es.simplification_steps = al.simplification_steps;
  es.max_samples = al.edge_max_samples;
  es.revalidation_step = al.edge_check_step;
  es.shortcut_tool_cost = al.shortcut_cost == "tool";
  return std::make_shared<const coverage::BiRrtEdgeSolver>(es);
}
}  // namespace

EdgePieces makeEagerBiRrtEdges(const PlannerConfig& config) {
  return {biRrt(config.algorithm), std::make_shared<const coverage::EagerEdgeStrategy>()};
}

EdgePieces makeLazyBiRrtEdges(const PlannerConfig& config) {
  return {biRrt(config.algorithm), std::make_shared<const coverage::LazyEdgeStrategy>()};
}

}  // namespace placecover::pipeline
