// Relations "map" and "map_oriented": the paper's Algorithm 1 on the map relation (Algorithm 2),
// by position or with the tool facing the surface, with the paper's greedy placement choice.
#include "placecover/pipeline/problem.hpp"
#include "placecover/pipeline/registry.hpp"

namespace placecover::pipeline {

namespace {
class MapRelation : public RelationStrategy {
 public:
  MapRelation(bool oriented, const char* name) : oriented_(oriented), name_(name) {}

  placement::Solution plan(const placement::CombinedProblem& problem, const PlannerConfig& config,
                           const coverage::CoveragePlanners& planners,
                           const placement::CombinedProgress& progress) const override {
    placement::CombinedSettings cs = combinedSettings(config);
    cs.relation.use_orientation = oriented_;
    placement::Solution sol = placement::planCombined(
        problem, cs, planners, placement::GreedyPlacementSelector(), progress);
    sol.selection.relation = name_;
    return sol;
  }

 private:
  bool oriented_;
  const char* name_;
};
}  // namespace

std::shared_ptr<const RelationStrategy> makeMapRelation(const PlannerConfig& /*config*/) {
  return std::make_shared<const MapRelation>(false, "map");
}

std::shared_ptr<const RelationStrategy> makeOrientedMapRelation(const PlannerConfig& /*config*/) {
  return std::make_shared<const MapRelation>(true, "map_oriented");
}

}  // namespace placecover::pipeline
