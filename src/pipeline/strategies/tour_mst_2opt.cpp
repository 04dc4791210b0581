// Tour solver "mst_2opt": the paper's MST preorder walk, then 2-opt + Or-opt moves until none
// shortens it (coverage::MstLocalTourSolver).
#include "placecover/coverage/tour_solver.hpp"
#include "placecover/pipeline/registry.hpp"

namespace placecover::pipeline {

std::shared_ptr<const coverage::TourSolver> makeMstLocalTour(const PlannerConfig& /*config*/) {
  return std::make_shared<const coverage::MstLocalTourSolver>();
}

}  // namespace placecover::pipeline
