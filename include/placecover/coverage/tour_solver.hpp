#pragma once
/// @file
/// Tour over the guard graph (the TSP step of Algorithm 3) behind a small interface.

#include <Eigen/Core>
#include <vector>

namespace placecover::coverage {

/// Orders the nodes of a complete metric graph into a closed tour.
class TourSolver {
 public:
  virtual ~TourSolver() = default;
  /// @param cost symmetric n x n metric (finite) cost matrix
  /// @param start node the tour starts and ends at
  /// @return node order starting with @p start, each node once (the return to start implied)
  virtual std::vector<int> solve(const Eigen::MatrixXd& cost, int start) const = 0;
};

/// The paper's 2-approximation: minimum spanning tree (Boost.Graph Prim) and its preorder walk
/// (children visited in ascending index order, so the result is deterministic).
class MstTourSolver : public TourSolver {
 public:
  std::vector<int> solve(const Eigen::MatrixXd& cost, int start) const override;
};

/// The MST preorder walk improved by 2-opt + Or-opt moves until none shortens it (at most
/// kPasses passes; no exact step, so cheaper than ExactLocalTourSolver on large tours). Never
/// longer than the MST walk.
class MstLocalTourSolver : public TourSolver {
 public:
  static constexpr int kPasses = 50;
  std::vector<int> solve(const Eigen::MatrixXd& cost, int start) const override;
};

/// Settings of ExactLocalTourSolver.
struct ExactLocalTourSettings {
  int max_exact_nodes = 13;  ///< Held-Karp up to this many nodes (O(2^n n^2)), local search above
  int max_passes = 50;       ///< improvement passes of the local search (each tries every move)
};

/// Exact tours on small graphs (Held-Karp dynamic programme, ties to the lexicographically
/// smallest choice), and above that the better of two local searches (2-opt + Or-opt moves of
/// segments of 1-3 nodes, first improvement, until no move improves) started from the
/// nearest-neighbour tour and from the MST preorder walk, so it is never worse than
/// MstTourSolver. Costs may be asymmetric and +infinity (a missing edge).
class ExactLocalTourSolver : public TourSolver {
 public:
  explicit ExactLocalTourSolver(ExactLocalTourSettings settings = {}) : settings_(settings) {}
  std::vector<int> solve(const Eigen::MatrixXd& cost, int start) const override;

 private:
  ExactLocalTourSettings settings_;
};

/// Improves the closed tour @p order (starting at its first node, which stays first) under
/// @p cost with 2-opt and Or-opt moves until none improves or @p max_passes passes ran.
/// Never returns a costlier tour.
std::vector<int> improveTour(const Eigen::MatrixXd& cost, std::vector<int> order, int max_passes);

/// Length of the closed tour @p order under @p cost.
double tourCost(const Eigen::MatrixXd& cost, const std::vector<int>& order);

/// All-pairs shortest path lengths (Floyd-Warshall) of a graph given as a cost matrix with
/// +infinity for missing edges; @p next receives the successor matrix for path recovery.
Eigen::MatrixXd metricClosure(const Eigen::MatrixXd& cost, Eigen::MatrixXi& next);

/// Node sequence of the shortest path a -> b recovered from metricClosure's @p next.
std::vector<int> shortestPath(const Eigen::MatrixXi& next, int a, int b);

}  // namespace placecover::coverage
