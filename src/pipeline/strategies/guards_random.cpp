// Guard sampler "random": the paper's Algorithm 4.
#include "placecover/core/limits.hpp"
#include "placecover/coverage/guard_sampler.hpp"
#include "placecover/pipeline/registry.hpp"

namespace placecover::pipeline {

namespace {
constexpr SettingRow kRows[] = {
    number("algorithm.n_guards", "", PLACECOVER_FIELD(algorithm.n_guards), 10,
           closed(1, limits::kMaxGuardsPerPoint, true), "guard candidates per sampled point"),
    number("algorithm.f_max", "", PLACECOVER_FIELD(algorithm.f_max), 10,
           closed(1, limits::kMaxGuardFailures, true),
           "consecutive guard failures before stopping"),
    number("algorithm.guard_align", "rad", PLACECOVER_FIELD(algorithm.guard_align), 1.0,
           closed(0, 10),
           "a guard this far from the transport and its neighbours is re-solved near them")
        .perMode(0.0),
};
}  // namespace

SettingRows randomGuardSettings() { return rowsOf(kRows); }

std::shared_ptr<const coverage::GuardSampler> makeRandomGuards(const PlannerConfig& config) {
  coverage::RandomGuardSettings gs;
  gs.n_guards = config.algorithm.n_guards;
  gs.f_max = config.algorithm.f_max;
  gs.align_distance = config.algorithm.guard_align;
  gs.ik.wrap_continuous = config.algorithm.continuous_joints == "wrap";
  return std::make_shared<const coverage::RandomGuardSampler>(gs);
}

}  // namespace placecover::pipeline
