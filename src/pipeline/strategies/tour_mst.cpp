// Tour solver "mst": the MST preorder walk of the paper.
#include "placecover/coverage/tour_solver.hpp"
#include "placecover/pipeline/registry.hpp"

namespace placecover::pipeline {

std::shared_ptr<const coverage::TourSolver> makeMstTour(const PlannerConfig& /*config*/) {
  return std::make_shared<const coverage::MstTourSolver>();
}

}  // namespace placecover::pipeline
