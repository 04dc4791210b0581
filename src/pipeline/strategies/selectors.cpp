// Selectors "greedy", "lazy", "ilp": how the verified planner chooses its placements
// (placement::SelectorKind; the map relations choose greedily).
#include "placecover/pipeline/registry.hpp"

namespace placecover::pipeline {

placement::SelectorKind makeGreedySelector(const PlannerConfig& /*config*/) {
  return placement::SelectorKind::kGreedy;
}

placement::SelectorKind makeLazySelector(const PlannerConfig& /*config*/) {
  return placement::SelectorKind::kLazy;
}

placement::SelectorKind makeIlpSelector(const PlannerConfig& /*config*/) {
  return placement::SelectorKind::kIlp;
}

}  // namespace placecover::pipeline
