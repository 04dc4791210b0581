#include "placecover/coverage/coverage_planner.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <limits>

#include "placecover/core/rng.hpp"
#include "placecover/core/timer.hpp"

namespace placecover::coverage {

namespace {
constexpr std::uint64_t kEdgeStream = 0xed6e;

struct Graph {
  int n = 0;                    // node 0 = transport, node k = guard k-1
  std::vector<EdgePath> edges;  // upper triangle, index(i, j) for i < j
  std::size_t index(int i, int j) const {
    if (i > j) std::swap(i, j);
    return static_cast<std::size_t>(i) * static_cast<std::size_t>(n) + static_cast<std::size_t>(j);
  }
};

Graph buildGraph(const PlacementContext& ctx, const std::vector<Guard>& guards,
                 const EdgeSolver& solver, int& planned, int& solved) {
  Graph g;
  g.n = static_cast<int>(guards.size()) + 1;
  g.edges.resize(static_cast<std::size_t>(g.n) * static_cast<std::size_t>(g.n));
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < g.n; ++i) {
    for (int j = i + 1; j < g.n; ++j) pairs.emplace_back(i, j);
  }
  const auto& transport = ctx.validator->robot().transport();
  auto config = [&](int node) -> const Eigen::VectorXd& {
    return node == 0 ? transport : guards[static_cast<std::size_t>(node - 1)].q;
  };
  tbb::parallel_for(std::size_t{0}, pairs.size(), [&](std::size_t k) {
    const auto [i, j] = pairs[k];
    const std::uint64_t seed = deriveSeed(
        ctx.seed,
        {ctx.stream, kEdgeStream, static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(j)});
    g.edges[g.index(i, j)] = solver.connect(ctx, config(i), config(j), seed);
  });
  planned = static_cast<int>(pairs.size());
  solved = 0;
  for (const auto& [i, j] : pairs) solved += g.edges[g.index(i, j)].ok ? 1 : 0;
  return g;
}

// Nodes reachable from node 0 over solved edges, ascending.
std::vector<int> connectedToTransport(const Graph& g) {
  std::vector<char> seen(static_cast<std::size_t>(g.n), 0);
  std::vector<int> stack{0};
  seen[0] = 1;
  while (!stack.empty()) {
    const int v = stack.back();
    stack.pop_back();
    for (int w = 0; w < g.n; ++w) {
      if (!seen[static_cast<std::size_t>(w)] && w != v && g.edges[g.index(v, w)].ok) {
        seen[static_cast<std::size_t>(w)] = 1;
        stack.push_back(w);
      }
    }
  }
  std::vector<int> nodes;
  for (int v = 0; v < g.n; ++v) {
    if (seen[static_cast<std::size_t>(v)]) nodes.push_back(v);
  }
  return nodes;
}

// Appends the edge path a -> b (reversed when stored b -> a), skipping the shared first point.
void appendEdge(const Graph& g, int a, int b, CoveragePlan& plan, int guard_at_end) {
  const EdgePath& e = g.edges[g.index(a, b)];
  std::vector<Eigen::VectorXd> w = e.waypoints;
  if (a > b) std::reverse(w.begin(), w.end());
  for (std::size_t i = plan.trajectory.empty() ? 0 : 1; i < w.size(); ++i) {
    plan.trajectory.push_back(w[i]);
    plan.waypoint_guard.push_back(i + 1 == w.size() ? guard_at_end : -1);
  }
  plan.path_length_m += e.length_m;
}
}  // namespace

CoveragePlan planCoverage(const PlacementContext& ctx, const std::vector<int>& targets,
                          const CoveragePlanners& planners) {
  CoveragePlan plan;
  Stopwatch sw;
  const std::vector<Guard> selected = planners.guards->select(ctx, targets);
  plan.guard_seconds = sw.seconds();
  plan.selected_guards = static_cast<int>(selected.size());
  if (selected.empty()) return plan;

  sw.reset();
  const Graph g = buildGraph(ctx, selected, *planners.edges, plan.edges_planned, plan.edges_solved);
  plan.trajectory_seconds = sw.seconds();

  sw.reset();
  const std::vector<int> nodes = connectedToTransport(g);
  const auto m = static_cast<Eigen::Index>(nodes.size());
  if (m <= 1) {
    plan.tsp_seconds = sw.seconds();
    return plan;
  }
  Eigen::MatrixXd cost = Eigen::MatrixXd::Constant(m, m, std::numeric_limits<double>::infinity());
  for (Eigen::Index a = 0; a < m; ++a) {
    for (Eigen::Index b = 0; b < m; ++b) {
      const EdgePath& e =
          g.edges[g.index(nodes[static_cast<std::size_t>(a)], nodes[static_cast<std::size_t>(b)])];
      if (a != b && e.ok) cost(a, b) = e.length_m;
    }
  }
  Eigen::MatrixXi next;
  const Eigen::MatrixXd closure = metricClosure(cost, next);
  std::vector<int> order = planners.tour->solve(closure, 0);
  order.push_back(0);
  plan.tsp_seconds = sw.seconds();

  std::vector<char> visited(static_cast<std::size_t>(m), 0);
  for (std::size_t k = 0; k + 1 < order.size(); ++k) {
    const std::vector<int> hops = shortestPath(next, order[k], order[k + 1]);
    for (std::size_t h = 0; h + 1 < hops.size(); ++h) {
      const int a = nodes[static_cast<std::size_t>(hops[h])];
      const int b = nodes[static_cast<std::size_t>(hops[h + 1])];
      const int local_b = hops[h + 1];
      int guard_index = -1;
      if (b != 0 && !visited[static_cast<std::size_t>(local_b)]) {
        visited[static_cast<std::size_t>(local_b)] = 1;
        guard_index = static_cast<int>(plan.guards.size());
        plan.guards.push_back(selected[static_cast<std::size_t>(b - 1)]);
      }
      appendEdge(g, a, b, plan, guard_index);
    }
  }
  for (const Guard& guard : plan.guards) {
    plan.covered.insert(plan.covered.end(), guard.covered.begin(), guard.covered.end());
  }
  std::sort(plan.covered.begin(), plan.covered.end());
  plan.covered.erase(std::unique(plan.covered.begin(), plan.covered.end()), plan.covered.end());
  return plan;
}

}  // namespace placecover::coverage
