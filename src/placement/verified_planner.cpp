#include "placecover/placement/verified_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "placecover/core/timer.hpp"
#include "placecover/placement/lazy_greedy.hpp"
#include "placecover/placement/partial_edit.hpp"
#include "placecover/placement/set_cover.hpp"

namespace placecover::placement {

const char* toString(ImproveKind k) { return k == ImproveKind::kIlp ? "ilp" : "none"; }

const char* toString(SelectorKind k) {
  switch (k) {
    case SelectorKind::kGreedy:
      return "greedy";
    case SelectorKind::kLazy:
      return "lazy";
    case SelectorKind::kIlp:
      return "ilp";
  }
  return "?";
}

namespace {

// The ILP's placements, in greedy order of their verified sets.
std::vector<int> ilpOrder(VerifiedRelation& rel, std::size_t n_points, std::size_t required,
                          double time_limit_s, SelectionReport& report) {
  std::vector<Bitset> sets;
  sets.reserve(rel.size());
  Bitset coverable(n_points);
  for (std::size_t g = 0; g < rel.size(); ++g) {
    sets.push_back(rel.coverable(g));
    coverable.unite(sets.back());
  }
  SetCoverSettings cs;
  cs.time_limit_s = time_limit_s;
  const std::size_t known = coverable.count();
  if (required < known && known > 0) {
    cs.coverage = static_cast<double>(required) / static_cast<double>(known);
  }
  const SetCoverResult res = solveSetCover(sets, n_points, cs);
  report.ilp_placements = static_cast<int>(res.chosen.size());
  report.ilp_lower_bound = res.lower_bound;
  report.ilp_status = toString(res.status);
  // Greedy order over the chosen sets: most not yet covered points first (ties: lower index).
  std::vector<int> order;
  std::vector<int> left = res.chosen;
  Bitset covered(n_points);
  while (!left.empty()) {
    std::size_t best = 0;
    std::size_t best_gain = 0;
    for (std::size_t k = 0; k < left.size(); ++k) {
      const std::size_t gain = sets[static_cast<std::size_t>(left[k])].countAndNot(covered);
      if (k == 0 || gain > best_gain) {
        best = k;
        best_gain = gain;
      }
    }
    order.push_back(left[best]);
    covered.unite(sets[static_cast<std::size_t>(left[best])]);
    left.erase(left.begin() + static_cast<std::ptrdiff_t>(best));
  }
  return order;
}

// The placements to plan, in order: the greedy cover of the verified relation (lazy or eager),
// or the set-cover ILP's placements, over every pose (selector ilp) or over the poses the lazy
// greedy verified (improve ilp).
// @p required: points to cover (n_points: every coverable one).
// Stopped (@p progress): no ILP is started and the planner plans nothing.
std::vector<int> selectPlacements(VerifiedRelation& rel, std::size_t n_points, std::size_t required,
                                  const VerifiedPlanSettings& vs, SelectionReport& report,
                                  const CombinedProgress& progress) {
  if (vs.selector != SelectorKind::kLazy) rel.verifyEverything();
  if (progress.stopRequested()) return {};
  if (vs.selector == SelectorKind::kIlp) {
    return ilpOrder(rel, n_points, required, vs.ilp_time_limit_s, report);
  }
  Bitset all(n_points);
  all.setAll();
  std::vector<int> picks = lazyGreedyCover(rel, all, n_points - required);
  report.greedy_placements = static_cast<int>(picks.size());
  if (vs.improve == ImproveKind::kIlp && picks.size() > 1 && !progress.stopRequested()) {
    return ilpOrder(rel, n_points, required, vs.ilp_time_limit_s, report);
  }
  return picks;
}

}  // namespace

void addPlanTotals(Solution& sol, const coverage::CoveragePlan& plan) {
  ++sol.poses_planned;
  sol.guards_found += static_cast<std::size_t>(plan.selected_guards);
  sol.edges_solved += static_cast<std::size_t>(plan.edges_solved);
  sol.guard_sampling_s += plan.guard_seconds;
  sol.trajectory_planning_s += plan.trajectory_seconds;
  sol.tsp_s += plan.tsp_seconds;
}

void handToNearestGuard(coverage::CoveragePlan& plan, int t, const coverage::TargetPoints& T) {
  if (std::binary_search(plan.covered.begin(), plan.covered.end(), t)) return;
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t q = 0; q < plan.guards.size(); ++q) {
    const double d = (plan.guards[q].p_W - T.p_W[static_cast<std::size_t>(t)]).norm();
    if (d < best_d) {
      best_d = d;
      best = q;
    }
  }
  plan.guards[best].covered.push_back(t);
  plan.covered.insert(std::upper_bound(plan.covered.begin(), plan.covered.end(), t), t);
}

Solution planVerified(const CombinedProblem& problem, const CombinedSettings& settings,
                      const VerifiedPlanSettings& verified,
                      const coverage::CoveragePlanners& planners,
                      const CombinedProgress& progress) {
  Stopwatch total;
  Solution sol;
  const coverage::TargetPoints& T = *problem.targets;
  sol.target_count = T.size();
  sol.selection.verified = true;
  sol.selection.relation = "verified";
  sol.selection.selector = toString(verified.selector);
  sol.selection.improve =
      verified.selector == SelectorKind::kIlp ? "none" : toString(verified.improve);
  VerifySettings verify = verified.verify;
  if (progress.should_stop) verify.should_stop = progress.should_stop;
  VerifiedRelation rel(problem.validator, T, problem.G, *problem.map, settings.task, verify,
                       settings.seed);
  sol.reachability_s = rel.stats().bound_seconds;
  sol.initial_counts.resize(problem.G.size());
  for (std::size_t g = 0; g < rel.size(); ++g) {
    sol.initial_counts[g] = static_cast<int>(rel.bound(g).count());
  }
  Bitset remaining(T.size());
  remaining.setAll();
  Stopwatch select_time;
  const std::size_t required =
      settings.coverage_target < 1.0
          ? static_cast<std::size_t>(
                std::ceil(settings.coverage_target * static_cast<double>(T.size()) - 1e-9))
          : T.size();
  const std::vector<int> queue =
      selectPlacements(rel, T.size(), required, verified, sol.selection, progress);
  sol.selection.selection_s = select_time.seconds();
  LazyGreedy lazy(rel, remaining);  // patches points that planning did not cover
  for (int g : queue) lazy.exclude(g);
  std::size_t next_queued = 0;
  Bitset covered(T.size());
  while (!remaining.none()) {
    if (settings.max_placements > 0 &&
        static_cast<int>(sol.partials.size()) >= settings.max_placements) {
      break;
    }
    if (targetReached(settings, covered.count(), T.size())) break;
    if (progress.stopRequested()) {
      sol.interrupted = true;
      break;
    }
    const int g = next_queued < queue.size() ? queue[next_queued++] : lazy.next(remaining);
    if (g < 0) break;
    const auto gi = static_cast<std::size_t>(g);
    Bitset targets = rel.verify(gi);
    targets.intersect(remaining);
    ++sol.poses_considered;
    if (targets.none()) continue;
    PartialSolution part;
    part.pose_index = g;
    part.X_WB = problem.G[gi];
    part.reachable_points = static_cast<int>(targets.count());
    coverage::PlacementContext ctx = placementContext(problem, settings, g);
    ctx.known_solution = [&rel, gi](int t) { return rel.solution(gi, t); };
    part.plan = coverage::planCoverage(ctx, targets.ids(), planners);
    addPlanTotals(sol, part.plan);
    if (part.plan.covered.empty()) continue;
    recordPartial(sol, std::move(part), covered, total.seconds(), progress);
    remaining.subtract(covered);
  }
  if (verified.prune_redundant) {
    sol.selection.pruned_placements = pruneRedundantPartials(sol, T, settings.task.coverage_radius);
  }
  const VerifyStats& st = rel.stats();
  sol.selection.bound_pairs = st.bound_pairs;
  sol.selection.pairs_checked = st.pairs_checked;
  sol.selection.pairs_coverable = st.pairs_coverable;
  sol.selection.poses_touched = st.poses_touched;
  sol.selection.verification_s = st.verify_seconds;
  sol.covered = covered.ids();
  sol.total_s = total.seconds();
  return sol;
}

int pruneRedundantPartials(Solution& sol, const coverage::TargetPoints& T, double radius) {
  const std::size_t n = sol.partials.size();
  std::vector<Bitset> reach(n, Bitset(T.size()));  // every point within radius of a guard
  std::vector<int> hits;
  for (std::size_t k = 0; k < n; ++k) {
    for (const auto& guard : sol.partials[k].plan.guards) {
      T.index.radiusSearch(guard.p_W, radius, hits);
      for (int h : hits) reach[k].set(static_cast<std::size_t>(h));
    }
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return sol.partials[a].plan.covered.size() < sol.partials[b].plan.covered.size();
  });
  std::vector<char> keep(n, 1);
  int dropped = 0;
  for (std::size_t k : order) {
    Bitset others(T.size());
    for (std::size_t j = 0; j < n; ++j) {
      if (j != k && keep[j]) others.unite(reach[j]);
    }
    const auto& mine = sol.partials[k].plan.covered;
    const bool redundant = std::all_of(
        mine.begin(), mine.end(), [&](int t) { return others.test(static_cast<std::size_t>(t)); });
    if (!redundant || n - static_cast<std::size_t>(dropped) <= 1) continue;
    keep[k] = 0;
    ++dropped;
    // Hand each point to the nearest guard of the first kept partial solution reaching it.
    for (int t : mine) {
      for (std::size_t j = 0; j < n; ++j) {
        if (!keep[j] || !reach[j].test(static_cast<std::size_t>(t))) continue;
        handToNearestGuard(sol.partials[j].plan, t, T);
        break;
      }
    }
  }
  std::vector<PartialSolution> kept;
  Bitset covered(T.size());
  for (std::size_t k = 0; k < n; ++k) {
    if (!keep[k]) continue;
    for (int t : sol.partials[k].plan.covered) covered.set(static_cast<std::size_t>(t));
    sol.partials[k].covered_total = covered.count();
    kept.push_back(std::move(sol.partials[k]));
  }
  sol.partials = std::move(kept);
  return dropped;
}

}  // namespace placecover::placement
