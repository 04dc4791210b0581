#include "placecover/placement/combined_planner.hpp"

#include <cmath>

#include "placecover/core/timer.hpp"

namespace placecover::placement {

bool targetReached(const CombinedSettings& settings, std::size_t covered, std::size_t points) {
  return settings.coverage_target < 1.0 &&
         static_cast<double>(covered) >=
             std::ceil(settings.coverage_target * static_cast<double>(points) - 1e-9);
}

void recordPartial(Solution& sol, PartialSolution part, Bitset& covered, double elapsed_s,
                   const CombinedProgress& progress) {
  for (int t : part.plan.covered) covered.set(static_cast<std::size_t>(t));
  part.covered_total = covered.count();
  part.elapsed_s = elapsed_s;
  sol.partials.push_back(std::move(part));
  sol.covered = covered.ids();
  sol.total_s = elapsed_s;
  if (progress.on_partial) progress.on_partial(sol);
}

coverage::PlacementContext placementContext(const CombinedProblem& problem,
                                            const CombinedSettings& settings, int pose_index) {
  coverage::PlacementContext ctx;
  ctx.validator = problem.validator;
  ctx.targets = problem.targets;
  ctx.X_WB = problem.G[static_cast<std::size_t>(pose_index)];
  ctx.task = settings.task;
  ctx.seed = settings.seed;
  ctx.stream = static_cast<std::uint64_t>(pose_index);
  return ctx;
}

std::size_t GreedyPlacementSelector::select(const ReachabilityRelation& R) const {
  std::size_t best = 0;
  std::size_t best_count = 0;
  for (std::size_t i = 0; i < R.sets.size(); ++i) {
    const std::size_t c = R.sets[i].count();
    if (c > best_count || (c == best_count && R.pose[i] < R.pose[best])) {
      best = i;
      best_count = c;
    }
  }
  return best;
}

Solution planCombined(const CombinedProblem& problem, const CombinedSettings& settings,
                      const coverage::CoveragePlanners& planners, const PlacementSelector& selector,
                      const CombinedProgress& progress) {
  Stopwatch total;
  Solution sol;
  const coverage::TargetPoints& T = *problem.targets;
  sol.target_count = T.size();
  Stopwatch sw;
  ReachabilityRelation R =
      reachabilityRelation(problem.G, T, *problem.map, settings.task, settings.relation);
  sol.reachability_s = sw.seconds();
  sol.initial_counts = R.initial_count;
  Bitset covered(T.size());
  while (!R.sets.empty() && covered.count() < T.size()) {
    if (settings.max_placements > 0 &&
        static_cast<int>(sol.partials.size()) >= settings.max_placements) {
      break;
    }
    if (targetReached(settings, covered.count(), T.size())) break;
    if (progress.stopRequested()) {
      sol.interrupted = true;
      break;
    }
    const std::size_t i = selector.select(R);
    PartialSolution part;
    part.pose_index = R.pose[i];
    part.X_WB = problem.G[static_cast<std::size_t>(part.pose_index)];
    part.reachable_points = static_cast<int>(R.sets[i].count());
    part.plan = coverage::planCoverage(placementContext(problem, settings, part.pose_index),
                                       R.sets[i].ids(), planners);
    ++sol.poses_considered;
    ++sol.poses_planned;
    sol.guards_found += static_cast<std::size_t>(part.plan.selected_guards);
    sol.edges_solved += static_cast<std::size_t>(part.plan.edges_solved);
    sol.guard_sampling_s += part.plan.guard_seconds;
    sol.trajectory_planning_s += part.plan.trajectory_seconds;
    sol.tsp_s += part.plan.tsp_seconds;

    Bitset now(T.size());
    for (int t : part.plan.covered) now.set(static_cast<std::size_t>(t));
    R.pose.erase(R.pose.begin() + static_cast<std::ptrdiff_t>(i));
    R.sets.erase(R.sets.begin() + static_cast<std::ptrdiff_t>(i));
    for (std::size_t k = R.sets.size(); k-- > 0;) {
      R.sets[k].subtract(now);
      if (R.sets[k].none()) {
        R.sets.erase(R.sets.begin() + static_cast<std::ptrdiff_t>(k));
        R.pose.erase(R.pose.begin() + static_cast<std::ptrdiff_t>(k));
      }
    }
    if (part.plan.covered.empty()) continue;
    recordPartial(sol, std::move(part), covered, total.seconds(), progress);
  }
  sol.covered = covered.ids();
  sol.total_s = total.seconds();
  return sol;
}

}  // namespace placecover::placement
