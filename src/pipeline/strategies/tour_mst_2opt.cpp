// Tour solver "mst_2opt": the paper's MST preorder walk, then 2-opt + Or-opt moves until none
// shortens it (no exact step; cheaper than exact_2opt on large placements).
#include "placecover/coverage/tour_solver.hpp"
#include "placecover/pipeline/registry.hpp"

namespace placecover::pipeline {

namespace {
class MstLocalTourSolver : public coverage::TourSolver {
 public:
  std::vector<int> solve(const Eigen::MatrixXd& cost, int start) const override {
    return coverage::improveTour(cost, coverage::MstTourSolver().solve(cost, start), kPasses);
  }

 private:
  static constexpr int kPasses = 50;
};
}  // namespace

std::shared_ptr<const coverage::TourSolver> makeMstLocalTour(const PlannerConfig& /*config*/) {
  return std::make_shared<const MstLocalTourSolver>();
}

}  // namespace placecover::pipeline
