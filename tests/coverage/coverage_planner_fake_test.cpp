// planCoverage (Algorithm 3) and pruneGuards with fake guard, edge and tour strategies.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "fake_planners.hpp"
#include "placecover/coverage/guard_graph.hpp"

namespace placecover::coverage {
namespace {

using testing::FakeEdgeSolver;
using testing::FakePlanners;
using testing::labelConfig;
using testing::labelOf;
using testing::ScriptedGuard;

PlacementContext planarContext(std::uint64_t stream = 4) {
  PlacementContext ctx;
  ctx.validator = testing::planarValidator();
  ctx.seed = 11;
  ctx.stream = stream;
  return ctx;
}

std::vector<int> labels(const std::vector<Guard>& guards) {
  std::vector<int> out;
  for (const Guard& g : guards) out.push_back(labelOf(g.q));
  return out;
}

// Labels of the node waypoints (not the edge midpoints) of a trajectory, in order.
std::vector<int> nodeLabels(const std::vector<Eigen::VectorXd>& trajectory) {
  std::vector<int> out;
  for (const auto& q : trajectory) {
    if (!testing::isMidpoint(q)) out.push_back(labelOf(q));
  }
  return out;
}

// The trajectory is a closed walk from the transport configuration over solved edges, every
// guard is marked exactly once at its own configuration, and the length is the walk's cost.
void expectClosedWalk(const PlacementContext& ctx, const CoveragePlan& plan,
                      const FakeEdgeSolver& edges, double (*cost)(int, int)) {
  const Eigen::VectorXd& transport = ctx.validator->robot().transport();
  ASSERT_GE(plan.trajectory.size(), 3U);
  EXPECT_EQ(plan.trajectory.front(), transport);
  EXPECT_EQ(plan.trajectory.back(), transport);
  ASSERT_EQ(plan.waypoint_guard.size(), plan.trajectory.size());
  std::vector<int> seen(plan.guards.size(), 0);
  for (std::size_t k = 0; k < plan.trajectory.size(); ++k) {
    const int g = plan.waypoint_guard[k];
    if (g < 0) continue;
    ASSERT_LT(static_cast<std::size_t>(g), plan.guards.size());
    ++seen[static_cast<std::size_t>(g)];
    EXPECT_EQ(plan.trajectory[k], plan.guards[static_cast<std::size_t>(g)].q);
  }
  for (int s : seen) EXPECT_EQ(s, 1);
  // Every edge is traversed whole and in the walking direction: node, its midpoint, node.
  for (std::size_t k = 0; k < plan.trajectory.size(); ++k) {
    const bool mid = testing::isMidpoint(plan.trajectory[k]);
    EXPECT_EQ(mid, k % 2 == 1) << "waypoint " << k;
    if (mid && k + 1 < plan.trajectory.size()) {
      EXPECT_DOUBLE_EQ(plan.trajectory[k][0],
                       0.5 * (plan.trajectory[k - 1][0] + plan.trajectory[k + 1][0]));
    }
  }
  const std::vector<int> nodes = nodeLabels(plan.trajectory);
  double length = 0.0;
  for (std::size_t h = 0; h + 1 < nodes.size(); ++h) {
    EXPECT_FALSE(edges.blocked(nodes[h], nodes[h + 1])) << nodes[h] << "-" << nodes[h + 1];
    length += cost(nodes[h], nodes[h + 1]);
  }
  EXPECT_NEAR(plan.path_length_m, length, 1e-12);
}

double absCost(int a, int b) { return std::abs(a - b); }

TEST(PlanCoverageFake, KeepsOnlyGuardsConnectedToTheTransportConfiguration) {
  const PlacementContext ctx = planarContext();
  FakePlanners f;
  f.guards->script(ctx.stream, {{1, {0, 1}}, {2, {2, 3}}, {3, {4}}});
  f.edges->isolate(2, 3);
  const CoveragePlan plan = planCoverage(ctx, {0, 1, 2, 3, 4}, f.planners());
  EXPECT_EQ(plan.selected_guards, 3);
  std::vector<int> kept = labels(plan.guards);  // in tour order
  std::sort(kept.begin(), kept.end());
  EXPECT_EQ(kept, (std::vector<int>{1, 3}));
  EXPECT_EQ(plan.covered, (std::vector<int>{0, 1, 4}));  // guard 2's points are not covered
  EXPECT_EQ(plan.edges_all_pairs, 6);
  EXPECT_EQ(plan.edges_planned, 6);
  EXPECT_EQ(plan.edges_solved, 3);
  const std::vector<int> nodes = nodeLabels(plan.trajectory);
  EXPECT_EQ(std::count(nodes.begin(), nodes.end(), 2), 0);
  expectClosedWalk(ctx, plan, *f.edges, absCost);
}

TEST(PlanCoverageFake, KeepsAGuardReachableOnlyThroughAnotherGuard) {
  const PlacementContext ctx = planarContext();
  FakePlanners f;
  f.guards->script(ctx.stream, {{1, {0}}, {2, {1}}, {3, {2}}});
  f.edges->block(0, 2);  // guard 2 only connects to guard 1
  f.edges->block(2, 3);
  const CoveragePlan plan = planCoverage(ctx, {0, 1, 2}, f.planners());
  std::vector<int> kept = labels(plan.guards);
  std::sort(kept.begin(), kept.end());
  EXPECT_EQ(kept, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(plan.covered, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(plan.edges_solved, 4);
  expectClosedWalk(ctx, plan, *f.edges, absCost);
}

TEST(PlanCoverageFake, GuardsConnectedOnlyToTheTransportAreVisitedThroughIt) {
  const PlacementContext ctx = planarContext();
  FakePlanners f;
  f.guards->script(ctx.stream, {{1, {0}}, {2, {1}}, {3, {2}}});
  f.edges->block(1, 2);
  f.edges->block(1, 3);
  f.edges->block(2, 3);
  const CoveragePlan plan = planCoverage(ctx, {0, 1, 2}, f.planners());
  EXPECT_EQ(plan.guards.size(), 3U);
  const std::vector<int> nodes = nodeLabels(plan.trajectory);
  EXPECT_EQ(std::count(nodes.begin(), nodes.end(), 0), 4);  // 0 g 0 g 0 g 0
  EXPECT_NEAR(plan.path_length_m, 12.0, 1e-12);
  expectClosedWalk(ctx, plan, *f.edges, absCost);
}

TEST(PlanCoverageFake, CoveredIsTheSortedUniqueUnionOfTheKeptGuardsPoints) {
  const PlacementContext ctx = planarContext();
  FakePlanners f;
  f.guards->script(ctx.stream, {{1, {5, 1}}, {2, {1, 3}}, {3, {7, 3, 0}}, {4, {9}}});
  f.edges->isolate(4, 4);
  // Point 8 is requested but no guard covers it; 9 only the unconnected guard 4.
  const CoveragePlan plan = planCoverage(ctx, {0, 1, 3, 5, 7, 8, 9}, f.planners());
  EXPECT_EQ(plan.covered, (std::vector<int>{0, 1, 3, 5, 7}));
  std::set<int> from_guards;
  for (const Guard& g : plan.guards) from_guards.insert(g.covered.begin(), g.covered.end());
  EXPECT_EQ(std::vector<int>(from_guards.begin(), from_guards.end()), plan.covered);
  // The guards keep what the sampler said they cover.
  for (const Guard& g : plan.guards) {
    if (labelOf(g.q) == 1) {
      EXPECT_EQ(g.covered, (std::vector<int>{5, 1}));
    }
  }
}

TEST(PlanCoverageFake, TourStartsAndEndsAtNodeZeroAndVisitsEveryGuardOnce) {
  const PlacementContext ctx = planarContext();
  FakePlanners f;
  f.guards->script(ctx.stream, {{1, {0}}, {2, {1}}, {3, {2}}, {4, {3}}});
  const CoveragePlan plan = planCoverage(ctx, {0, 1, 2, 3}, f.planners());
  ASSERT_EQ(f.tour->calls().size(), 1U);
  const auto call = f.tour->calls()[0];
  EXPECT_EQ(call.nodes, 5);
  EXPECT_EQ(call.start, 0);
  ASSERT_FALSE(call.order.empty());
  EXPECT_EQ(call.order.front(), 0);
  EXPECT_EQ(plan.guards.size(), 4U);
  expectClosedWalk(ctx, plan, *f.edges, absCost);
  EXPECT_NEAR(plan.path_length_m, 8.0, 1e-12);  // the optimum 0-1-2-3-4-0 of |a - b|
  EXPECT_EQ(plan.trajectory.size(), 11U);       // 5 edges of 3 waypoints sharing endpoints
}

TEST(PlanCoverageFake, GuardsFollowTheTourSolversOrder) {
  const PlacementContext ctx = planarContext();
  FakePlanners f({}, false, [](const Eigen::MatrixXd&, int) {
    return std::vector<int>{0, 3, 1, 2};
  });
  f.guards->script(ctx.stream, {{1, {0}}, {2, {1}}, {3, {2}}});
  const CoveragePlan plan = planCoverage(ctx, {0, 1, 2}, f.planners());
  EXPECT_EQ(labels(plan.guards), (std::vector<int>{3, 1, 2}));
  EXPECT_NEAR(plan.path_length_m, 3.0 + 2.0 + 1.0 + 2.0, 1e-12);
  expectClosedWalk(ctx, plan, *f.edges, absCost);
}

TEST(PlanCoverageFake, NoGuardsMeansNoEdgesNoTourAndAnEmptyPlan) {
  const PlacementContext ctx = planarContext();
  FakePlanners f;
  f.guards->script(ctx.stream, {{1, {7}}});  // covers nothing requested: dropped by the sampler
  const CoveragePlan plan = planCoverage(ctx, {0, 1}, f.planners());
  EXPECT_EQ(f.guards->calls().size(), 1U);
  EXPECT_EQ(plan.selected_guards, 0);
  EXPECT_TRUE(plan.guards.empty());
  EXPECT_TRUE(plan.covered.empty());
  EXPECT_TRUE(plan.trajectory.empty());
  EXPECT_EQ(plan.edges_planned, 0);
  EXPECT_EQ(plan.edges_all_pairs, 0);
  EXPECT_TRUE(f.edges->calls().empty());
  EXPECT_TRUE(f.tour->calls().empty());
}

TEST(PlanCoverageFake, GuardsConnectedOnlyToEachOtherGiveAnEmptyPlan) {
  const PlacementContext ctx = planarContext();
  FakePlanners f;
  f.guards->script(ctx.stream, {{1, {0}}, {2, {1}}});
  f.edges->block(0, 1);
  f.edges->block(0, 2);
  const CoveragePlan plan = planCoverage(ctx, {0, 1}, f.planners());
  EXPECT_EQ(plan.selected_guards, 2);
  EXPECT_TRUE(plan.guards.empty());
  EXPECT_TRUE(plan.covered.empty());
  EXPECT_TRUE(plan.trajectory.empty());
  EXPECT_TRUE(plan.waypoint_guard.empty());
  EXPECT_EQ(plan.path_length_m, 0.0);
  EXPECT_EQ(plan.edges_planned, 3);
  EXPECT_EQ(plan.edges_solved, 1);
  EXPECT_TRUE(f.tour->calls().empty());
}

TEST(PlanCoverageFake, PruningDropsARedundantGuardBeforeAnyEdgeIsPlanned) {
  const PlacementContext ctx = planarContext();
  const std::vector<ScriptedGuard> script{{1, {0, 1}}, {2, {1, 2}}, {3, {2, 3}}};
  FakePlanners plain;
  plain.guards->script(ctx.stream, script);
  const CoveragePlan all = planCoverage(ctx, {0, 1, 2, 3}, plain.planners());
  FakePlanners f;
  f.guards->script(ctx.stream, script);
  CoveragePlanners planners = f.planners();
  planners.prune_guards = true;
  const CoveragePlan plan = planCoverage(ctx, {0, 1, 2, 3}, planners);
  EXPECT_EQ(plan.selected_guards, 3);
  EXPECT_EQ(plan.guards_pruned, 1);
  EXPECT_EQ(plan.edges_all_pairs, 3);
  EXPECT_EQ(plan.edges_planned, 3);
  for (const auto& c : f.edges->calls()) {
    EXPECT_NE(c.a, 2);
    EXPECT_NE(c.b, 2);
  }
  std::vector<int> kept = labels(plan.guards);
  std::sort(kept.begin(), kept.end());
  EXPECT_EQ(kept, (std::vector<int>{1, 3}));
  EXPECT_EQ(plan.covered, all.covered);  // pruning never lowers coverage
  EXPECT_EQ(all.guards_pruned, 0);
  EXPECT_EQ(all.guards.size(), 3U);
}

TEST(PruneGuardsFake, DropsTheSmallestRedundantGuardFirstTiesToTheLaterOne) {
  auto guard = [](int label, std::vector<int> covered) {
    Guard g;
    g.q = labelConfig(label);
    g.covered = std::move(covered);
    return g;
  };
  // Each single is redundant at first; dropping them smallest-last-first keeps the big guard.
  EXPECT_EQ(labels(pruneGuards({guard(1, {0, 1, 2}), guard(2, {0}), guard(3, {1}), guard(4, {2})})),
            (std::vector<int>{1}));
  // Equal duplicates: the later one goes; the order of the rest is kept.
  EXPECT_EQ(labels(pruneGuards({guard(1, {4}), guard(2, {4, 5}), guard(3, {6}), guard(4, {4, 5})})),
            (std::vector<int>{2, 3}));
  // A guard covering nothing is redundant; a lone guard is not.
  EXPECT_EQ(labels(pruneGuards({guard(1, {}), guard(2, {3})})), (std::vector<int>{2}));
  EXPECT_EQ(labels(pruneGuards({guard(1, {3})})), (std::vector<int>{1}));
  EXPECT_TRUE(pruneGuards({}).empty());
}

TEST(PlanCoverageFake, EdgeSeedsDependOnlyOnSeedStreamAndPairNotOnThreads) {
  const std::vector<ScriptedGuard> script{{1, {0}}, {2, {1}}, {3, {2}}, {4, {3}}, {5, {4}}};
  auto run = [&](int threads, std::uint64_t stream) {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism,
                          static_cast<std::size_t>(threads));
    const PlacementContext ctx = planarContext(stream);
    FakePlanners f({}, /*jitter=*/true);
    f.guards->script(stream, script);
    const CoveragePlan plan = planCoverage(ctx, {0, 1, 2, 3, 4}, f.planners());
    return std::make_pair(plan, f.edges->calls());
  };
  const auto [one, one_calls] = run(1, 4);
  const auto [two, two_calls] = run(2, 4);
  EXPECT_EQ(one_calls, two_calls);
  EXPECT_EQ(one_calls.size(), 15U);
  EXPECT_EQ(labels(one.guards), labels(two.guards));
  EXPECT_EQ(one.trajectory, two.trajectory);
  EXPECT_EQ(one.path_length_m, two.path_length_m);
  // Another placement stream draws other seeds for the same pairs.
  const auto other = run(1, 5).second;
  ASSERT_EQ(other.size(), one_calls.size());
  for (std::size_t k = 0; k < other.size(); ++k) {
    EXPECT_EQ(other[k].a, one_calls[k].a);
    EXPECT_EQ(other[k].b, one_calls[k].b);
    EXPECT_NE(other[k].seed, one_calls[k].seed);
  }
}

// Chord between labels on the planar arm: the tool at q = (0.3 label, 0) lies on a circle of
// radius 1.5 m, so this is the lazy strategy's straight-line bound (tight).
double chord(int a, int b) { return 3.0 * std::sin(0.5 * testing::kLabelStep * std::abs(a - b)); }

TEST(PlanCoverageFake, LazyStrategyPlansFewerEdgesWithTheSameSeedsAndMatchesTheEagerPlan) {
  const PlacementContext ctx = planarContext();
  std::vector<ScriptedGuard> script;
  for (int k = 1; k <= 7; ++k) script.push_back({k, {k}});  // label k is graph node k
  auto run = [&](bool lazy) {
    FakePlanners f(chord);
    f.guards->script(ctx.stream, script);
    f.edges->isolate(5, 7);
    CoveragePlanners planners = f.planners();
    if (lazy) planners.strategy = std::make_shared<LazyEdgeStrategy>();
    const CoveragePlan plan = planCoverage(ctx, {1, 2, 3, 4, 5, 6, 7}, planners);
    EXPECT_EQ(static_cast<std::size_t>(plan.edges_planned), f.edges->calls().size());
    expectClosedWalk(ctx, plan, *f.edges, chord);
    return std::make_pair(plan, f.edges->calls());
  };
  const auto [eager, eager_calls] = run(false);
  const auto [lazy, lazy_calls] = run(true);
  EXPECT_EQ(eager.edges_planned, 28);
  // The tour edges plus the spare edges of single-edge rounds (LazyEdgeStrategy::kMinBatch).
  EXPECT_LE(lazy.edges_planned, 15);
  EXPECT_EQ(lazy.edges_all_pairs, 28);
  EXPECT_EQ(lazy.covered, (std::vector<int>{1, 2, 3, 4, 6, 7}));  // guard 5 is unconnected
  EXPECT_EQ(lazy.covered, eager.covered);
  EXPECT_NEAR(lazy.path_length_m, eager.path_length_m, 1e-9);
  // Edge (i, j) gets the same seed whichever strategy plans it, in whatever batch.
  for (const auto& c : lazy_calls) {
    const auto same = std::find_if(eager_calls.begin(), eager_calls.end(),
                                   [&c](const auto& e) { return e.a == c.a && e.b == c.b; });
    ASSERT_NE(same, eager_calls.end());
    EXPECT_EQ(same->seed, c.seed) << c.a << "-" << c.b;
  }
}

}  // namespace
}  // namespace placecover::coverage
