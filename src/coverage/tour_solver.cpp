#include "placecover/coverage/tour_solver.hpp"

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/prim_minimum_spanning_tree.hpp>
#include <limits>

namespace placecover::coverage {

std::vector<int> MstTourSolver::solve(const Eigen::MatrixXd& cost, int start) const {
  const auto n = static_cast<int>(cost.rows());
  if (n <= 1) return {start};
  using Graph =
      boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                            boost::property<boost::edge_weight_t, double>>;
  Graph g(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) boost::add_edge(i, j, cost(i, j), g);
  }
  std::vector<boost::graph_traits<Graph>::vertex_descriptor> pred(static_cast<std::size_t>(n));
  boost::prim_minimum_spanning_tree(g, pred.data(),
                                    boost::root_vertex(static_cast<std::size_t>(start)));
  std::vector<std::vector<int>> children(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) {
    const auto p = static_cast<int>(pred[static_cast<std::size_t>(v)]);
    if (v != start && p != v) children[static_cast<std::size_t>(p)].push_back(v);
  }
  std::vector<int> order;
  std::vector<int> stack{start};
  while (!stack.empty()) {
    const int v = stack.back();
    stack.pop_back();
    order.push_back(v);
    auto& ch = children[static_cast<std::size_t>(v)];
    std::sort(ch.begin(), ch.end());
    stack.insert(stack.end(), ch.rbegin(), ch.rend());
  }
  return order;
}

double tourCost(const Eigen::MatrixXd& cost, const std::vector<int>& order) {
  double c = 0.0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    c += cost(order[i], order[(i + 1) % order.size()]);
  }
  return c;
}

Eigen::MatrixXd metricClosure(const Eigen::MatrixXd& cost, Eigen::MatrixXi& next) {
  const auto n = cost.rows();
  Eigen::MatrixXd d = cost;
  next.resize(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    d(i, i) = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) {
      next(i, j) = std::isfinite(d(i, j)) ? static_cast<int>(j) : -1;
    }
  }
  for (Eigen::Index k = 0; k < n; ++k) {
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < n; ++j) {
        if (d(i, k) + d(k, j) < d(i, j)) {
          d(i, j) = d(i, k) + d(k, j);
          next(i, j) = next(i, k);
        }
      }
    }
  }
  return d;
}

std::vector<int> shortestPath(const Eigen::MatrixXi& next, int a, int b) {
  std::vector<int> path{a};
  if (a == b) return path;
  if (next(a, b) < 0) return {};
  while (a != b) {
    a = next(a, b);
    path.push_back(a);
  }
  return path;
}

}  // namespace placecover::coverage
