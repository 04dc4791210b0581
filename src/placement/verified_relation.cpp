#include "placecover/placement/verified_relation.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>

#include "placecover/core/error.hpp"
#include "placecover/core/rng.hpp"
#include "placecover/core/timer.hpp"

namespace placecover::placement {

namespace {
constexpr std::uint64_t kVerifyStream = 0x7e41f;
constexpr std::uint64_t kLibraryStream = 0x5eedb;
// rad beyond the normal tolerance: library seeds whose tool axis is that near the wanted one
constexpr double kLibraryAngleMargin = 0.3;
constexpr std::size_t kMaxSeeds = 2;
// of coverage_radius: how far from a point the slack attempt aims (a margin for the axis tolerance)
constexpr double kSlackFraction = 0.6;
// The exhaustive effort's slack ring: directions in the normal's plane (the first towards the
// base), IK attempts per slack target (random restarts after the transport attempt).
constexpr int kExhaustiveSlackDirections = 6;
constexpr int kExhaustiveSlackAttempts = 5;
constexpr std::size_t kNoCell =
    static_cast<std::size_t>(-1);  // witnesses an IK check starts from before its own attempts
}  // namespace

namespace {
// Largest angle between a unit direction and its nearest bin (estimated on a finer Fibonacci
// set, plus a margin for the directions between its points).
double coveringRadius(const reachability::DirectionSet& bins) {
  const reachability::DirectionSet probe(reachability::kMaxDirections);
  double worst = 0.0;
  for (const auto& d : probe.directions()) {
    worst = std::max(worst, std::acos(std::clamp(d.dot(bins[bins.nearest(d)]), -1.0, 1.0)));
  }
  const double probe_spacing = std::sqrt(4.0 * std::numbers::pi / probe.size());
  return worst + probe_spacing;
}
}  // namespace

ReachBound::ReachBound(const reachability::ReachabilityMap& map, int dilation,
                       double axis_tolerance) {
  if (dilation < 0) {
    throw InvalidArgument("ReachBound: expected dilation >= 0, got " + std::to_string(dilation));
  }
  const auto& grid = map.grid();
  resolution_ = grid.resolution;
  inv_resolution_ = 1.0 / grid.resolution;
  min_key_ = grid.min_key - Eigen::Vector3i::Constant(dilation);
  dims_ = grid.dims + Eigen::Vector3i::Constant(2 * dilation);
  const auto& codes = map.positionCodes();
  if (codes.empty()) return;
  const auto nx = static_cast<std::size_t>(dims_.x());
  const std::size_t nxy = nx * static_cast<std::size_t>(dims_.y());
  cells_.assign(nxy * static_cast<std::size_t>(dims_.z()), 0);
  // Separable max filter: mark reached voxels, then dilate along x, y and z in turn.
  for (int z = 0; z < grid.dims.z(); ++z) {
    for (int y = 0; y < grid.dims.y(); ++y) {
      for (int x = 0; x < grid.dims.x(); ++x) {
        const std::size_t v = (static_cast<std::size_t>(z) * grid.dims.y() + y) * grid.dims.x() + x;
        if (codes[v] == 0) continue;
        cells_[static_cast<std::size_t>(z + dilation) * nxy +
               static_cast<std::size_t>(y + dilation) * nx +
               static_cast<std::size_t>(x + dilation)] = 1;
      }
    }
  }
  const std::array<std::size_t, 3> stride{1, nx, nxy};
  const int n_bins = map.directions().size();
  if (axis_tolerance >= 0.0 && n_bins > 0) {
    const double limit = axis_tolerance + coveringRadius(map.directions());
    cos_limit_ = limit >= std::numbers::pi ? -1.0 : std::cos(limit);
    bins_ = map.directions().directions();
    words_ = (static_cast<std::size_t>(n_bins) + 63) / 64;
    masks_.assign(cells_.size() * words_, 0);
    const auto& dir_codes = map.directionCodes();
    std::size_t rank = 0;
    for (int z = 0; z < grid.dims.z(); ++z) {
      for (int y = 0; y < grid.dims.y(); ++y) {
        for (int x = 0; x < grid.dims.x(); ++x) {
          const std::size_t v =
              (static_cast<std::size_t>(z) * grid.dims.y() + y) * grid.dims.x() + x;
          if (codes[v] == 0) continue;
          const std::size_t cell = static_cast<std::size_t>(z + dilation) * nxy +
                                   static_cast<std::size_t>(y + dilation) * nx +
                                   static_cast<std::size_t>(x + dilation);
          const std::uint8_t* dc = &dir_codes[rank++ * static_cast<std::size_t>(n_bins)];
          for (int b = 0; b < n_bins; ++b) {
            if (dc[b] != 0)
              masks_[cell * words_ + static_cast<std::size_t>(b / 64)] |= 1ULL << (b % 64);
          }
        }
      }
    }
  }
  for (int axis = 0; axis < 3 && dilation > 0; ++axis) {
    std::vector<std::uint8_t> out(cells_.size(), 0);
    std::vector<std::uint64_t> out_masks(masks_.size(), 0);
    const int n_axis = dims_[axis];
    for (std::size_t v = 0; v < cells_.size(); ++v) {
      if (cells_[v] == 0) continue;
      const int coord = static_cast<int>((v / stride[static_cast<std::size_t>(axis)]) %
                                         static_cast<std::size_t>(n_axis));
      const int lo = std::max(0, coord - dilation);
      const int hi = std::min(n_axis - 1, coord + dilation);
      const std::size_t base =
          v - static_cast<std::size_t>(coord) * stride[static_cast<std::size_t>(axis)];
      for (int c = lo; c <= hi; ++c) {
        const std::size_t u =
            base + static_cast<std::size_t>(c) * stride[static_cast<std::size_t>(axis)];
        out[u] = 1;
        for (std::size_t w = 0; w < words_; ++w)
          out_masks[u * words_ + w] |= masks_[v * words_ + w];
      }
    }
    cells_ = std::move(out);
    masks_ = std::move(out_masks);
  }
  for (int corner = 0; corner < 8; ++corner) {
    Eigen::Vector3d c;
    for (int a = 0; a < 3; ++a) {
      c[a] = resolution_ * (min_key_[a] + ((corner >> a & 1) != 0 ? dims_[a] : 0));
    }
    radius_ = std::max(radius_, c.norm());
  }
}

bool ReachBound::mayReach(const Eigen::Vector3d& p_B) const {
  const std::size_t v = cellIndex(p_B);
  return v != kNoCell && cells_[v] != 0;
}

bool ReachBound::mayReach(const Eigen::Vector3d& p_B, const Eigen::Vector3d& direction_B) const {
  const std::size_t v = cellIndex(p_B);
  if (v == kNoCell || cells_[v] == 0) return false;
  if (words_ == 0) return true;
  for (std::size_t w = 0; w < words_; ++w) {
    for (std::uint64_t m = masks_[v * words_ + w]; m != 0; m &= m - 1) {
      const std::size_t b = w * 64 + static_cast<std::size_t>(std::countr_zero(m));
      if (bins_[b].dot(direction_B) >= cos_limit_) return true;
    }
  }
  return false;
}

std::size_t ReachBound::cellIndex(const Eigen::Vector3d& p_B) const {
  if (cells_.empty()) return kNoCell;
  const double inv = inv_resolution_;
  const double fx = std::floor(p_B.x() * inv) - min_key_.x();
  const double fy = std::floor(p_B.y() * inv) - min_key_.y();
  const double fz = std::floor(p_B.z() * inv) - min_key_.z();
  if (!(fx >= 0.0 && fx < dims_.x() && fy >= 0.0 && fy < dims_.y() && fz >= 0.0 &&
        fz < dims_.z())) {
    return kNoCell;
  }
  return (static_cast<std::size_t>(fz) * static_cast<std::size_t>(dims_.y()) +
          static_cast<std::size_t>(fy)) *
             static_cast<std::size_t>(dims_.x()) +
         static_cast<std::size_t>(fx);
}

struct VerifiedRelation::Pool {
  struct Scratch {
    Scratch(const constraints::StateValidator& v, const robot::IkSettings& ik)
        : validator_data(v),
          robot_data(v.robot()),
          focus_data(v.robot()),
          solver(v.robot(), ik),
          single(v.robot(), attempts(ik, 1)),
          slack(v.robot(), attempts(ik, kExhaustiveSlackAttempts)) {}
    static robot::IkSettings attempts(robot::IkSettings ik, int n) {
      ik.max_attempts = n;
      return ik;
    }
    constraints::ValidatorData validator_data;
    robot::RobotData robot_data;
    robot::RobotData focus_data;
    robot::IkSolver solver;  // the transport attempt, then random restarts
    robot::IkSolver single;  // one attempt from a given start (a witness)
    robot::IkSolver slack;   // the exhaustive effort's attempts per slack target
  };
  tbb::enumerable_thread_specific<Scratch> scratch;
  Pool(const constraints::StateValidator& v, const robot::IkSettings& ik)
      : scratch([&v, ik] { return Scratch(v, ik); }) {}
};

// Random configurations with their tool origin and axis in the base frame: they do not depend on
// the pose, so one library serves every pose as IK seeds (the nearest tool origins with an axis
// near the wanted one). Hashed into cubic cells of the search radius.
struct VerifiedRelation::Library {
  struct Entry {
    Eigen::VectorXd q;
    Eigen::Vector3d p_B;
    Eigen::Vector3d axis_B;
  };
  std::vector<Entry> entries;
  const Eigen::VectorXd& q(int i) const { return entries[static_cast<std::size_t>(i)].q; }
  double cell = 0.1;
  std::vector<std::pair<std::int64_t, int>> index;  // (cell key, entry), sorted
  static std::int64_t key(const Eigen::Vector3i& c) {
    return ((static_cast<std::int64_t>(c.x()) + (1 << 20)) << 42) |
           ((static_cast<std::int64_t>(c.y()) + (1 << 20)) << 21) |
           (static_cast<std::int64_t>(c.z()) + (1 << 20));
  }
  Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const {
    return (p / cell).array().floor().cast<int>();
  }
  // Up to @p k entries with tool origin within cell of @p p_B and axis within @p max_angle of
  // @p d_B, best first by distance + angle * cell (ties: lower entry).
  std::vector<int> nearest(const Eigen::Vector3d& p_B, const Eigen::Vector3d& d_B, double max_angle,
                           std::size_t k) const {
    std::vector<std::pair<double, int>> best;
    const double cos_max = std::cos(max_angle);
    const Eigen::Vector3i c0 = cellOf(p_B);
    for (int dz = -1; dz <= 1; ++dz) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const std::int64_t kk = key(c0 + Eigen::Vector3i(dx, dy, dz));
          auto it = std::lower_bound(index.begin(), index.end(), std::make_pair(kk, -1));
          for (; it != index.end() && it->first == kk; ++it) {
            const Entry& e = entries[static_cast<std::size_t>(it->second)];
            const double d = (e.p_B - p_B).norm();
            if (d >= cell) continue;
            const double c = e.axis_B.dot(d_B);
            if (c < cos_max) continue;
            best.emplace_back(d + cell * std::acos(std::clamp(c, -1.0, 1.0)), it->second);
          }
        }
      }
    }
    const std::size_t m = std::min(k, best.size());
    std::partial_sort(best.begin(), best.begin() + static_cast<std::ptrdiff_t>(m), best.end());
    std::vector<int> out;
    for (std::size_t i = 0; i < m; ++i) out.push_back(best[i].second);
    return out;
  }
};

// A valid configuration found for some point of a pose, with its tool focus (world frame).
struct VerifiedRelation::Witness {
  Eigen::VectorXd q;
  Eigen::Vector3d focus_W;
};

// One pair check of a batch: its plan (witness seeds, attempts) and its outcome.
struct VerifiedRelation::Check {
  int t = -1;                  // the point
  std::vector<int> seeds;      // indices of earlier witnesses to start IK from, nearest first
  std::vector<int> library;    // then library entries to start IK from, best first
  int attempts = 0;            // then: the transport attempt and random restarts
  bool slack_ring = false;     // then (exhaustive effort): the slack ring
  bool covers = false;         // the last found configuration covers the point itself
  std::vector<Witness> found;  // every valid configuration, in the order found
};

namespace {
VerifySettings effective(VerifySettings s) {
  if (s.effort == VerifyEffort::kExhaustive) {
    s.ik.max_attempts = std::max(s.ik.max_attempts, kExhaustiveIkAttempts);
    s.ik.stall_window = 0;
    s.oriented_bound = false;  // the reference checks every pair the position bound allows
    s.library_size = 0;        // random restarts, as before the library
    s.slack_disc = false;      // the reference aims at the points and its ring
  }
  return s;
}
}  // namespace

VerifiedRelation::VerifiedRelation(std::shared_ptr<const constraints::StateValidator> validator,
                                   const coverage::TargetPoints& targets,
                                   const std::vector<Eigen::Isometry3d>& G,
                                   const reachability::ReachabilityMap& map,
                                   const coverage::TaskSettings& task,
                                   const VerifySettings& settings, std::uint64_t seed)
    : validator_(std::move(validator)),
      T_(targets),
      G_(G),
      task_(task),
      settings_(effective(settings)),
      seed_(seed),
      bound_(G.size(), Bitset(targets.size())),
      checked_(G.size(), Bitset(targets.size())),
      coverable_(G.size(), Bitset(targets.size())),
      solutions_(G.size()),
      pool_(std::make_unique<Pool>(*validator_, settings_.ik)) {
  Stopwatch sw;
  auto reach_ptr = std::make_unique<ReachBound>(
      map, settings_.reach_dilation, settings_.oriented_bound ? task_.normal_tolerance : -1.0);
  const ReachBound& reach = *reach_ptr;
  // Only points within the bound's radius (plus the standoff) of a pose can pass it.
  const double radius = reach.radius() + task_.standoff + 1e-9;
  tbb::enumerable_thread_specific<std::vector<int>> near;
  tbb::parallel_for(std::size_t{0}, G.size(), [&](std::size_t g) {
    const Eigen::Isometry3d X_BW = G[g].inverse();
    std::vector<int>& ids = near.local();
    T_.index.radiusSearch(G[g].translation(), radius, ids);
    for (int id : ids) {
      const auto t = static_cast<std::size_t>(id);
      const Eigen::Vector3d p_B = X_BW * (T_.p_W[t] + task_.standoff * T_.n_W[t]);
      if (reach.mayReach(p_B, X_BW.linear() * -T_.n_W[t])) bound_[g].set(t);
    }
  });
  for (const auto& b : bound_) stats_.bound_pairs += b.count();
  // The exhaustive effort's bound is position only: its slack ring skips targets outside it.
  if (settings_.effort == VerifyEffort::kExhaustive) position_bound_ = std::move(reach_ptr);
  if (settings_.library_size > 0) {
    library_ = std::make_unique<Library>();
    const auto& model = validator_->robot();
    library_->cell = std::max(1e-3, settings_.library_radius);
    library_->entries.resize(settings_.library_size);
    const std::size_t n_lib = settings_.library_size;
    tbb::enumerable_thread_specific<robot::RobotData> lib_data(
        [&model] { return robot::RobotData(model); });
    tbb::parallel_for(std::size_t{0}, n_lib, [&](std::size_t i) {
      Rng rng(deriveSeed(seed_, {kLibraryStream, static_cast<std::uint64_t>(i)}));
      auto& e = library_->entries[i];
      robot::randomConfiguration(model, rng, e.q);
      auto& d = lib_data.local();
      robot::toolForwardKinematics(model, d, e.q);
      e.p_B = d.X_BT.translation();
      e.axis_B = d.X_BT.linear() * model.tool().axis_T;
    });
    library_->index.reserve(n_lib);
    for (std::size_t i = 0; i < n_lib; ++i) {
      library_->index.emplace_back(Library::key(library_->cellOf(library_->entries[i].p_B)),
                                   static_cast<int>(i));
    }
    std::sort(library_->index.begin(), library_->index.end());
  }
  stats_.bound_seconds = sw.seconds();
}

VerifiedRelation::~VerifiedRelation() = default;

void VerifiedRelation::runCheck(std::size_t g, int t, const std::vector<Witness>& witnesses,
                                Check& check) const {
  auto& s = pool_->scratch.local();
  const auto& model = validator_->robot();
  const Eigen::Isometry3d& X_WB = G_[g];
  const Eigen::Isometry3d X_BW = X_WB.inverse();
  const Eigen::Vector3d& p = T_.p_W[static_cast<std::size_t>(t)];
  const Eigen::Vector3d& n = T_.n_W[static_cast<std::size_t>(t)];
  robot::IkTarget target;
  target.kind = robot::IkTaskKind::kPositionAxis;
  target.p_BT = X_BW * (p + task_.standoff * n);
  target.direction_B = X_BW.linear() * (-n);
  target.axis_tolerance = task_.normal_tolerance;
  Rng rng(deriveSeed(
      seed_, {kVerifyStream, static_cast<std::uint64_t>(g), static_cast<std::uint64_t>(t)}));
  // Every valid configuration is kept as a witness; IK goes on until one covers t itself.
  const auto accept = [&](const Eigen::VectorXd& q) {
    if (!validator_->isValid(s.validator_data, q, X_WB)) return false;
    robot::toolForwardKinematics(model, s.focus_data, q);
    check.found.push_back({q, coverage::toolFocus(model, s.focus_data, X_WB, task_.standoff)});
    return (check.found.back().focus_W - p).norm() < task_.coverage_radius;
  };
  const auto solve = [&](robot::IkSolver& solver, const Eigen::VectorXd& q0) {
    return solver.solve(s.robot_data, target, q0, rng, accept).ok();
  };
  // One attempt from each seed draws nothing from rng, so the attempts after them are those of
  // an unseeded check.
  const auto from = [&](const Eigen::VectorXd& q0) { return solve(s.single, q0); };
  // Slack disc: a point no witness covers is tried from its witness seeds at the disc of
  // coverage_radius around it in its normal's plane (a tool origin anywhere on it puts the focus
  // near enough when the axis tilts inwards), so a seed stops at the first reachable part of it.
  const bool disc = settings_.slack_disc && check.attempts > 0;
  const auto aimAtDisc = [&] {
    target.p_BT = X_BW * (p + task_.standoff * n);
    target.disc_radius = task_.coverage_radius;
    target.disc_normal_B = X_BW.linear() * n;
  };
  if (disc) aimAtDisc();
  for (int w : check.seeds) {
    if (from(witnesses[static_cast<std::size_t>(w)].q)) {
      check.covers = true;
      return;
    }
  }
  target.disc_radius = 0.0;
  if (check.attempts <= 0) return;
  if (library_) {
    // The transport attempt, then the library configurations nearest the target but the last.
    const robot::IkResult first =
        s.single.solve(s.robot_data, target, model.transport(), rng, accept);
    check.covers = first.ok();
    if (check.covers) return;
    check.library = librarySeeds(g, t);
    const std::size_t n_lib = check.library.size();
    // Quick reject: with no library seed the slack attempt would start from the transport
    // configuration again, which does not help once the first descent stalled farther than
    // coverage_radius from the target.
    if (settings_.quick_reject && n_lib == 0 && first.status == robot::IkStatus::kNoConvergence &&
        first.position_error > task_.coverage_radius) {
      return;
    }
    const double slack = settings_.slack_fraction;
    for (std::size_t k = 0; !check.covers && (slack > 0.0 ? k + 1 : k) < n_lib; ++k) {
      check.covers = from(library_->q(check.library[k]));
    }
    if (check.covers || slack <= 0.0) return;
    // Coverage-radius slack: the focus only has to come within coverage_radius of the point, so
    // the last attempt aims at a point slack_fraction * coverage_radius from it towards the base
    // (in the plane of the point's normal), or at the slack disc, from the last library seed or
    // else the transport.
    if (disc) {
      aimAtDisc();
    } else {
      Eigen::Vector3d towards = X_WB.translation() - p;
      towards -= towards.dot(n) * n;
      if (towards.norm() < 1e-9) return;
      target.p_BT =
          X_BW * (p + slack * task_.coverage_radius * towards.normalized() + task_.standoff * n);
    }
    check.covers = from(n_lib == 0 ? model.transport() : library_->q(check.library.back()));
    return;
  }
  robot::IkSolver& solver = check.attempts == 1 ? s.single : s.solver;
  check.covers = solve(solver, model.transport());
  if (check.covers || !check.slack_ring) return;
  // The exhaustive effort's slack ring: a focus within coverage_radius of the point covers it,
  // so IK also aims at kExhaustiveSlackDirections points kSlackFraction * coverage_radius from it
  // in the plane of its normal, the first towards the base (the default's slack target), skipping
  // those whose tool origin the position bound excludes (no IK could reach them).
  Eigen::Vector3d u = X_WB.translation() - p;
  u -= u.dot(n) * n;
  if (u.norm() < 1e-9) u = n.unitOrthogonal();
  u.normalize();
  const Eigen::Vector3d v = n.cross(u);
  for (int k = 0; k < kExhaustiveSlackDirections && !check.covers; ++k) {
    const double a = 2.0 * std::numbers::pi * k / kExhaustiveSlackDirections;
    const Eigen::Vector3d dir = std::cos(a) * u + std::sin(a) * v;
    target.p_BT = X_BW * (p + kSlackFraction * task_.coverage_radius * dir + task_.standoff * n);
    if (!position_bound_->mayReach(target.p_BT)) continue;
    check.covers = solve(s.slack, model.transport());
  }
}

// With the library: up to max_attempts - 1 library seeds after the transport attempt.
std::vector<int> VerifiedRelation::librarySeeds(std::size_t g, int t) const {
  const Eigen::Isometry3d X_BW = G_[g].inverse();
  const auto tu = static_cast<std::size_t>(t);
  const Eigen::Vector3d p_B = X_BW * (T_.p_W[tu] + task_.standoff * T_.n_W[tu]);
  const Eigen::Vector3d d_B = X_BW.linear() * -T_.n_W[tu];
  return library_->nearest(
      p_B, d_B, task_.normal_tolerance + kLibraryAngleMargin,
      std::min(settings_.library_seeds,
               static_cast<std::size_t>(std::max(0, settings_.ik.max_attempts - 1))));
}

bool VerifiedRelation::checkPair(std::size_t g, int t, Eigen::VectorXd* q_out) const {
  Check check;
  check.attempts = settings_.ik.max_attempts;
  runCheck(g, t, {}, check);
  if (!check.covers) return false;
  if (q_out != nullptr) *q_out = check.found.back().q;
  return true;
}

void VerifiedRelation::markCovered(std::size_t g, const Witness& w,
                                   std::vector<std::pair<int, Eigen::VectorXd>>& found) {
  T_.index.radiusSearch(w.focus_W, task_.coverage_radius, hits_);
  std::sort(hits_.begin(), hits_.end());
  for (int h : hits_) {
    const auto hu = static_cast<std::size_t>(h);
    if (!bound_[g].test(hu) || coverable_[g].test(hu)) continue;
    coverable_[g].set(hu);
    checked_[g].set(hu);
    found.emplace_back(h, w.q);
  }
}

namespace {
// Indices of the (at most) @p k witnesses whose focus is nearest to @p p within @p radius,
// nearest first (ties: the earlier witness).
template <class Witnesses>
std::vector<int> nearestWitnesses(const Witnesses& w, const Eigen::Vector3d& p, double radius,
                                  std::size_t k) {
  std::vector<std::pair<double, int>> best;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const double d = (w[i].focus_W - p).squaredNorm();
    if (!(d < radius * radius)) continue;
    best.emplace_back(d, static_cast<int>(i));
  }
  const std::size_t m = std::min(k, best.size());
  std::partial_sort(best.begin(), best.begin() + static_cast<std::ptrdiff_t>(m), best.end());
  std::vector<int> out;
  for (std::size_t i = 0; i < m; ++i) out.push_back(best[i].second);
  return out;
}
}  // namespace

void VerifiedRelation::checkPoints(std::size_t g, const std::vector<int>& todo) {
  if (todo.empty()) return;
  if (settings_.should_stop && settings_.should_stop()) return;
  Stopwatch sw;
  if (checked_[g].none()) ++stats_.poses_touched;
  const bool exhaustive = settings_.effort == VerifyEffort::kExhaustive;
  const double delta = task_.coverage_radius;
  // Batches of points delta, then delta/2 apart, then the rest. Only witnesses of earlier
  // batches seed IK, so the result does not depend on the thread count.
  const double spacings[] = {delta, 0.5 * delta, 0.0};
  std::vector<Witness> witnesses;
  std::vector<std::pair<int, Eigen::VectorXd>> found;
  std::vector<int> rest = todo;
  for (const double spacing : spacings) {
    std::vector<int> batch;
    std::vector<int> later;
    for (int t : rest) {
      const Eigen::Vector3d& p = T_.p_W[static_cast<std::size_t>(t)];
      const bool near = spacing > 0.0 && std::any_of(batch.begin(), batch.end(), [&](int f) {
                          return (T_.p_W[static_cast<std::size_t>(f)] - p).norm() < spacing;
                        });
      (near ? later : batch).push_back(t);
    }
    rest = std::move(later);
    // A covered point is only tried from its nearest witnesses (cheap: they are close), which
    // moves witnesses outwards to where a point's own IK from far away may fail.
    std::vector<Check> checks;
    for (int t : batch) {
      Check c;
      c.t = t;
      const bool covered = coverable_[g].test(static_cast<std::size_t>(t));
      // Quick reject: an uncovered point is tried from its nearest witness only (a second one
      // hardly ever succeeds where the first failed).
      const std::size_t n_seeds = !exhaustive && settings_.quick_reject && !covered ? 1 : kMaxSeeds;
      c.seeds =
          nearestWitnesses(witnesses, T_.p_W[static_cast<std::size_t>(t)], 2.0 * delta, n_seeds);
      c.attempts = settings_.ik.max_attempts;
      if (!exhaustive && covered) c.attempts = 0;
      c.slack_ring = exhaustive && !covered;
      // Failed-neighbour shortcut: after the first batch every point lies within delta of a
      // checked one; with no witness within 2 delta those all failed, so one attempt will do.
      if (!exhaustive && !covered && c.seeds.empty() && spacing < delta) c.attempts = 1;
      if (!c.seeds.empty() || c.attempts > 0) checks.push_back(std::move(c));
    }
    tbb::parallel_for(std::size_t{0}, checks.size(),
                      [&](std::size_t k) { runCheck(g, checks[k].t, witnesses, checks[k]); });
    stats_.pairs_checked += checks.size();
    for (auto& check : checks) {
      checked_[g].set(static_cast<std::size_t>(check.t));
      for (auto& w : check.found) {
        markCovered(g, w, found);
        witnesses.push_back(std::move(w));
      }
    }
  }
  for (int t : todo) checked_[g].set(static_cast<std::size_t>(t));
  stats_.pairs_coverable += found.size();
  auto& sols = solutions_[g];
  for (auto& f : found) sols.push_back(std::move(f));
  std::sort(sols.begin(), sols.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  stats_.verify_seconds += sw.seconds();
}

const Bitset& VerifiedRelation::verify(std::size_t g) {
  if (checked_[g].none()) checkPoints(g, bound_[g].ids());
  return coverable_[g];
}

void VerifiedRelation::verifyEverything() {
  for (std::size_t g = 0; g < G_.size(); ++g) {
    if (settings_.should_stop && settings_.should_stop()) return;
    verify(g);
  }
}

const Eigen::VectorXd* VerifiedRelation::solution(std::size_t g, int t) const {
  const auto& sols = solutions_[g];
  const auto it = std::lower_bound(sols.begin(), sols.end(), t,
                                   [](const auto& a, int id) { return a.first < id; });
  return it != sols.end() && it->first == t ? &it->second : nullptr;
}

}  // namespace placecover::placement
