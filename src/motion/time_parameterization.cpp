#include "placecover/motion/time_parameterization.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "placecover/core/error.hpp"
#include "placecover/robot/joint_space.hpp"

// The path follows Kunz & Stilman (RSS 2012): straight segments between the waypoints joined by
// circular blends, exact stops where a blend is impossible. The time law lives in the phase
// plane (s, x = sdot^2): the velocity limits bound x from above (the velocity limit curve), the
// acceleration limits bound sddot = dx/(2 ds) by constraints that are linear in (sddot, x), so
// on the blends' curvature they bound x as well (the acceleration limit curve). The path is cut
// into a grid of intervals of constant sddot; a backward integration from the final rest state
// computes, at every grid point, the largest x from which the end is still reachable (the
// envelope of the backward integrations from all switching points, clipped by the limit
// curves), then a forward integration from rest takes the largest feasible sddot that stays
// under that envelope. Both passes enforce every constraint at both ends of every interval.

namespace placecover::motion {
namespace {

constexpr double kPi = 3.141592653589793238463;
constexpr double kSameTol = 1e-12;     // distinct waypoints (Euclidean, rad or m)
constexpr double kStraightTol = 1e-6;  // turning angle below which a corner is straight (rad)
constexpr double kReversalTol = 1e-6;  // turning angle within this of pi is a reversal
constexpr double kArcStep = 0.02;      // rad of arc per grid interval at most
constexpr std::size_t kMaxGrid = 4000000;

[[noreturn]] void bad(const std::string& what) { throw InvalidArgument(what); }

void checkVector(const char* fn, const char* name, const Eigen::VectorXd& v, Eigen::Index n,
                 bool positive) {
  if (v.size() != n) {
    bad(std::string(fn) + ": expected " + name + " of size " + std::to_string(n) + ", got " +
        std::to_string(v.size()));
  }
  for (Eigen::Index j = 0; j < n; ++j) {
    if (!std::isfinite(v[j]) || (positive ? !(v[j] > 0.0) : v[j] < 0.0)) {
      bad(std::string(fn) + ": expected " + name + "[" + std::to_string(j) + "] " +
          (positive ? "> 0" : ">= 0") + ", got " + std::to_string(v[j]));
    }
  }
}

// Validates the inputs and returns the waypoints with continuous joints unwrapped.
std::vector<Eigen::VectorXd> checkedWaypoints(const char* fn,
                                              const std::vector<Eigen::VectorXd>& waypoints,
                                              const TimingLimits& limits) {
  if (waypoints.empty()) bad(std::string(fn) + ": expected at least one waypoint, got none");
  const Eigen::Index n = waypoints[0].size();
  if (n == 0) bad(std::string(fn) + ": expected waypoints with at least one joint");
  checkVector(fn, "max_velocity", limits.max_velocity, n, true);
  checkVector(fn, "max_acceleration", limits.max_acceleration, n, true);
  if (!limits.continuous.empty() && limits.continuous.size() != static_cast<std::size_t>(n)) {
    bad(std::string(fn) + ": expected continuous of size " + std::to_string(n) + ", got " +
        std::to_string(limits.continuous.size()));
  }
  std::vector<Eigen::VectorXd> out = waypoints;
  for (std::size_t k = 0; k < out.size(); ++k) {
    if (out[k].size() != n) {
      bad(std::string(fn) + ": expected waypoint " + std::to_string(k) + " of size " +
          std::to_string(n) + ", got " + std::to_string(out[k].size()));
    }
    if (!out[k].allFinite()) {
      bad(std::string(fn) + ": waypoint " + std::to_string(k) + " is not finite");
    }
  }
  robot::JointSpace(limits.continuous).unwrap(out);
  return out;
}

// One piece of the path, parameterised by arc length ds in [0, length].
struct Piece {
  bool arc = false;
  Eigen::VectorXd a;  // line: start point; arc: centre
  Eigen::VectorXd x;  // line: unit direction; arc: unit vector centre -> arc start
  Eigen::VectorXd y;  // arc: unit direction of motion at the arc start
  double radius = 0.0;
  double length = 0.0;
  double s0 = 0.0;  // arc length of the piece start along the path

  Eigen::VectorXd position(double ds) const {
    if (!arc) return a + ds * x;
    const double th = ds / radius;
    return a + radius * (std::cos(th) * x + std::sin(th) * y);
  }
  Eigen::VectorXd tangent(double ds) const {
    if (!arc) return x;
    const double th = ds / radius;
    return -std::sin(th) * x + std::cos(th) * y;
  }
  Eigen::VectorXd curvature(double ds) const {
    if (!arc) return Eigen::VectorXd::Zero(x.size());
    const double th = ds / radius;
    return -(std::cos(th) * x + std::sin(th) * y) / radius;
  }
};

// The geometry: pieces, where the path must stop, and where each waypoint is passed.
struct Geometry {
  std::vector<Piece> pieces;
  std::vector<double> stops;       // arc lengths of the exact stops (interior)
  std::vector<double> waypoint_s;  // arc length of the path point nearest each waypoint
  std::vector<double> deviation;   // per waypoint, the blend deviation used
  double length = 0.0;
};

// A corner between two distinct segments: unit directions in and out, turning angle.
struct Corner {
  Eigen::VectorXd u1, u2;
  double angle = 0.0;
  double half_in = 0.0, half_out = 0.0;  // half lengths of the adjacent segments
};

bool straight(const Corner& c) { return c.angle < kStraightTol; }
bool reversal(const Corner& c) { return c.angle > kPi - kReversalTol; }

// Distance along each segment from the corner to the blend's tangent points for deviation dev.
double tangentDistance(const Corner& c, double dev) {
  const double h = 0.5 * c.angle;
  return std::min({dev * std::sin(h) / (1.0 - std::cos(h)), c.half_in, c.half_out});
}

// The largest deviation (Euclidean, in joint space) whose per-joint deviation of the arc's
// midpoint from the corner stays within max_deviation, and within the segments' halves.
double allowedDeviation(const Corner& c, const Eigen::VectorXd& max_deviation) {
  if (max_deviation.size() == 0 || straight(c) || reversal(c)) return 0.0;
  const Eigen::VectorXd b = (c.u2 - c.u1).normalized();
  double dev = std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < b.size(); ++j) {
    if (std::abs(b[j]) > 1e-15) dev = std::min(dev, max_deviation[j] / std::abs(b[j]));
  }
  const double h = 0.5 * c.angle;
  const double by_segments = std::min(c.half_in, c.half_out) * (1.0 - std::cos(h)) / std::sin(h);
  return std::min(dev, by_segments);
}

struct Distinct {
  std::vector<Eigen::VectorXd> points;
  std::vector<std::size_t> of_waypoint;  // index of the distinct point of each waypoint
  std::vector<Corner> corners;           // per distinct point (ends: unused)
};

Distinct distinctPoints(const std::vector<Eigen::VectorXd>& w) {
  Distinct d;
  for (const auto& q : w) {
    if (d.points.empty() || (q - d.points.back()).norm() > kSameTol) d.points.push_back(q);
    d.of_waypoint.push_back(d.points.size() - 1);
  }
  d.corners.resize(d.points.size());
  for (std::size_t k = 1; k + 1 < d.points.size(); ++k) {
    Corner& c = d.corners[k];
    const Eigen::VectorXd in = d.points[k] - d.points[k - 1];
    const Eigen::VectorXd out = d.points[k + 1] - d.points[k];
    c.u1 = in.normalized();
    c.u2 = out.normalized();
    c.angle = 2.0 * std::asin(std::min(1.0, 0.5 * (c.u2 - c.u1).norm()));
    c.half_in = 0.5 * in.norm();
    c.half_out = 0.5 * out.norm();
  }
  return d;
}

Piece arcAt(const Eigen::VectorXd& p, const Corner& c, double dev) {
  const double h = 0.5 * c.angle;
  const double l = tangentDistance(c, dev);
  Piece arc;
  arc.arc = true;
  arc.radius = l / std::tan(h);
  const Eigen::VectorXd b = (c.u2 - c.u1).normalized();
  arc.a = p + (arc.radius / std::cos(h)) * b;
  const Eigen::VectorXd t1 = p - l * c.u1;
  arc.x = (t1 - arc.a).normalized();
  arc.y = (c.u1 - c.u1.dot(arc.x) * arc.x).normalized();
  arc.length = arc.radius * c.angle;
  return arc;
}

// Builds the path through the distinct points with the deviation dev[k] at distinct point k
// (0: no blend; a stop unless the corner is straight). stop_all: stop at every interior point.
Geometry buildGeometry(const Distinct& d, const std::vector<double>& dev, bool stop_all) {
  Geometry g;
  const std::size_t m = d.points.size();
  std::vector<double> l(m, 0.0);
  for (std::size_t k = 1; k + 1 < m; ++k) {
    if (dev[k] > 0.0) l[k] = tangentDistance(d.corners[k], dev[k]);
  }
  std::vector<double> point_s(m, 0.0);
  double s = 0.0;
  auto add = [&](Piece piece) {
    piece.s0 = s;
    s += piece.length;
    if (piece.length > 0.0) g.pieces.push_back(std::move(piece));
  };
  for (std::size_t k = 0; k + 1 < m; ++k) {
    const Eigen::VectorXd seg = d.points[k + 1] - d.points[k];
    const double len = seg.norm();
    const Eigen::VectorXd u = seg / len;
    Piece line;
    line.a = d.points[k] + l[k] * u;
    line.x = u;
    line.length = std::max(0.0, len - l[k] - l[k + 1]);
    add(std::move(line));
    if (k + 2 < m && l[k + 1] > 0.0) {
      Piece arc = arcAt(d.points[k + 1], d.corners[k + 1], dev[k + 1]);
      point_s[k + 1] = s + 0.5 * arc.length;
      add(std::move(arc));
    } else if (k + 2 < m) {
      point_s[k + 1] = s;
      if (stop_all || !straight(d.corners[k + 1])) g.stops.push_back(s);
    }
  }
  point_s[m - 1] = s;
  g.length = s;
  for (const std::size_t k : d.of_waypoint) {
    g.waypoint_s.push_back(point_s[k]);
    g.deviation.push_back(dev[k]);
  }
  return g;
}

// The time law: knots s_i with x_i = sdot_i^2, constant sddot u_i on [s_i, s_{i+1}] (piece
// piece_i), times t_i.
struct Knots {
  std::vector<double> s, x, u, t;
  std::vector<std::size_t> piece;
};

class PhasePath final : public TimedPath {
 public:
  PhasePath(Geometry g, Knots k, Eigen::VectorXd start, std::string method)
      : g_(std::move(g)), k_(std::move(k)), start_(std::move(start)), method_(std::move(method)) {
    for (const double s : g_.waypoint_s) times_.push_back(timeAt(s));
  }
  double duration() const override { return k_.t.back(); }
  const std::vector<double>& waypointTimes() const override { return times_; }
  const std::vector<double>& blendDeviations() const override { return g_.deviation; }
  std::string method() const override { return method_; }

  TimedState sample(double t) const override {
    TimedState out;
    out.t = std::clamp(t, 0.0, duration());
    const Eigen::Index n = start_.size();
    if (k_.u.empty()) {
      out.q = start_;
      out.qd = out.qdd = Eigen::VectorXd::Zero(n);
      return out;
    }
    const auto it = std::upper_bound(k_.t.begin(), k_.t.end(), out.t);
    std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, it - k_.t.begin() - 1));
    i = std::min(i, k_.u.size() - 1);
    const double tau = out.t - k_.t[i];
    const double v0 = std::sqrt(k_.x[i]);
    const double u = k_.u[i];
    const double s = std::clamp(k_.s[i] + v0 * tau + 0.5 * u * tau * tau, k_.s[i], k_.s[i + 1]);
    const double sd = std::max(0.0, v0 + u * tau);
    const Piece& p = g_.pieces[k_.piece[i]];
    const double ds = std::clamp(s - p.s0, 0.0, p.length);
    out.q = p.position(ds);
    const Eigen::VectorXd d1 = p.tangent(ds);
    out.qd = d1 * sd;
    out.qdd = d1 * u + p.curvature(ds) * (sd * sd);
    return out;
  }

 private:
  double timeAt(double s) const {
    if (k_.u.empty()) return 0.0;
    const auto it = std::upper_bound(k_.s.begin(), k_.s.end(), s);
    std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, it - k_.s.begin() - 1));
    i = std::min(i, k_.u.size() - 1);
    const double ds = std::clamp(s - k_.s[i], 0.0, k_.s[i + 1] - k_.s[i]);
    const double v0 = std::sqrt(k_.x[i]);
    const double v1 = std::sqrt(std::max(0.0, k_.x[i] + 2.0 * k_.u[i] * ds));
    return v0 + v1 > 0.0 ? k_.t[i] + 2.0 * ds / (v0 + v1) : k_.t[i];
  }

  Geometry g_;
  Knots k_;
  Eigen::VectorXd start_;
  std::string method_;
  std::vector<double> times_;
};

// Fills the times of knots whose s, x, u are set.
void fillTimes(Knots& k) {
  k.t.assign(k.s.size(), 0.0);
  for (std::size_t i = 0; i + 1 < k.s.size(); ++i) {
    const double sum = std::sqrt(k.x[i]) + std::sqrt(k.x[i + 1]);
    if (!(sum > 0.0))
      throw Error("timeParameterize: the path velocity stalled at s = " + std::to_string(k.s[i]));
    k.t[i + 1] = k.t[i] + 2.0 * (k.s[i + 1] - k.s[i]) / sum;
  }
}

// Linear constraint c u + d x <= e on one interval (u: sddot, x: sdot^2 at its start).
struct Lin {
  double c, d, e;
};

// The constraints of one interval of length h: the joint accelerations at both ends within the
// limits (the end's x is x + 2 h u), each |c u + d x| <= a, and x at the end within
// [0, x_end_max].
void intervalConstraints(const Eigen::VectorXd& d1a, const Eigen::VectorXd& d2a,
                         const Eigen::VectorXd& d1b, const Eigen::VectorXd& d2b, double h,
                         const Eigen::VectorXd& amax, double x_end_max, std::vector<Lin>& out) {
  out.clear();
  // Constraints on u alone (straight pieces: no curvature) fold into one bound each way, so the
  // pairwise elimination below stays small.
  double u_hi = std::numeric_limits<double>::infinity();
  auto add = [&](double c, double d, double e) {
    if (d == 0.0) {
      if (std::abs(c) > 1e-300) u_hi = std::min(u_hi, e / std::abs(c));
    } else {
      out.push_back({c, d, e});
      out.push_back({-c, -d, e});
    }
  };
  for (Eigen::Index j = 0; j < amax.size(); ++j) {
    add(d1a[j], d2a[j], amax[j]);
    add(d1b[j] + 2.0 * h * d2b[j], d2b[j], amax[j]);
  }
  if (std::isfinite(u_hi)) {
    out.push_back({1.0, 0.0, u_hi});
    out.push_back({-1.0, 0.0, u_hi});
  }
  out.push_back({2.0 * h, 1.0, x_end_max});
  out.push_back({-2.0 * h, -1.0, 0.0});
}

// The feasible range of u at a given x (lo > hi when empty).
std::pair<double, double> uRange(const std::vector<Lin>& cs, double x) {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  for (const Lin& l : cs) {
    if (l.c > 1e-300) hi = std::min(hi, (l.e - l.d * x) / l.c);
    if (l.c < -1e-300) lo = std::max(lo, (l.e - l.d * x) / l.c);
  }
  return {lo, hi};
}

// The largest x >= 0 for which some u satisfies every constraint (Fourier-Motzkin on u).
double maxFeasibleX(const std::vector<Lin>& cs, double x_cap) {
  double hi = x_cap;
  auto bound = [&](double a, double b) {  // a x <= b
    if (a > 1e-300) hi = std::min(hi, b / a);
  };
  for (const Lin& p : cs) {
    if (p.c > 1e-300) {
      for (const Lin& q : cs) {
        if (q.c < -1e-300) bound(q.d * p.c - p.d * q.c, q.e * p.c - p.e * q.c);
      }
    } else if (p.c >= -1e-300) {
      bound(p.d, p.e);
    }
  }
  return std::max(0.0, hi);
}

// The velocity limit of x on [ds0, ds1] of a piece: min_j v_j^2 / max |q'_j|^2 (on an arc the
// maximum of |q'_j| is bounded by the ends plus the curvature of the sinusoid).
double velocityCap(const Piece& p, double ds0, double ds1, const Eigen::VectorXd& vmax) {
  const Eigen::VectorXd a = p.tangent(ds0);
  const Eigen::VectorXd b = p.tangent(ds1);
  const double dth = p.arc ? (ds1 - ds0) / p.radius : 0.0;
  double cap = std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < vmax.size(); ++j) {
    double m = std::max(std::abs(a[j]), std::abs(b[j]));
    if (p.arc) m += std::hypot(p.x[j], p.y[j]) * dth * dth / 8.0;
    if (m > 1e-300) cap = std::min(cap, vmax[j] * vmax[j] / (m * m));
  }
  return cap;
}

Knots optimalKnots(const Geometry& g, const TimingLimits& limits, double step) {
  Knots k;
  k.s.push_back(0.0);
  if (g.pieces.empty()) {
    k.x.push_back(0.0);
    k.t.push_back(0.0);
    return k;
  }
  // The grid: each piece in equal intervals of about step times its top path speed.
  std::vector<double> cap;  // per interval, velocity limit of x
  std::size_t stop_index = 0;
  std::vector<bool> stop_at{false};
  double intervals = 0.0;  // about, at the nominal step
  for (const Piece& p : g.pieces) {
    intervals += p.length / (step * std::sqrt(velocityCap(p, 0.0, 0.0, limits.max_velocity)));
  }
  const double scale = std::max(1.0, intervals / static_cast<double>(kMaxGrid));
  for (std::size_t pi = 0; pi < g.pieces.size(); ++pi) {
    const Piece& p = g.pieces[pi];
    const double vtop = std::sqrt(velocityCap(p, 0.0, 0.0, limits.max_velocity));
    double h = std::min(p.length, step * scale * vtop);
    if (p.arc) h = std::min(h, kArcStep * p.radius);
    // At least two intervals: a piece between two stops needs a knot where it moves.
    const auto n = static_cast<std::size_t>(std::max(2.0, std::ceil(p.length / h)));
    for (std::size_t i = 0; i < n; ++i) {
      const double a = p.length * static_cast<double>(i) / static_cast<double>(n);
      const double b =
          i + 1 == n ? p.length : p.length * static_cast<double>(i + 1) / static_cast<double>(n);
      k.s.push_back(p.s0 + b);
      k.piece.push_back(pi);
      cap.push_back(velocityCap(p, a, b, limits.max_velocity));
      stop_at.push_back(false);
    }
    // A stop at the end of this piece?
    while (stop_index < g.stops.size() && g.stops[stop_index] <= p.s0 + p.length + 1e-12) {
      if (g.stops[stop_index] >= p.s0 + p.length - 1e-12) stop_at.back() = true;
      ++stop_index;
    }
  }
  const std::size_t N = k.s.size() - 1;  // intervals
  std::vector<double> xcap(N + 1, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < N; ++i) {
    xcap[i] = std::min(xcap[i], cap[i]);
    xcap[i + 1] = std::min(xcap[i + 1], cap[i]);
  }
  xcap[0] = xcap[N] = 0.0;
  for (std::size_t i = 0; i <= N; ++i) {
    if (stop_at[i]) xcap[i] = 0.0;
  }
  auto constraints = [&](std::size_t i, double x_end_max, std::vector<Lin>& cs) {
    const Piece& p = g.pieces[k.piece[i]];
    const double a = k.s[i] - p.s0;
    const double b = k.s[i + 1] - p.s0;
    intervalConstraints(p.tangent(a), p.curvature(a), p.tangent(b), p.curvature(b),
                        k.s[i + 1] - k.s[i], limits.max_acceleration, x_end_max, cs);
  };
  // Backward: the largest x at each knot from which the end is reachable.
  std::vector<double> reach(N + 1, 0.0);
  std::vector<Lin> cs;
  for (std::size_t i = N; i-- > 0;) {
    constraints(i, reach[i + 1], cs);
    reach[i] = maxFeasibleX(cs, xcap[i]);
  }
  // Forward: the largest feasible acceleration that stays within reach.
  k.x.assign(N + 1, 0.0);
  k.u.assign(N, 0.0);
  for (std::size_t i = 0; i < N; ++i) {
    constraints(i, reach[i + 1], cs);
    auto [lo, hi] = uRange(cs, k.x[i]);
    const double u = hi >= lo ? hi : 0.5 * (lo + hi);
    const double h2 = 2.0 * (k.s[i + 1] - k.s[i]);
    k.x[i + 1] = std::clamp(k.x[i] + h2 * u, 0.0, reach[i + 1]);
    k.u[i] = (k.x[i + 1] - k.x[i]) / h2;
  }
  fillTimes(k);
  return k;
}

// The states of one blend, spaced at no more than step (Euclidean, so per joint too).
std::vector<Eigen::VectorXd> blendStates(const Piece& arc, double step) {
  const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil(arc.length / step)));
  std::vector<Eigen::VectorXd> out;
  for (std::size_t i = 0; i <= n; ++i) {
    out.push_back(arc.position(arc.length * static_cast<double>(i) / static_cast<double>(n)));
  }
  return out;
}

constexpr int kHalvings = 4;

}  // namespace

std::vector<TimedState> TimedPath::sampleEvery(double dt) const {
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    bad("sampleEvery: expected dt > 0, got " + std::to_string(dt));
  }
  std::vector<TimedState> out;
  const double end = duration();
  for (std::size_t i = 0;; ++i) {
    const double t = static_cast<double>(i) * dt;
    if (t >= end - 1e-9 * dt) break;
    out.push_back(sample(t));
  }
  out.push_back(sample(end));
  return out;
}

std::unique_ptr<TimedPath> timeParameterize(const std::vector<Eigen::VectorXd>& waypoints,
                                            const TimingLimits& limits,
                                            const TimingOptions& options) {
  const char* fn = "timeParameterize";
  const std::vector<Eigen::VectorXd> w = checkedWaypoints(fn, waypoints, limits);
  const Eigen::Index n = w[0].size();
  if (options.max_deviation.size() != 0) {
    checkVector(fn, "max_deviation", options.max_deviation, n, false);
  }
  if (!(options.integration_step > 0.0) || !std::isfinite(options.integration_step)) {
    bad(std::string(fn) + ": expected integration_step > 0");
  }
  if ((options.check || options.exact_check) &&
      (!(options.check_step > 0.0) || !std::isfinite(options.check_step))) {
    bad(std::string(fn) + ": expected check_step > 0");
  }
  const Distinct d = distinctPoints(w);
  std::vector<double> dev(d.points.size(), 0.0);
  if (!options.fixed_deviations.empty()) {
    if (options.fixed_deviations.size() != w.size()) {
      bad(std::string(fn) + ": expected fixed_deviations of size " + std::to_string(w.size()) +
          ", got " + std::to_string(options.fixed_deviations.size()));
    }
    for (std::size_t k = w.size(); k-- > 0;) {  // the first waypoint of a group decides
      const double v = options.fixed_deviations[k];
      if (!std::isfinite(v) || v < 0.0) {
        bad(std::string(fn) + ": expected fixed_deviations[" + std::to_string(k) + "] >= 0, got " +
            std::to_string(v));
      }
      dev[d.of_waypoint[k]] = v;
    }
    for (std::size_t k = 0; k < d.points.size(); ++k) {
      const Corner& c = d.corners[k];
      if (k == 0 || k + 1 == d.points.size() || straight(c) || reversal(c)) dev[k] = 0.0;
    }
  } else {
    std::vector<bool> exact(d.points.size(), false);
    if (!options.exact.empty()) {
      if (options.exact.size() != w.size()) {
        bad(std::string(fn) + ": expected exact of size " + std::to_string(w.size()) + ", got " +
            std::to_string(options.exact.size()));
      }
      for (std::size_t k = 0; k < w.size(); ++k) {
        if (options.exact[k]) exact[d.of_waypoint[k]] = true;
      }
    }
    std::vector<double> cap(d.points.size(), std::numeric_limits<double>::infinity());
    if (!options.max_blend.empty()) {
      if (options.max_blend.size() != w.size()) {
        bad(std::string(fn) + ": expected max_blend of size " + std::to_string(w.size()) +
            ", got " + std::to_string(options.max_blend.size()));
      }
      for (std::size_t k = 0; k < w.size(); ++k) {
        const double v = options.max_blend[k];
        if (std::isnan(v) || v < 0.0) {
          bad(std::string(fn) + ": expected max_blend[" + std::to_string(k) + "] >= 0, got " +
              std::to_string(v));
        }
        cap[d.of_waypoint[k]] = std::min(cap[d.of_waypoint[k]], v);
      }
    }
    std::vector<std::size_t> first_waypoint(d.points.size(), 0);
    for (std::size_t k = w.size(); k-- > 0;) first_waypoint[d.of_waypoint[k]] = k;
    for (std::size_t k = 1; k + 1 < d.points.size(); ++k) {
      if (exact[k] && !options.exact_check) continue;
      dev[k] = std::min(allowedDeviation(d.corners[k], options.max_deviation), cap[k]);
      if ((!options.check && !exact[k]) || dev[k] == 0.0) continue;
      for (int tries = 0;; ++tries) {
        if (tries == kHalvings) {
          dev[k] = 0.0;
          break;
        }
        const std::vector<Eigen::VectorXd> states =
            blendStates(arcAt(d.points[k], d.corners[k], dev[k]), options.check_step);
        if ((!options.check || options.check(states)) &&
            (!exact[k] || options.exact_check(first_waypoint[k], states))) {
          break;
        }
        dev[k] *= 0.5;
      }
    }
  }
  Geometry g = buildGeometry(d, dev, false);
  Knots k = optimalKnots(g, limits, options.integration_step);
  return std::make_unique<PhasePath>(std::move(g), std::move(k), w[0], "totg");
}

std::unique_ptr<TimedPath> trapezoidalStops(const std::vector<Eigen::VectorXd>& waypoints,
                                            const TimingLimits& limits) {
  const std::vector<Eigen::VectorXd> w = checkedWaypoints("trapezoidalStops", waypoints, limits);
  const Distinct d = distinctPoints(w);
  Geometry g = buildGeometry(d, std::vector<double>(d.points.size(), 0.0), true);
  Knots k;
  k.s.push_back(0.0);
  k.x.push_back(0.0);
  for (std::size_t pi = 0; pi < g.pieces.size(); ++pi) {
    const Piece& p = g.pieces[pi];
    double v2 = std::numeric_limits<double>::infinity();
    double a = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < p.x.size(); ++j) {
      const double u = std::abs(p.x[j]);
      if (u <= 1e-300) continue;
      v2 = std::min(v2, std::pow(limits.max_velocity[j] / u, 2));
      a = std::min(a, limits.max_acceleration[j] / u);
    }
    auto knot = [&](double s, double x, double u) {
      k.s.push_back(p.s0 + s);
      k.x.push_back(x);
      k.u.push_back(u);
      k.piece.push_back(pi);
    };
    const double ramp = v2 / (2.0 * a);
    if (2.0 * ramp >= p.length) {  // triangle
      knot(0.5 * p.length, a * p.length, a);
      knot(p.length, 0.0, -a);
    } else {
      knot(ramp, v2, a);
      knot(p.length - ramp, v2, 0.0);
      knot(p.length, 0.0, -a);
    }
  }
  fillTimes(k);
  return std::make_unique<PhasePath>(std::move(g), std::move(k), w[0], "trapezoidal");
}

TrajectoryTiming timingOf(const TimedPath& path, const TimingLimits& limits) {
  TrajectoryTiming t;
  t.method = path.method();
  t.duration_s = path.duration();
  t.waypoint_time_s = path.waypointTimes();
  t.blend_deviation = path.blendDeviations();
  t.limits = limits;
  return t;
}

std::unique_ptr<TimedPath> retime(const std::vector<Eigen::VectorXd>& waypoints,
                                  const TrajectoryTiming& timing) {
  if (timing.method == "trapezoidal") return trapezoidalStops(waypoints, timing.limits);
  if (timing.method != "totg") {
    bad("unknown timing method '" + timing.method + "' (expected totg | trapezoidal)");
  }
  TimingOptions options;
  options.fixed_deviations = timing.blend_deviation;
  return timeParameterize(waypoints, timing.limits, options);
}

double velocityLowerBound(const std::vector<Eigen::VectorXd>& waypoints,
                          const TimingLimits& limits) {
  const std::vector<Eigen::VectorXd> w = checkedWaypoints("velocityLowerBound", waypoints, limits);
  double total = 0.0;
  for (std::size_t k = 1; k < w.size(); ++k) {
    total += ((w[k] - w[k - 1]).cwiseAbs().cwiseQuotient(limits.max_velocity)).maxCoeff();
  }
  return total;
}

}  // namespace placecover::motion
