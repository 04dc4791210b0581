#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>

#include "placecover/core/rng.hpp"
#include "placecover/coverage/tour_solver.hpp"

namespace placecover::coverage {
namespace {

double bruteForce(const Eigen::MatrixXd& c) {
  std::vector<int> order(static_cast<std::size_t>(c.rows()));
  std::iota(order.begin(), order.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do {
    best = std::min(best, tourCost(c, order));
  } while (std::next_permutation(order.begin() + 1, order.end()));
  return best;
}

TEST(MstTour, WithinTwiceTheOptimumOnRandomMetricInstances) {
  Rng rng(4);
  MstTourSolver solver;
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 3 + static_cast<int>(rng.below(6));
    std::vector<Eigen::Vector2d> pts(static_cast<std::size_t>(n));
    for (auto& p : pts) p = Eigen::Vector2d(rng.uniform(), rng.uniform());
    Eigen::MatrixXd c(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j)
        c(i, j) = (pts[static_cast<std::size_t>(i)] - pts[static_cast<std::size_t>(j)]).norm();
    }
    const auto order = solver.solve(c, 0);
    ASSERT_EQ(order.size(), static_cast<std::size_t>(n));
    EXPECT_EQ(order.front(), 0);
    std::vector<int> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    for (int i = 0; i < n; ++i) EXPECT_EQ(sorted[static_cast<std::size_t>(i)], i);
    const double opt = bruteForce(c);
    EXPECT_LE(tourCost(c, order), 2.0 * opt + 1e-12);
    EXPECT_GE(tourCost(c, order), opt - 1e-12);
  }
}

TEST(MetricClosure, RecoversShortestPathsThroughMissingEdges) {
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd c(3, 3);
  c << 0, 1, inf, 1, 0, 2, inf, 2, 0;
  Eigen::MatrixXi next;
  const Eigen::MatrixXd d = metricClosure(c, next);
  EXPECT_DOUBLE_EQ(d(0, 2), 3.0);
  EXPECT_EQ(shortestPath(next, 0, 2), (std::vector<int>{0, 1, 2}));
}

// mst_2opt: never worse than the MST walk it starts from, a valid tour from the start node.
TEST(MstLocalTour, NeverWorseThanTheMstWalk) {
  Rng rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 3 + trial % 9;
    std::vector<Eigen::Vector2d> p(static_cast<std::size_t>(n));
    for (auto& x : p) x = Eigen::Vector2d(rng.uniform(), rng.uniform());
    Eigen::MatrixXd cost(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) cost(i, j) = (p[i] - p[j]).norm();
    }
    const auto order = MstLocalTourSolver().solve(cost, 0);
    ASSERT_EQ(order.size(), static_cast<std::size_t>(n));
    EXPECT_EQ(order.front(), 0);
    std::vector<int> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::unique(sorted.begin(), sorted.end()), sorted.end());
    const auto mst = MstTourSolver().solve(cost, 0);
    EXPECT_LE(tourCost(cost, order), tourCost(cost, mst) + 1e-12);
  }
}

}  // namespace
}  // namespace placecover::coverage
