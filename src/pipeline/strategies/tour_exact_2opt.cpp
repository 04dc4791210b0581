// Tour solver "exact_2opt": Held-Karp on small tours, 2-opt + Or-opt above.
#include "placecover/coverage/tour_solver.hpp"
#include "placecover/pipeline/registry.hpp"

namespace placecover::pipeline {

std::shared_ptr<const coverage::TourSolver> makeExactLocalTour(const PlannerConfig& /*config*/) {
  return std::make_shared<const coverage::ExactLocalTourSolver>();
}

}  // namespace placecover::pipeline
