#include "placecover/placement/verified_relation.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "placecover/core/error.hpp"
#include "placecover/core/rng.hpp"
#include "placecover/core/timer.hpp"

namespace placecover::placement {

namespace {
constexpr std::uint64_t kVerifyStream = 0x7e41f;
}  // namespace

ReachBound::ReachBound(const reachability::ReachabilityMap& map, int dilation) {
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
  for (int axis = 0; axis < 3 && dilation > 0; ++axis) {
    std::vector<std::uint8_t> out(cells_.size(), 0);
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
        out[base + static_cast<std::size_t>(c) * stride[static_cast<std::size_t>(axis)]] = 1;
      }
    }
    cells_ = std::move(out);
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
  if (cells_.empty()) return false;
  const double inv = inv_resolution_;
  const double fx = std::floor(p_B.x() * inv) - min_key_.x();
  const double fy = std::floor(p_B.y() * inv) - min_key_.y();
  const double fz = std::floor(p_B.z() * inv) - min_key_.z();
  if (!(fx >= 0.0 && fx < dims_.x() && fy >= 0.0 && fy < dims_.y() && fz >= 0.0 &&
        fz < dims_.z())) {
    return false;
  }
  const std::size_t v = (static_cast<std::size_t>(fz) * static_cast<std::size_t>(dims_.y()) +
                         static_cast<std::size_t>(fy)) *
                            static_cast<std::size_t>(dims_.x()) +
                        static_cast<std::size_t>(fx);
  return cells_[v] != 0;
}

struct VerifiedRelation::Pool {
  struct Scratch {
    Scratch(const constraints::StateValidator& v, const robot::IkSettings& ik)
        : validator_data(v), robot_data(v.robot()), solver(v.robot(), ik) {}
    constraints::ValidatorData validator_data;
    robot::RobotData robot_data;
    robot::IkSolver solver;
  };
  tbb::enumerable_thread_specific<Scratch> scratch;
  Pool(const constraints::StateValidator& v, const robot::IkSettings& ik)
      : scratch([&v, ik] { return Scratch(v, ik); }) {}
};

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
      settings_(settings),
      seed_(seed),
      bound_(G.size(), Bitset(targets.size())),
      checked_(G.size(), Bitset(targets.size())),
      coverable_(G.size(), Bitset(targets.size())),
      solutions_(G.size()),
      pool_(std::make_unique<Pool>(*validator_, settings.ik)) {
  Stopwatch sw;
  const ReachBound reach(map, settings.reach_dilation);
  // Only points within the bound's radius (plus the standoff) of a pose can pass it.
  const double radius = reach.radius() + task_.standoff + 1e-9;
  tbb::enumerable_thread_specific<std::vector<int>> near;
  tbb::parallel_for(std::size_t{0}, G.size(), [&](std::size_t g) {
    const Eigen::Isometry3d X_BW = G[g].inverse();
    std::vector<int>& ids = near.local();
    T_.index.radiusSearch(G[g].translation(), radius, ids);
    for (int id : ids) {
      const auto t = static_cast<std::size_t>(id);
      if (reach.mayReach(X_BW * (T_.p_W[t] + task_.standoff * T_.n_W[t]))) bound_[g].set(t);
    }
  });
  for (const auto& b : bound_) stats_.bound_pairs += b.count();
  stats_.bound_seconds = sw.seconds();
}

VerifiedRelation::~VerifiedRelation() = default;

bool VerifiedRelation::checkPair(std::size_t g, int t, Eigen::VectorXd* q_out) const {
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
  const auto accept = [&](const Eigen::VectorXd& q) {
    return validator_->isValid(s.validator_data, q, X_WB);
  };
  const robot::IkResult res = s.solver.solve(s.robot_data, target, model.transport(), rng, accept);
  if (!res.ok()) return false;
  robot::toolForwardKinematics(model, s.robot_data, res.q);
  const Eigen::Vector3d focus = coverage::toolFocus(model, s.robot_data, X_WB, task_.standoff);
  if (!((focus - p).norm() < task_.coverage_radius)) return false;
  if (q_out != nullptr) *q_out = res.q;
  return true;
}

std::vector<char> VerifiedRelation::checkBatch(std::size_t g, const std::vector<int>& ids,
                                               std::vector<Eigen::VectorXd>& q) const {
  q.assign(ids.size(), Eigen::VectorXd());
  std::vector<char> ok(ids.size(), 0);
  tbb::parallel_for(std::size_t{0}, ids.size(),
                    [&](std::size_t k) { ok[k] = checkPair(g, ids[k], &q[k]) ? 1 : 0; });
  return ok;
}

void VerifiedRelation::markCovered(std::size_t g, const Eigen::VectorXd& q,
                                   std::vector<std::pair<int, Eigen::VectorXd>>& found) {
  auto& s = pool_->scratch.local();
  const auto& model = validator_->robot();
  robot::toolForwardKinematics(model, s.robot_data, q);
  const Eigen::Vector3d focus = coverage::toolFocus(model, s.robot_data, G_[g], task_.standoff);
  T_.index.radiusSearch(focus, task_.coverage_radius, hits_);
  std::sort(hits_.begin(), hits_.end());
  for (int h : hits_) {
    const auto hu = static_cast<std::size_t>(h);
    if (!bound_[g].test(hu) || coverable_[g].test(hu)) continue;
    coverable_[g].set(hu);
    checked_[g].set(hu);
    found.emplace_back(h, q);
  }
}

void VerifiedRelation::checkPoints(std::size_t g, const std::vector<int>& todo) {
  if (todo.empty()) return;
  if (settings_.should_stop && settings_.should_stop()) return;
  Stopwatch sw;
  if (checked_[g].none()) ++stats_.poses_touched;
  // Two passes: points at least delta/2 apart first; a configuration covers every point within
  // delta of its tool focus, so the second pass only checks the points still uncovered.
  std::vector<int> first;
  std::vector<int> second;
  const double spacing = 0.5 * task_.coverage_radius;
  for (int t : todo) {
    const Eigen::Vector3d& p = T_.p_W[static_cast<std::size_t>(t)];
    const bool near = std::any_of(first.begin(), first.end(), [&](int f) {
      return (T_.p_W[static_cast<std::size_t>(f)] - p).norm() < spacing;
    });
    (near ? second : first).push_back(t);
  }
  std::vector<std::pair<int, Eigen::VectorXd>> found;
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<int> ids = pass == 0 ? first : std::vector<int>{};
    if (pass == 1) {
      for (int t : second) {
        if (!coverable_[g].test(static_cast<std::size_t>(t))) ids.push_back(t);
      }
    }
    std::vector<Eigen::VectorXd> q;
    const std::vector<char> ok = checkBatch(g, ids, q);
    stats_.pairs_checked += ids.size();
    for (std::size_t k = 0; k < ids.size(); ++k) {
      checked_[g].set(static_cast<std::size_t>(ids[k]));
      if (ok[k]) markCovered(g, q[k], found);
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
