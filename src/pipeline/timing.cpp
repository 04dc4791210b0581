#include "placecover/pipeline/timing.hpp"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "placecover/core/error.hpp"
#include "placecover/core/timer.hpp"
#include "placecover/motion/path.hpp"
#include "placecover/robot/joint_space.hpp"
#include "placecover/robot/kinematics.hpp"

namespace placecover::pipeline {

std::vector<std::vector<int>> guardAssignment(const coverage::CoveragePlan& plan,
                                              const coverage::TargetPoints& targets) {
  std::vector<std::vector<int>> out(plan.guards.size());
  std::vector<int> best_guard(targets.size(), -1);
  std::vector<double> best(targets.size(), 0.0);
  for (std::size_t g = 0; g < plan.guards.size(); ++g) {
    for (const int t : plan.guards[g].covered) {
      const auto i = static_cast<std::size_t>(t);
      const double d = (targets.p_W[i] - plan.guards[g].p_W).norm();
      if (best_guard[i] < 0 || d < best[i]) {
        best_guard[i] = static_cast<int>(g);
        best[i] = d;
      }
    }
  }
  for (const int t : plan.covered) {
    const int g = best_guard[static_cast<std::size_t>(t)];
    if (g >= 0) out[static_cast<std::size_t>(g)].push_back(t);
  }
  return out;
}

bool guardBlendKeepsCoverage(const robot::RobotModel& model, robot::RobotData& data,
                             const Eigen::Isometry3d& X_WB, double coverage_radius, double standoff,
                             const std::vector<Eigen::VectorXd>& states,
                             const std::vector<int>& points,
                             const coverage::TargetPoints& targets) {
  const double r = (1.0 - kGuardBlendMargin) * coverage_radius;
  std::vector<char> kept(points.size(), 0);
  std::size_t left = points.size();
  for (const Eigen::VectorXd& q : states) {
    if (left == 0) break;
    robot::toolForwardKinematics(model, data, q);
    const Eigen::Vector3d focus = coverage::toolFocus(model, data, X_WB, standoff);
    for (std::size_t k = 0; k < points.size(); ++k) {
      if (kept[k] || (targets.p_W[static_cast<std::size_t>(points[k])] - focus).norm() > r) {
        continue;
      }
      kept[k] = 1;
      --left;
    }
  }
  return left == 0;
}

namespace {
// The guard marked at @p waypoint or at an equal waypoint right after it; -1 when none.
int guardAt(const coverage::CoveragePlan& plan, std::size_t waypoint) {
  for (std::size_t i = waypoint; i < plan.waypoint_guard.size(); ++i) {
    if (i > waypoint && (plan.trajectory[i] - plan.trajectory[waypoint]).norm() > 1e-12) break;
    if (plan.waypoint_guard[i] >= 0) return plan.waypoint_guard[i];
  }
  return -1;
}

constexpr double kSame = 1e-12;     // equal waypoints (as the parameteriser's distinct points)
constexpr double kOnPath = 1e-9;    // a sample this close to its segment is on a straight piece
constexpr int kMaxScanSteps = 256;  // of the invalid stretch's scan, each way

// One invalid sample of a timed trajectory.
struct BadSample {
  double t = 0.0;
  Eigen::VectorXd q;
};

// The samples of @p path at t = 0, dt, 2 dt, ... and at its end (TimedPath::sampleEvery's times,
// the samples the export writes) that @p validator rejects at @p X_WB, in time order; @p count:
// the samples checked. Samples in parallel, each written to its own slot.
std::vector<BadSample> invalidSamples(const motion::TimedPath& path, double dt,
                                      const constraints::StateValidator& validator,
                                      const Eigen::Isometry3d& X_WB, std::size_t& count) {
  std::vector<double> times;
  const double end = path.duration();
  for (std::size_t i = 0;; ++i) {
    const double t = static_cast<double>(i) * dt;
    if (t >= end - 1e-9 * dt) break;
    times.push_back(t);
  }
  times.push_back(end);
  count = times.size();
  std::vector<char> bad(times.size(), 0);
  tbb::enumerable_thread_specific<constraints::ValidatorData> data(
      [&] { return constraints::ValidatorData(validator); });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, times.size(), 512),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      constraints::ValidatorData& d = data.local();
                      for (std::size_t i = r.begin(); i != r.end(); ++i) {
                        bad[i] = validator.isValid(d, path.sample(times[i]).q, X_WB) ? 0 : 1;
                      }
                    });
  std::vector<BadSample> out;
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (bad[i] != 0) out.push_back({times[i], path.sample(times[i]).q});
  }
  return out;
}

Eigen::VectorXd nearestOnSegment(const Eigen::VectorXd& q, const Eigen::VectorXd& a,
                                 const Eigen::VectorXd& b) {
  const Eigen::VectorXd d = b - a;
  const double f = std::clamp((q - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return a + f * d;
}

// A detour around the invalid stretch of the straight segment a -> b at its point p (a and b
// valid): the stretch (scanned at step / 16), widened by step on each side to qa .. qb, is
// replaced by qa -> q -> qb with q beside the stretch's middle: q = middle + r e, e the unit
// joint axes (each sign) made orthogonal to the segment, r = 0.5, 1, 2, 4 times the half width,
// the first q whose two segments are valid at step / 16. Returns the waypoints to insert
// between a and b (qa and qb only when they are not a and b), or none.
std::vector<Eigen::VectorXd> detour(const constraints::StateValidator& validator,
                                    constraints::ValidatorData& data, const Eigen::VectorXd& a,
                                    const Eigen::VectorXd& b, const Eigen::VectorXd& p,
                                    const Eigen::Isometry3d& X_WB, double step) {
  const double len = (b - a).norm();
  const Eigen::VectorXd u = (b - a) / len;
  const double fine = step / 16.0;
  const auto at = [&](double s) -> Eigen::VectorXd { return a + std::clamp(s, 0.0, len) * u; };
  const auto valid = [&](double s) { return validator.isValid(data, at(s), X_WB); };
  const double f = std::clamp((p - a).dot(u), 0.0, len);
  double lo = f, hi = f;
  for (int n = 0; lo > 0.0 && !valid(lo); ++n) {
    if (n == kMaxScanSteps) return {};
    lo = std::max(0.0, lo - fine);
  }
  for (int n = 0; hi < len && !valid(hi); ++n) {
    if (n == kMaxScanSteps) return {};
    hi = std::min(len, hi + fine);
  }
  lo = std::max(0.0, lo - step);
  hi = std::min(len, hi + step);
  const Eigen::VectorXd qa = at(lo), qb = at(hi);
  if (!validator.isValid(data, qa, X_WB) || !validator.isValid(data, qb, X_WB)) return {};
  const Eigen::VectorXd mid = 0.5 * (qa + qb);
  const double half = 0.5 * (hi - lo);
  Eigen::VectorXd scratch;
  for (const double r : {0.5, 1.0, 2.0, 4.0}) {
    for (Eigen::Index j = 0; j < u.size(); ++j) {
      Eigen::VectorXd e = -u[j] * u;
      e[j] += 1.0;
      if (e.norm() < 0.1) continue;
      e.normalize();
      for (const double sign : {1.0, -1.0}) {
        const Eigen::VectorXd q = mid + sign * r * half * e;
        if (!validator.isValid(data, q, X_WB) ||
            !motion::validateSegment(validator, data, qa, q, X_WB, fine, scratch) ||
            !motion::validateSegment(validator, data, q, qb, X_WB, fine, scratch)) {
          continue;
        }
        std::vector<Eigen::VectorXd> out;
        if (lo > 0.0) out.push_back(qa);
        out.push_back(q);
        if (hi < len) out.push_back(qb);
        return out;
      }
    }
  }
  return {};
}

// The repair of one round (TimingStepSettings::repair): each invalid sample of @p timed is
// placed by the waypoint times: between the times of waypoints i and i + 1 it lies on the
// second half of i's blend, on the straight segment, or on the first half of i + 1's blend. Off
// the segment: the nearer of the two blends is halved (cap), down to a stop. On it: a detour on
// that segment (the first invalid sample of each segment). Returns true when anything changed.
bool repairSamples(placement::PartialSolution& part, const std::vector<BadSample>& bad,
                   const motion::TimedPath& timed, std::vector<double>& cap,
                   std::vector<bool>& exact, const constraints::StateValidator& validator,
                   constraints::ValidatorData& data, robot::RobotData& fk, double step) {
  std::vector<Eigen::VectorXd>& w = part.plan.trajectory;
  const std::size_t n = w.size();
  if (n < 2) return false;
  const std::vector<double>& times = timed.waypointTimes();
  const std::vector<double>& dev = timed.blendDeviations();
  std::vector<char> shrink(n, 0);
  std::vector<std::pair<std::size_t, Eigen::VectorXd>> detours;  // ascending segments
  for (const BadSample& s : bad) {
    auto i =
        static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), s.t) - times.begin());
    i = std::min(i == 0 ? 0 : i - 1, n - 2);
    while (i + 2 < n && (w[i + 1] - w[i]).norm() <= kSame) ++i;
    if ((w[i + 1] - w[i]).norm() <= kSame) continue;
    const Eigen::VectorXd p = nearestOnSegment(s.q, w[i], w[i + 1]);
    if ((s.q - p).norm() > kOnPath) {
      std::size_t k = (s.q - w[i]).norm() <= (s.q - w[i + 1]).norm() ? i : i + 1;
      if (dev[k] == 0.0) k = k == i ? i + 1 : i;
      if (dev[k] > 0.0) shrink[k] = 1;
    } else if (detours.empty() || detours.back().first != i) {
      detours.emplace_back(i, p);
    }
  }
  bool changed = false;
  for (std::size_t k = 0; k < n; ++k) {
    if (shrink[k] == 0) continue;
    const double next = 0.5 * dev[k];
    cap[k] = next < step / 8.0 ? 0.0 : next;
    ++part.sample_check.blends_shrunk;
    changed = true;
  }
  const robot::RobotModel& model = validator.robot();
  for (auto it = detours.rbegin(); it != detours.rend(); ++it) {
    const std::size_t i = it->first;
    const std::vector<Eigen::VectorXd> extra =
        detour(validator, data, w[i], w[i + 1], it->second, part.X_WB, step);
    if (extra.empty()) continue;
    motion::JointPath sub = {w[i]};
    sub.insert(sub.end(), extra.begin(), extra.end());
    sub.push_back(w[i + 1]);
    part.plan.path_length_m += motion::toolPathLength(model, fk, sub, step) -
                               motion::toolPathLength(model, fk, {w[i], w[i + 1]}, step);
    const auto at = static_cast<std::ptrdiff_t>(i + 1);
    w.insert(w.begin() + at, extra.begin(), extra.end());
    if (i + 1 <= part.plan.waypoint_guard.size()) {
      part.plan.waypoint_guard.insert(part.plan.waypoint_guard.begin() + at, extra.size(), -1);
    }
    cap.insert(cap.begin() + at, extra.size(), std::numeric_limits<double>::infinity());
    exact.insert(exact.begin() + at, extra.size(), false);
    ++part.sample_check.detours;
    changed = true;
  }
  return changed;
}
}  // namespace

void timeSolution(placement::Solution& solution, const constraints::StateValidator& validator,
                  motion::TimingLimits limits, const TimingStepSettings& settings,
                  const coverage::TargetPoints* targets) {
  if (settings.blend_guards && targets == nullptr) {
    throw InvalidArgument("timeSolution: blending at guards needs the target points");
  }
  const Stopwatch watch;
  limits.continuous.assign(static_cast<std::size_t>(limits.max_velocity.size()), false);
  const robot::JointSpace space(validator.robot(), settings.wrap_continuous);
  for (std::size_t j = 0; j < limits.continuous.size(); ++j) {
    limits.continuous[j] = space.wraps(static_cast<Eigen::Index>(j));
  }
  tbb::parallel_for(std::size_t{0}, solution.partials.size(), [&](std::size_t k) {
    placement::PartialSolution& part = solution.partials[k];
    if (part.plan.trajectory.empty()) {
      part.timing = {};
      return;
    }
    constraints::ValidatorData data(validator);
    motion::TimingOptions options;
    options.max_deviation =
        Eigen::VectorXd::Constant(limits.max_velocity.size(), settings.blend_deviation);
    options.check_step = settings.check_step;
    // Coverage happens at the guards: the trajectory passes them exactly (no blend there).
    options.exact.assign(part.plan.trajectory.size(), false);
    for (std::size_t i = 0; i < part.plan.waypoint_guard.size() && i < options.exact.size(); ++i) {
      options.exact[i] = part.plan.waypoint_guard[i] >= 0;
    }
    options.check = [&](const std::vector<Eigen::VectorXd>& states) {
      for (const auto& q : states) {
        if (!validator.isValid(data, q, part.X_WB)) return false;
      }
      return true;
    };
    std::vector<std::vector<int>> assigned;
    robot::RobotData fk(validator.robot());
    if (settings.blend_guards) {
      assigned = guardAssignment(part.plan, *targets);
      options.exact_check = [&](std::size_t waypoint, const std::vector<Eigen::VectorXd>& states) {
        const int g = guardAt(part.plan, waypoint);
        if (g < 0) return false;
        return guardBlendKeepsCoverage(validator.robot(), fk, part.X_WB, settings.coverage_radius,
                                       settings.standoff, states,
                                       assigned[static_cast<std::size_t>(g)], *targets);
      };
    }
    part.sample_check = {};
    std::unique_ptr<motion::TimedPath> timed;
    std::vector<double> cap;  // per waypoint, the repair's largest blend deviation
    for (int round = 1;; ++round) {
      options.max_blend = cap;
      timed = motion::timeParameterize(part.plan.trajectory, limits, options);
      part.sample_check.timings = round;
      if (!(settings.sample_dt > 0.0)) break;
      std::size_t count = 0;
      const std::vector<BadSample> bad =
          invalidSamples(*timed, settings.sample_dt, validator, part.X_WB, count);
      part.sample_check.dt_s = settings.sample_dt;
      part.sample_check.samples = count;
      part.sample_check.invalid = bad.size();
      if (bad.empty() || !settings.repair || round == kMaxRepairTimings) break;
      if (cap.empty()) {
        cap.assign(part.plan.trajectory.size(), std::numeric_limits<double>::infinity());
      }
      if (!repairSamples(part, bad, *timed, cap, options.exact, validator, data, fk,
                         settings.check_step)) {
        break;
      }
    }
    part.timing = motion::timingOf(*timed, limits);
  });
  solution.timing_s = watch.seconds();
}

std::vector<int> timedCoverage(const placement::PartialSolution& part,
                               const robot::RobotModel& model,
                               const coverage::TargetPoints& targets, double coverage_radius,
                               double standoff, double dt) {
  const auto path = motion::retime(part.plan.trajectory, part.timing);
  std::vector<motion::TimedState> samples = path->sampleEvery(dt);
  for (const double t : path->waypointTimes()) samples.push_back(path->sample(t));
  robot::RobotData data(model);
  std::vector<int> out, hits;
  for (const motion::TimedState& s : samples) {
    robot::toolForwardKinematics(model, data, s.q);
    targets.index.radiusSearch(coverage::toolFocus(model, data, part.X_WB, standoff),
                               coverage_radius, hits);
    out.insert(out.end(), hits.begin(), hits.end());
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

SpeedRatios speedRatios(const std::vector<Eigen::VectorXd>& waypoints,
                        const motion::TrajectoryTiming& timing, int samples) {
  const auto path = motion::retime(waypoints, timing);
  const Eigen::VectorXd& v = timing.limits.max_velocity;
  SpeedRatios out;
  out.ratio.assign(static_cast<std::size_t>(v.size()), {});
  const int n = std::max(1, samples);
  for (int i = 0; i <= n; ++i) {
    const double t = path->duration() * static_cast<double>(i) / static_cast<double>(n);
    const motion::TimedState s = path->sample(t);
    out.t.push_back(t);
    for (Eigen::Index j = 0; j < v.size(); ++j) {
      out.ratio[static_cast<std::size_t>(j)].push_back(std::abs(s.qd[j]) / v[j]);
    }
  }
  return out;
}

}  // namespace placecover::pipeline
