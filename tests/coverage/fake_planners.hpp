#pragma once
// Fake coverage strategies (guard sampler, edge solver, tour solver) so that planCoverage,
// planCombined and planVerified run without IK guard sampling or OMPL. Configurations are
// labelled: guard `label` (>= 1) has q = (kLabelStep * label, 0) on the planar 2R arm, whose
// transport configuration (0, 0) is label 0; edge midpoints carry q[1] = kMidMark.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include "../support/test_robots.hpp"
#include "placecover/coverage/coverage_planner.hpp"
#include "placecover/coverage/tour_solver.hpp"

namespace placecover::testing {

inline constexpr double kLabelStep = 0.3;
inline constexpr double kMidMark = 0.5;

/// The configuration of guard @p label (0: the transport configuration).
inline Eigen::VectorXd labelConfig(int label) {
  Eigen::VectorXd q(2);
  q << kLabelStep * label, 0.0;
  return q;
}

/// The label of a node configuration.
inline int labelOf(const Eigen::VectorXd& q) {
  return static_cast<int>(std::lround(q[0] / kLabelStep));
}

/// True for the midpoints FakeEdgeSolver inserts.
inline bool isMidpoint(const Eigen::VectorXd& q) { return q[1] == kMidMark; }

/// The planar 2R arm (1 m + 0.5 m) with a validator that checks joint limits only.
inline std::shared_ptr<const constraints::StateValidator> planarValidator() {
  auto robot = std::make_shared<const robot::RobotModel>(planar2R(1.0, 0.5));
  constraints::ValidatorSettings vs;
  vs.check_self = false;
  vs.check_environment = false;
  vs.check_stability = false;
  return std::make_shared<const constraints::StateValidator>(robot, nullptr, vs);
}

/// A scripted guard: its label and the target ids it would cover.
struct ScriptedGuard {
  int label = 1;
  std::vector<int> points;
};

/// Returns, at placement stream s, the guards scripted for s with their points restricted to the
/// requested targets (in scripted order; guards left with none are dropped, as RandomGuardSampler
/// never keeps a guard covering nothing). p_W is the first covered point's position when
/// ctx.targets is set. Records every call.
class FakeGuardSampler : public coverage::GuardSampler {
 public:
  struct Call {
    std::uint64_t stream = 0;
    std::vector<int> targets;
    /// Per requested target: ctx.known_solution(t), or an empty vector when there is none.
    std::vector<Eigen::VectorXd> known;
  };

  void script(std::uint64_t stream, std::vector<ScriptedGuard> guards) {
    script_[stream] = std::move(guards);
  }
  /// One guard per point (labels 1, 2, ...) at @p stream.
  void scriptPerPoint(std::uint64_t stream, const std::vector<int>& points) {
    std::vector<ScriptedGuard> guards;
    for (std::size_t k = 0; k < points.size(); ++k) {
      guards.push_back({static_cast<int>(k) + 1, {points[k]}});
    }
    script(stream, std::move(guards));
  }

  std::vector<coverage::Guard> select(const coverage::PlacementContext& ctx,
                                      const std::vector<int>& targets) const override {
    Call call{ctx.stream, targets, {}};
    for (int t : targets) {
      const Eigen::VectorXd* q = ctx.known_solution ? ctx.known_solution(t) : nullptr;
      call.known.push_back(q != nullptr ? *q : Eigen::VectorXd());
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      calls_.push_back(std::move(call));
    }
    std::vector<coverage::Guard> out;
    const auto it = script_.find(ctx.stream);
    if (it == script_.end()) return out;
    const std::set<int> requested(targets.begin(), targets.end());
    for (const ScriptedGuard& s : it->second) {
      coverage::Guard g;
      g.q = labelConfig(s.label);
      for (int t : s.points) {
        if (requested.count(t) != 0) g.covered.push_back(t);
      }
      if (g.covered.empty()) continue;
      if (ctx.targets != nullptr) g.p_W = ctx.targets->p_W[static_cast<std::size_t>(g.covered[0])];
      out.push_back(std::move(g));
    }
    return out;
  }

  std::vector<Call> calls() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return calls_;
  }

 private:
  std::map<std::uint64_t, std::vector<ScriptedGuard>> script_;
  mutable std::mutex mutex_;
  mutable std::vector<Call> calls_;
};

/// Connects labelled configurations with the path {from, midpoint, to} of length cost(a, b)
/// (default |a - b| m), except blocked label pairs and every edge at blocked streams, which fail.
/// With jitter, (seed % 1024) * 1e-4 m is added, so that results depend on the edge seeds.
/// Records every call.
class FakeEdgeSolver : public coverage::EdgeSolver {
 public:
  using Cost = std::function<double(int a, int b)>;
  struct Call {
    std::uint64_t stream = 0;
    int a = 0;  ///< smaller label
    int b = 0;  ///< larger label
    std::uint64_t seed = 0;
    bool operator<(const Call& o) const {
      return std::tie(stream, a, b, seed) < std::tie(o.stream, o.a, o.b, o.seed);
    }
    bool operator==(const Call& o) const = default;
  };

  explicit FakeEdgeSolver(Cost cost = {}, bool jitter = false)
      : cost_(std::move(cost)), jitter_(jitter) {}
  void block(int a, int b) { blocked_.insert({std::min(a, b), std::max(a, b)}); }
  /// Every edge touching @p label fails.
  void isolate(int label, int max_label) {
    for (int k = 0; k <= max_label; ++k) {
      if (k != label) block(label, k);
    }
  }
  void blockStream(std::uint64_t stream) { blocked_streams_.insert(stream); }
  bool blocked(int a, int b) const { return blocked_.count({std::min(a, b), std::max(a, b)}) != 0; }

  coverage::EdgePath connect(const coverage::PlacementContext& ctx, const Eigen::VectorXd& from,
                             const Eigen::VectorXd& to, std::uint64_t seed) const override {
    const int a = labelOf(from);
    const int b = labelOf(to);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      calls_.push_back({ctx.stream, std::min(a, b), std::max(a, b), seed});
    }
    coverage::EdgePath e;
    if (blocked(a, b) || blocked_streams_.count(ctx.stream) != 0) return e;
    Eigen::VectorXd mid = 0.5 * (from + to);
    mid[1] = kMidMark;
    e.ok = true;
    e.waypoints = {from, mid, to};
    e.length_m = cost_ ? cost_(a, b) : std::abs(a - b);
    if (jitter_) e.length_m += static_cast<double>(seed % 1024) * 1e-4;
    return e;
  }

  /// The calls so far, sorted.
  std::vector<Call> calls() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<Call> c = calls_;
    std::sort(c.begin(), c.end());
    return c;
  }

 private:
  Cost cost_;
  bool jitter_ = false;
  std::set<std::pair<int, int>> blocked_;
  std::set<std::uint64_t> blocked_streams_;
  mutable std::mutex mutex_;
  mutable std::vector<Call> calls_;
};

/// Records each solve; answers with @p order when given, else with ExactLocalTourSolver.
class RecordingTourSolver : public coverage::TourSolver {
 public:
  using Order = std::function<std::vector<int>(const Eigen::MatrixXd& cost, int start)>;
  struct Call {
    Eigen::Index nodes = 0;
    int start = -1;
    std::vector<int> order;
  };

  explicit RecordingTourSolver(Order order = {}) : order_(std::move(order)) {}
  std::vector<int> solve(const Eigen::MatrixXd& cost, int start) const override {
    std::vector<int> order =
        order_ ? order_(cost, start) : coverage::ExactLocalTourSolver().solve(cost, start);
    std::lock_guard<std::mutex> lock(mutex_);
    calls_.push_back({cost.rows(), start, order});
    return order;
  }
  std::vector<Call> calls() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return calls_;
  }

 private:
  Order order_;
  mutable std::mutex mutex_;
  mutable std::vector<Call> calls_;
};

/// The fakes, shared, plus the planners bundle pointing at them.
struct FakePlanners {
  explicit FakePlanners(FakeEdgeSolver::Cost cost = {}, bool jitter = false,
                        RecordingTourSolver::Order order = {})
      : guards(std::make_shared<FakeGuardSampler>()),
        edges(std::make_shared<FakeEdgeSolver>(std::move(cost), jitter)),
        tour(std::make_shared<RecordingTourSolver>(std::move(order))) {}
  coverage::CoveragePlanners planners() const {
    coverage::CoveragePlanners p;
    p.guards = guards;
    p.edges = edges;
    p.tour = tour;
    return p;
  }
  std::shared_ptr<FakeGuardSampler> guards;
  std::shared_ptr<FakeEdgeSolver> edges;
  std::shared_ptr<RecordingTourSolver> tour;
};

}  // namespace placecover::testing
