// Guard sampler "random": the paper's Algorithm 4.
#include "placecover/coverage/guard_sampler.hpp"
#include "placecover/pipeline/registry.hpp"

namespace placecover::pipeline {

std::shared_ptr<const coverage::GuardSampler> makeRandomGuards(const PlannerConfig& config) {
  coverage::RandomGuardSettings gs;
  gs.n_guards = config.algorithm.n_guards;
  gs.f_max = config.algorithm.f_max;
  return std::make_shared<const coverage::RandomGuardSampler>(gs);
}

}  // namespace placecover::pipeline
