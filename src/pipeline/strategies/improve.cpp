// Improve steps "none" and "ilp": what the verified planner does with the selector's cover
// before planning (placement::ImproveKind).
#include "placecover/pipeline/registry.hpp"

namespace placecover::pipeline {

placement::ImproveKind makeNoImprove(const PlannerConfig& /*config*/) {
  return placement::ImproveKind::kNone;
}

placement::ImproveKind makeIlpImprove(const PlannerConfig& /*config*/) {
  return placement::ImproveKind::kIlp;
}

}  // namespace placecover::pipeline
