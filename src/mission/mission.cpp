#include "placecover/mission/mission.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "placecover/core/error.hpp"
#include "placecover/core/hash.hpp"
#include "placecover/core/rng.hpp"
#include "placecover/core/timer.hpp"
#include "placecover/coverage/tour_solver.hpp"
#include "placecover/mission/plane_bound.hpp"

namespace placecover::mission {

namespace {

constexpr std::uint64_t kLegStream = 0x1e65;
// The cost of a leg that was not found: finite, so that the local search can still compare tours,
// and larger than any sum of real legs, so that a tour avoids such legs whenever it can.
constexpr double kNoLeg = 1e9;

using Pair = std::pair<int, int>;

// The mission's graph: node 0 the start (or a free start), node k + 1 placement k.
struct Graph {
  std::vector<Pose2> poses;
  bool has_start = false;
  bool closed = false;
  bool symmetric = true;

  int size() const { return static_cast<int>(poses.size()); }
  // A leg the robot drives (not the free start's or the free return's zero edges).
  bool real(int i, int j) const {
    return i != j && !(i == 0 && !has_start) && !(j == 0 && !closed);
  }
  // The key a leg is planned under (a pair and its reverse share one when symmetric).
  Pair key(int i, int j) const {
    return symmetric ? Pair{std::min(i, j), std::max(i, j)} : Pair{i, j};
  }
};

// The legs of visiting order (placement nodes) from node 0, back to 0 when closed.
std::vector<Pair> legsOf(const Graph& g, const std::vector<int>& order) {
  std::vector<int> walk{0};
  walk.insert(walk.end(), order.begin(), order.end());
  if (g.closed) walk.push_back(0);
  std::vector<Pair> legs;
  for (std::size_t k = 1; k < walk.size(); ++k) {
    if (g.real(walk[k - 1], walk[k])) legs.emplace_back(walk[k - 1], walk[k]);
  }
  return legs;
}

// A leg's cache key: its endpoints' values.
std::array<double, 6> legKey(const Pose2& a, const Pose2& b) {
  return {a.x(), a.y(), a.z(), b.x(), b.y(), b.z()};
}

// The leg's stream: a hash of its endpoints, so that a leg depends only on where it goes (not on
// the indices of its placements), and a cached leg is the one a fresh run would plan.
std::uint64_t legSeed(std::uint64_t seed, const Pose2& a, const Pose2& b) {
  Hasher h;
  for (int k = 0; k < 3; ++k) h.value(a[k]);
  for (int k = 0; k < 3; ++k) h.value(b[k]);
  return deriveSeed(seed, {kLegStream, h.digest()});
}

// Lexicographic order of poses: a symmetric leg is planned from the smaller end.
bool poseLess(const Pose2& a, const Pose2& b) {
  return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
}

}  // namespace

std::vector<int> orderPlacements(const Eigen::MatrixXd& cost, bool closed, int max_exact) {
  const Eigen::Index n = cost.rows();
  if (n != cost.cols() || n < 1) {
    throw InvalidArgument("orderPlacements: expected a square non-empty cost matrix");
  }
  if (n == 1) return {};
  Eigen::MatrixXd c = cost;
  if (!closed) c.col(0).setZero();
  coverage::ExactLocalTourSettings s;
  s.max_exact_nodes = max_exact + 1;
  const std::vector<int> tour = coverage::ExactLocalTourSolver(s).solve(c, 0);
  return {tour.begin() + 1, tour.end()};
}

double orderCost(const Eigen::MatrixXd& cost, const std::vector<int>& order, bool closed) {
  double t = 0.0;
  int prev = 0;
  for (int k : order) {
    t += cost(prev, k);
    prev = k;
  }
  if (closed) t += cost(prev, 0);
  return t;
}

Eigen::AlignedBox2d samplingBounds(const std::vector<Pose2>& poses, const robot::BaseModel& base,
                                   double margin) {
  if (base.motion == robot::BaseMotion::kCar) margin = std::max(margin, 2.0 * base.turning_radius);
  Eigen::AlignedBox2d box;
  for (const Pose2& p : poses) box.extend(p.head<2>());
  box.min().array() -= margin;
  box.max().array() += margin;
  return box;
}

Mission planMission(std::shared_ptr<const constraints::StateValidator> validator,
                    const robot::BaseModel& base, const std::vector<Eigen::Isometry3d>& placements,
                    const std::vector<double>& arm_times, const MissionSpec& spec,
                    std::uint64_t seed, MissionSettings settings) {
  Stopwatch watch;
  if (spec.return_to_start && !spec.has_start) {
    throw InvalidArgument("planMission: mission.return needs mission.start");
  }
  Mission m;
  m.objective = spec.objective;
  m.motion = robot::toString(base.motion);
  m.has_start = spec.has_start;
  m.start = spec.start;
  m.return_to_start = spec.return_to_start;
  const auto model = std::make_shared<const MotionModel>(base);
  Graph g;
  g.has_start = spec.has_start;
  g.closed = spec.return_to_start;
  g.symmetric = model->symmetric();
  g.poses.push_back(spec.start);
  for (const auto& X : placements) g.poses.push_back(planarPose(X));
  const int n = g.size();
  m.planned = true;
  for (double t : arm_times) m.arm_time_s += t;
  m.setup_time_s = base.setup_time * static_cast<double>(placements.size());
  if (placements.empty()) {
    m.total_time_s = m.arm_time_s;
    m.planning_s = watch.seconds();
    return m;
  }

  BasePlannerSettings& ps = settings.planner;
  ps.time_limit = spec.leg_time_limit;
  ps.max_samples = spec.leg_max_samples;
  if (ps.bounds.isEmpty()) {
    ps.bounds =
        samplingBounds({g.poses.begin() + (g.has_start ? 0 : 1), g.poses.end()}, base, ps.margin);
  }
  const double z = placements.front().translation().z();

  // The lower bounds: the obstacle-free curve's time, or the rest-to-rest time over the shortest
  // way around the obstacles (PlaneBound) when that is longer.
  std::vector<Eigen::Vector2d> xy;
  for (const Pose2& p : g.poses) xy.push_back(p.head<2>());
  const Eigen::MatrixXd around = PlaneBound(*validator, base, z, ps.check_step).lengths(xy);
  Eigen::MatrixXd bound = Eigen::MatrixXd::Zero(n, n);
  std::map<Pair, BaseLeg> known;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (!g.real(i, j)) continue;
      bound(i, j) = std::max(model->lowerBound(g.poses[i], g.poses[j]),
                             restToRestTime(around(i, j), base.max_speed, base.max_acceleration));
      known.emplace(g.key(i, j), BaseLeg{});
    }
  }
  m.pairs_total = known.size();
  known.clear();

  // The lazy rounds search each leg once; the final tour's searched legs get every search.
  const int searches = ps.searches;
  BasePlannerSettings once = ps;
  once.searches = 1;
  // The direction a leg is planned in: a symmetric leg from its smaller end.
  const auto direction = [&](const Pair& k) {
    return g.symmetric && poseLess(g.poses[k.second], g.poses[k.first]) ? Pair{k.second, k.first}
                                                                        : k;
  };
  tbb::enumerable_thread_specific<std::unique_ptr<BasePlanner>> planners;
  std::vector<int> order;
  for (;;) {
    Eigen::MatrixXd cost = bound;
    for (const auto& [k, leg] : known) {
      const double t = leg.found() ? leg.time_s : kNoLeg;
      cost(k.first, k.second) = t;
      if (g.symmetric) cost(k.second, k.first) = t;
    }
    order = orderPlacements(cost, true, settings.max_exact_placements);
    if (m.tour_rounds == 0) m.lower_bound_s = orderCost(cost, order, true);
    ++m.tour_rounds;
    std::vector<Pair> todo;
    for (const Pair& p : legsOf(g, order)) {
      const Pair k = g.key(p.first, p.second);
      if (known.count(k) == 0 && std::find(todo.begin(), todo.end(), k) == todo.end()) {
        todo.push_back(k);
      }
    }
    if (todo.empty()) break;
    // Only the legs most likely to change the tour: the longest bounds first (a long leg is the
    // likeliest to meet an obstacle), a fixed number per round whatever the thread count. A leg
    // found slower than its bound re-routes the tour before the others are planned.
    if (settings.legs_per_round > 0 &&
        todo.size() > static_cast<std::size_t>(settings.legs_per_round)) {
      std::stable_sort(todo.begin(), todo.end(), [&](const Pair& x, const Pair& y) {
        return bound(x.first, x.second) > bound(y.first, y.second);
      });
      todo.resize(static_cast<std::size_t>(settings.legs_per_round));
    }
    std::vector<Pair> dirs;
    std::vector<BaseLeg> legs(todo.size());
    std::vector<std::size_t> fresh;
    for (std::size_t t = 0; t < todo.size(); ++t) {
      dirs.push_back(direction(todo[t]));
      const auto [u, v] = dirs.back();
      const BaseLeg* cached = nullptr;
      if (settings.cache) {
        const auto hit = settings.cache->legs.find(legKey(g.poses[u], g.poses[v]));
        if (hit != settings.cache->legs.end()) cached = &hit->second;
      }
      if (cached) {
        legs[t] = *cached;
      } else {
        fresh.push_back(t);
      }
    }
    tbb::parallel_for(std::size_t{0}, fresh.size(), [&](std::size_t f) {
      auto& planner = planners.local();
      if (!planner) planner = std::make_unique<BasePlanner>(validator, model, once, z);
      const auto [u, v] = dirs[fresh[f]];
      legs[fresh[f]] = planner->plan(g.poses[u], g.poses[v], legSeed(seed, g.poses[u], g.poses[v]));
    });
    for (std::size_t t : fresh) {
      const auto [u, v] = dirs[t];
      if (settings.cache) settings.cache->legs[legKey(g.poses[u], g.poses[v])] = legs[t];
    }
    for (std::size_t t = 0; t < todo.size(); ++t) {
      known[todo[t]] = dirs[t].first == todo[t].first ? std::move(legs[t]) : reversed(legs[t]);
    }
    m.pairs_planned += fresh.size();
  }

  // The tour's searched legs again with every search of the settings (the lazy rounds ran one
  // per leg): the fastest of them replaces the leg, whose first search is the one it had, so the
  // tour's travel only falls. Not cached: a cached leg stays the one a round would plan.
  if (searches > 1) {
    std::vector<Pair> slow;
    std::vector<Pair> dirs;
    for (const Pair& p : legsOf(g, order)) {
      const Pair k = g.key(p.first, p.second);
      if (known[k].status != LegStatus::kPlanned ||
          std::find(slow.begin(), slow.end(), k) != slow.end()) {
        continue;
      }
      slow.push_back(k);
      dirs.push_back(direction(k));
    }
    std::vector<BaseLeg> legs(slow.size());
    tbb::enumerable_thread_specific<std::unique_ptr<BasePlanner>> thorough;
    tbb::parallel_for(std::size_t{0}, slow.size(), [&](std::size_t t) {
      auto& planner = thorough.local();
      if (!planner) planner = std::make_unique<BasePlanner>(validator, model, ps, z);
      const auto [u, v] = dirs[t];
      legs[t] = planner->plan(g.poses[u], g.poses[v], legSeed(seed, g.poses[u], g.poses[v]));
    });
    for (std::size_t t = 0; t < slow.size(); ++t) {
      if (!legs[t].found() || !(legs[t].time_s < known[slow[t]].time_s)) continue;
      known[slow[t]] = dirs[t].first == slow[t].first ? std::move(legs[t]) : reversed(legs[t]);
    }
  }

  for (int k : order) m.order.push_back(k - 1);
  for (const auto& [i, j] : legsOf(g, order)) {
    const Pair k = g.key(i, j);
    MissionLeg leg{i - 1, j - 1, k.first == i ? known[k] : reversed(known[k])};
    if (leg.leg.found()) {
      m.base_travel_time_s += leg.leg.time_s;
    } else {
      m.complete = false;
    }
    m.legs.push_back(std::move(leg));
  }
  m.total_time_s = m.setup_time_s + m.base_travel_time_s + m.arm_time_s;
  m.planning_s = watch.seconds();
  return m;
}

}  // namespace placecover::mission
