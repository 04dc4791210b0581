#include "placecover/coverage/tour_solver.hpp"

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/prim_minimum_spanning_tree.hpp>
#include <cmath>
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

namespace placecover::coverage {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = 1e-12;

std::vector<int> heldKarp(const Eigen::MatrixXd& c, int start) {
  const auto n = static_cast<int>(c.rows());
  std::vector<int> others;
  for (int v = 0; v < n; ++v) {
    if (v != start) others.push_back(v);
  }
  const int m = static_cast<int>(others.size());
  const std::size_t full = std::size_t{1} << m;
  // dp[mask * m + j]: cheapest path start -> (nodes of mask) ending at others[j] (j in mask).
  std::vector<double> dp(full * static_cast<std::size_t>(m), kInf);
  std::vector<int> parent(full * static_cast<std::size_t>(m), -1);
  auto at = [m](std::size_t mask, int j) { return mask * static_cast<std::size_t>(m) + j; };
  for (int j = 0; j < m; ++j) dp[at(std::size_t{1} << j, j)] = c(start, others[j]);
  for (std::size_t mask = 1; mask < full; ++mask) {
    for (int j = 0; j < m; ++j) {
      if (!(mask >> j & 1U)) continue;
      const double base = dp[at(mask, j)];
      if (base == kInf) continue;
      for (int k = 0; k < m; ++k) {
        if (mask >> k & 1U) continue;
        const std::size_t next = mask | (std::size_t{1} << k);
        const double v = base + c(others[j], others[k]);
        if (v < dp[at(next, k)] - kEps) {
          dp[at(next, k)] = v;
          parent[at(next, k)] = j;
        }
      }
    }
  }
  int best = -1;
  double best_cost = kInf;
  for (int j = 0; j < m; ++j) {
    const double v = dp[at(full - 1, j)] + c(others[j], start);
    if (best < 0 || v < best_cost - kEps) {
      best = j;
      best_cost = v;
    }
  }
  if (!std::isfinite(best_cost)) return {};  // no finite tour: the caller falls back
  std::vector<int> rev;
  std::size_t mask = full - 1;
  for (int j = best; j >= 0;) {
    rev.push_back(others[j]);
    const int p = parent[at(mask, j)];
    mask &= ~(std::size_t{1} << j);
    j = p;
  }
  std::vector<int> order{start};
  order.insert(order.end(), rev.rbegin(), rev.rend());
  return order;
}

std::vector<int> nearestNeighbour(const Eigen::MatrixXd& c, int start) {
  const auto n = static_cast<int>(c.rows());
  std::vector<char> used(static_cast<std::size_t>(n), 0);
  std::vector<int> order{start};
  used[static_cast<std::size_t>(start)] = 1;
  for (int step = 1; step < n; ++step) {
    const int v = order.back();
    int best = -1;
    for (int w = 0; w < n; ++w) {
      if (used[static_cast<std::size_t>(w)]) continue;
      if (best < 0 || c(v, w) < c(v, best) - kEps) best = w;
    }
    used[static_cast<std::size_t>(best)] = 1;
    order.push_back(best);
  }
  return order;
}

// The tour with positions [i, j] reversed (2-opt) or the segment [i, i + len) moved before
// position k (Or-opt), both keeping position 0.
std::vector<int> reversed(const std::vector<int>& t, std::size_t i, std::size_t j) {
  std::vector<int> out = t;
  std::reverse(out.begin() + static_cast<std::ptrdiff_t>(i),
               out.begin() + static_cast<std::ptrdiff_t>(j) + 1);
  return out;
}

std::vector<int> moved(const std::vector<int>& t, std::size_t i, std::size_t len, std::size_t k,
                       bool flip) {
  std::vector<int> seg(t.begin() + static_cast<std::ptrdiff_t>(i),
                       t.begin() + static_cast<std::ptrdiff_t>(i + len));
  if (flip) std::reverse(seg.begin(), seg.end());
  std::vector<int> rest;
  for (std::size_t p = 0; p < t.size(); ++p) {
    if (p < i || p >= i + len) rest.push_back(t[p]);
  }
  const std::size_t at = k > i ? k - len : k;
  rest.insert(rest.begin() + static_cast<std::ptrdiff_t>(at), seg.begin(), seg.end());
  return rest;
}
}  // namespace

std::vector<int> improveTour(const Eigen::MatrixXd& cost, std::vector<int> order, int max_passes) {
  const std::size_t n = order.size();
  if (n < 4) return order;
  double best = tourCost(cost, order);
  for (int pass = 0; pass < max_passes; ++pass) {
    bool improved = false;
    auto tryTour = [&](std::vector<int> cand) {
      const double c = tourCost(cost, cand);
      const bool better = std::isfinite(best) ? c < best - 1e-9 * std::max(1.0, best) : c < best;
      if (better) {
        best = c;
        order = std::move(cand);
        improved = true;
      }
    };
    for (std::size_t i = 1; i + 1 < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) tryTour(reversed(order, i, j));
    }
    for (std::size_t len = 1; len <= 3; ++len) {
      for (std::size_t i = 1; i + len <= n; ++i) {
        for (std::size_t k = 1; k <= n; ++k) {
          if (k >= i && k <= i + len) continue;
          tryTour(moved(order, i, len, k, false));
          if (len > 1) tryTour(moved(order, i, len, k, true));
        }
      }
    }
    if (!improved) break;
  }
  return order;
}

std::vector<int> ExactLocalTourSolver::solve(const Eigen::MatrixXd& cost, int start) const {
  const auto n = static_cast<int>(cost.rows());
  if (n <= 1) return {start};
  if (n <= settings_.max_exact_nodes) {
    std::vector<int> exact = heldKarp(cost, start);
    if (!exact.empty()) return exact;
  }
  std::vector<int> a = improveTour(cost, nearestNeighbour(cost, start), settings_.max_passes);
  std::vector<int> walk = MstTourSolver().solve(cost, start);
  if (walk.size() != static_cast<std::size_t>(n)) return a;  // infinite costs split the tree
  std::vector<int> b = improveTour(cost, std::move(walk), settings_.max_passes);
  return tourCost(cost, b) < tourCost(cost, a) - kEps ? b : a;
}

std::vector<int> MstLocalTourSolver::solve(const Eigen::MatrixXd& cost, int start) const {
  return improveTour(cost, MstTourSolver().solve(cost, start), kPasses);
}

}  // namespace placecover::coverage
