// Relation "verified": the verified planner (mode best) with the selector and improve step the
// config names.
#include "placecover/pipeline/problem.hpp"
#include "placecover/pipeline/registry.hpp"

namespace placecover::pipeline {

namespace {
class VerifiedRelation : public RelationStrategy {
 public:
  placement::Solution plan(const placement::CombinedProblem& problem, const PlannerConfig& config,
                           const coverage::CoveragePlanners& planners,
                           const placement::CombinedProgress& progress) const override {
    return placement::planVerified(problem, combinedSettings(config), verifiedPlanSettings(config),
                                   planners, progress);
  }
};
}  // namespace

std::shared_ptr<const RelationStrategy> makeVerifiedRelation(const PlannerConfig& /*config*/) {
  return std::make_shared<const VerifiedRelation>();
}

}  // namespace placecover::pipeline
