#include "placecover/pipeline/mission_search.hpp"

#include <algorithm>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

#include "placecover/core/hash.hpp"
#include "placecover/core/rng.hpp"
#include "placecover/core/timer.hpp"
#include "placecover/pipeline/registry.hpp"
#include "placecover/placement/partial_edit.hpp"
#include "placecover/placement/verified_planner.hpp"
#include "placecover/placement/verified_relation.hpp"

namespace placecover::pipeline {

namespace {

constexpr std::uint64_t kMissionStream = 0x3155;

std::uint64_t missionSeed(const PreparedProblem& p) { return deriveSeed(p.seed, {kMissionStream}); }

mission::Mission missionOf(const std::vector<placement::PartialSolution>& partials,
                           const PreparedProblem& p, mission::MissionSettings settings) {
  std::vector<Eigen::Isometry3d> poses;
  std::vector<double> arm;
  for (const auto& part : partials) {
    poses.push_back(part.X_WB);
    arm.push_back(part.timing.duration_s);
  }
  return mission::planMission(p.validator, p.robot->base(), poses, arm, p.mission, missionSeed(p),
                              std::move(settings));
}

// A mission is better when it is complete (every leg found) and, among equals, faster.
bool better(const mission::Mission& a, const mission::Mission& b, double gain) {
  if (a.complete != b.complete) return a.complete;
  return a.total_time_s < b.total_time_s - gain;
}

// One candidate move: the placements at @p first (and @p second, a merge) of the partial list
// replaced by one partial at candidate pose @p pose.
struct Move {
  double estimate = 0.0;  // s, travel change with the new legs at their lower bounds, - setup
  int first = -1;
  int second = -1;  // -1: a swap
  int pose = -1;
  bool operator<(const Move& o) const {
    return std::tie(estimate, first, second, pose) <
           std::tie(o.estimate, o.first, o.second, o.pose);
  }
};

// Per partial, the points within the coverage radius of one of its guards (covered by it
// whatever its plan.covered lists, as pruneRedundantPartials counts them).
std::vector<placement::Bitset> guardReach(const std::vector<placement::PartialSolution>& partials,
                                          const coverage::TargetPoints& T, double radius) {
  std::vector<placement::Bitset> reach(partials.size(), placement::Bitset(T.size()));
  std::vector<int> hits;
  for (std::size_t k = 0; k < partials.size(); ++k) {
    for (const auto& guard : partials[k].plan.guards) {
      T.index.radiusSearch(guard.p_W, radius, hits);
      for (int h : hits) reach[k].set(static_cast<std::size_t>(h));
    }
  }
  return reach;
}

// The points a move replacing partials @p first and @p second (-1: none) must plan: theirs but
// those a guard of another partial covers (@p handed: those, handed to the other partials).
placement::Bitset pointsToPlan(const std::vector<placement::PartialSolution>& partials,
                               const std::vector<placement::Bitset>& reach, int first, int second,
                               std::size_t n_points, placement::Bitset* handed = nullptr) {
  placement::Bitset mine(n_points), others(n_points);
  for (std::size_t k = 0; k < partials.size(); ++k) {
    if (static_cast<int>(k) == first || static_cast<int>(k) == second) {
      for (int t : partials[k].plan.covered) mine.set(static_cast<std::size_t>(t));
    } else {
      others.unite(reach[k]);
    }
  }
  if (handed) {
    *handed = mine;
    handed->intersect(others);
  }
  mine.subtract(others);
  return mine;
}

// Hands each point of @p handed to the nearest guard of the first partial of @p partials whose
// guards reach it (pruneRedundantPartials' rule).
void handOver(std::vector<placement::PartialSolution>& partials,
              const std::vector<placement::Bitset>& reach, const placement::Bitset& handed,
              const coverage::TargetPoints& T) {
  for (int t : handed.ids()) {
    for (std::size_t j = 0; j < partials.size(); ++j) {
      if (!reach[j].test(static_cast<std::size_t>(t))) continue;
      placement::handToNearestGuard(partials[j].plan, t, T);
      break;
    }
  }
}

// The candidate moves of the current cover, best estimate first.
std::vector<Move> candidateMoves(const std::vector<placement::PartialSolution>& partials,
                                 const mission::Mission& m, const PreparedProblem& p,
                                 placement::VerifiedRelation& rel,
                                 const mission::MotionModel& model,
                                 const std::vector<placement::Bitset>& reach,
                                 const MissionSearchSettings& s) {
  const std::size_t n_points = p.targets->size();
  const int n = static_cast<int>(partials.size());
  std::vector<char> used(p.G.size(), 0);
  for (int k = 0; k < n; ++k) {
    used[static_cast<std::size_t>(partials[static_cast<std::size_t>(k)].pose_index)] = 1;
  }
  // The tour's walk: -1 the start (when given), partial indices, -1 again on return.
  std::vector<int> walk;
  if (m.has_start) walk.push_back(-1);
  for (int k : m.order) walk.push_back(k);
  if (m.return_to_start) walk.push_back(-1);
  std::map<std::pair<int, int>, double> leg_time;
  for (const auto& leg : m.legs) leg_time[{leg.from, leg.to}] = leg.leg.time_s;
  const auto poseOf = [&](int node) {
    return node < 0 ? m.start : mission::planarPose(partials[static_cast<std::size_t>(node)].X_WB);
  };
  const auto legOf = [&](int a, int b) {
    const auto it = leg_time.find({a, b});
    return it == leg_time.end() ? 0.0 : it->second;
  };
  const double setup = p.robot->base().setup_time;
  std::vector<Move> out;
  // A spot: walk positions [i, j] replaced by one pose; its neighbours stay.
  const auto spot = [&](std::size_t i, std::size_t j) {
    const int first = walk[i];
    const int second = i == j ? -1 : walk[j];
    const placement::Bitset need = pointsToPlan(partials, reach, first, second, n_points);
    double now = 0.0;
    for (std::size_t w = i; w < j; ++w) now += legOf(walk[w], walk[w + 1]);
    const bool has_prev = i > 0;
    const bool has_next = j + 1 < walk.size();
    if (has_prev) now += legOf(walk[i - 1], walk[i]);
    if (has_next) now += legOf(walk[j], walk[j + 1]);
    std::vector<Move> here;
    for (std::size_t g = 0; g < p.G.size(); ++g) {
      const bool own =
          static_cast<int>(g) == partials[static_cast<std::size_t>(first)].pose_index ||
          (second >= 0 &&
           static_cast<int>(g) == partials[static_cast<std::size_t>(second)].pose_index);
      if ((used[g] && !(own && second >= 0)) || need.countAndNot(rel.bound(g)) != 0) continue;
      const mission::Pose2 q = mission::planarPose(p.G[g]);
      double est = 0.0;
      if (has_prev) est += model.lowerBound(poseOf(walk[i - 1]), q);
      if (has_next) est += model.lowerBound(q, poseOf(walk[j + 1]));
      est -= now;
      if (second >= 0) est -= setup;
      if (est < -s.min_gain_s || (second >= 0 && own)) {
        here.push_back({est, first, second, static_cast<int>(g)});
      }
    }
    std::sort(here.begin(), here.end());
    if (here.size() > static_cast<std::size_t>(s.candidates_per_spot)) {
      here.resize(static_cast<std::size_t>(s.candidates_per_spot));
    }
    out.insert(out.end(), here.begin(), here.end());
  };
  for (std::size_t w = 0; w < walk.size(); ++w) {
    if (walk[w] < 0) continue;
    spot(w, w);
    if (w + 1 < walk.size() && walk[w + 1] >= 0) spot(w, w + 1);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

mission::MissionSettings missionSettingsOf(const PreparedProblem& p) {
  mission::MissionSettings ms;
  std::vector<mission::Pose2> poses;
  if (p.mission.has_start) poses.push_back(p.mission.start);
  for (const auto& X : p.G) poses.push_back(mission::planarPose(X));
  if (!poses.empty()) {
    ms.planner.bounds = mission::samplingBounds(poses, p.robot->base(), ms.planner.margin);
  }
  return ms;
}

void planMissionOf(placement::Solution& solution, const PreparedProblem& p,
                   const PlannerConfig& config) {
  if (!p.robot->base().given() || solution.interrupted) return;
  if (config.algorithm.mode == "paper" && !p.mission.given) return;
  solution.mission = missionOf(solution.partials, p, missionSettingsOf(p));
}

void improveMissionTime(placement::Solution& solution, const PreparedProblem& p,
                        const PlannerConfig& config, const coverage::CoveragePlanners& planners,
                        const TimingStepSettings& timing, const MissionSearchSettings& s) {
  if (!p.robot->base().given() || solution.interrupted) return;
  if (config.algorithm.mode == "paper" && !p.mission.given) return;
  const Stopwatch watch;
  mission::LegCache cache;
  mission::MissionSettings ms = missionSettingsOf(p);
  ms.cache = &cache;
  std::vector<placement::PartialSolution> partials = std::move(solution.partials);
  // The plan's mission (objective placements would report it), its legs now cached.
  mission::Mission best = missionOf(partials, p, ms);
  if (partials.empty()) {
    solution.partials = std::move(partials);
    solution.mission = std::move(best);
    return;
  }
  std::map<int, double> pareto;
  if (best.complete) pareto[static_cast<int>(partials.size())] = best.total_time_s;

  const placement::CombinedSettings cs = combinedSettings(config);
  placement::CombinedProblem problem;
  problem.validator = p.validator;
  problem.targets = p.targets.get();
  problem.G = p.G;
  problem.map = p.map.get();
  placement::VerifiedRelation rel(p.validator, *p.targets, problem.G, *p.map, config.task,
                                  verifiedPlanSettings(config).verify, config.seed);
  const mission::MotionModel model(p.robot->base());
  int moves = 0, accepted = 0, verified = 0;
  bool improved = true;
  std::map<std::pair<int, std::uint64_t>, bool> seen;  // (pose, hash of the points) planned
  while (improved && moves < s.max_moves && verified < s.max_verified) {
    improved = false;
    const std::vector<placement::Bitset> reach =
        guardReach(partials, *p.targets, config.task.coverage_radius);
    for (const Move& mv : candidateMoves(partials, best, p, rel, model, reach, s)) {
      if (moves >= s.max_moves) break;
      placement::Bitset handed;
      const placement::Bitset need =
          pointsToPlan(partials, reach, mv.first, mv.second, p.targets->size(), &handed);
      if (need.none()) continue;  // pruning would have dropped it
      const auto g = static_cast<std::size_t>(mv.pose);
      // The same pose for the same points is planned once (its plan would be the same).
      Hasher h;
      for (std::uint64_t w : need.words()) h.value(w);
      if (!seen.emplace(std::make_pair(mv.pose, h.digest()), true).second) continue;
      if (rel.checked(g).none()) {  // a pose not verified yet
        if (verified >= s.max_verified) break;
        ++verified;
      }
      if (need.countAndNot(rel.verify(g)) != 0) continue;  // not every point verified coverable
      ++moves;
      placement::PartialSolution part;
      part.pose_index = mv.pose;
      part.X_WB = p.G[g];
      part.reachable_points = static_cast<int>(need.count());
      coverage::PlacementContext ctx = placement::placementContext(problem, cs, mv.pose);
      ctx.known_solution = [&rel, g](int t) { return rel.solution(g, t); };
      part.plan = coverage::planCoverage(ctx, need.ids(), planners);
      placement::addPlanTotals(solution, part.plan);
      if (part.plan.covered.size() != need.count()) continue;  // coverage would drop
      placement::Solution one;
      one.partials.push_back(std::move(part));
      timeSolution(one, *p.validator, p.timing_limits, timing, p.targets.get());
      std::vector<placement::PartialSolution> next = partials;
      next[static_cast<std::size_t>(mv.first)] = std::move(one.partials.front());
      std::vector<placement::Bitset> next_reach = reach;
      next_reach[static_cast<std::size_t>(mv.first)] = placement::Bitset(p.targets->size());
      next_reach[static_cast<std::size_t>(mv.second >= 0 ? mv.second : mv.first)] =
          placement::Bitset(p.targets->size());
      handOver(next, next_reach, handed, *p.targets);
      if (mv.second >= 0) next.erase(next.begin() + mv.second);
      mission::Mission m = missionOf(next, p, ms);
      if (m.complete) {
        const int size = static_cast<int>(next.size());
        const auto it = pareto.find(size);
        if (it == pareto.end() || m.total_time_s < it->second) pareto[size] = m.total_time_s;
      }
      if (better(m, best, s.min_gain_s)) {
        partials = std::move(next);
        best = std::move(m);
        ++accepted;
        improved = true;
        break;
      }
    }
  }
  // covered_total in the final order of the partial list.
  placement::Bitset covered(p.targets->size());
  for (auto& part : partials) {
    for (int t : part.plan.covered) covered.set(static_cast<std::size_t>(t));
    part.covered_total = covered.count();
  }
  solution.partials = std::move(partials);
  best.search_moves = moves;
  best.search_accepted = accepted;
  best.pairs_planned = cache.legs.size();  // every leg of the step, the search's too
  // The trade-off: per number of placements the best total, kept when it beats every smaller
  // cover's.
  double lowest = 0.0;
  bool any = false;
  for (const auto& [size, total] : pareto) {
    if (any && total >= lowest) continue;
    best.pareto.emplace_back(size, total);
    lowest = total;
    any = true;
  }
  best.planning_s = watch.seconds();
  solution.mission = std::move(best);
}

}  // namespace placecover::pipeline
