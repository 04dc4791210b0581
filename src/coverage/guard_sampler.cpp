#include "placecover/coverage/guard_sampler.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "placecover/core/rng.hpp"
#include "placecover/robot/joint_space.hpp"
#include "placecover/robot/kinematics.hpp"

namespace placecover::coverage {

namespace {
constexpr std::uint64_t kPickStream = 0x9001;
constexpr std::uint64_t kCandidateStream = 0x9002;

struct Scratch {
  explicit Scratch(const constraints::StateValidator& v, const robot::IkSettings& ik_settings)
      : validator_data(v), robot_data(v.robot()), ik(v.robot(), ik_settings) {}
  constraints::ValidatorData validator_data;
  robot::RobotData robot_data;
  robot::IkSolver ik;
  std::vector<int> hits;
};

struct Candidate {
  Guard guard;
  int new_points = 0;
};
}  // namespace

Eigen::Vector3d toolFocus(const robot::RobotModel& model, const robot::RobotData& data,
                          const Eigen::Isometry3d& X_WB, double standoff) {
  const Eigen::Vector3d axis_B = data.X_BT.linear() * model.tool().axis_T;
  return X_WB * (data.X_BT.translation() + standoff * axis_B);
}

namespace {
// The guard at @p q with the requested points (state != 0) within delta of its tool focus.
Candidate makeCandidate(const PlacementContext& ctx, Scratch& s, const Eigen::VectorXd& q,
                        const std::vector<std::uint8_t>& state) {
  const auto& model = ctx.validator->robot();
  robot::toolForwardKinematics(model, s.robot_data, q);
  Candidate cand;
  cand.guard.q = q;
  cand.guard.p_W = toolFocus(model, s.robot_data, ctx.X_WB, ctx.task.standoff);
  ctx.targets->index.radiusSearch(cand.guard.p_W, ctx.task.coverage_radius, s.hits);
  for (int h : s.hits) {
    const std::uint8_t st = state[static_cast<std::size_t>(h)];
    if (st == 0) continue;
    cand.guard.covered.push_back(h);
    cand.new_points += st == 1 ? 1 : 0;
  }
  return cand;
}
// The configuration of @p g nearest the seed(s) it can reach (RandomGuardSettings::align_distance):
// a guard from another IK branch than its neighbours makes the tour's edges to it long searches.
void alignBranches(const PlacementContext& ctx, const RandomGuardSettings& settings, Scratch& s,
                   const std::vector<std::uint8_t>& state, std::vector<Guard>& guards) {
  const auto& validator = *ctx.validator;
  const auto& model = validator.robot();
  const robot::JointSpace space(model, settings.ik.wrap_continuous);
  robot::IkSettings ik_settings = settings.ik;
  ik_settings.max_attempts = 1;  // from the seed only: no random restart
  robot::IkSolver ik(model, ik_settings);
  Rng unused(0);
  const auto accept = [&](const Eigen::VectorXd& q) {
    return validator.isValid(s.validator_data, q, ctx.X_WB);
  };
  const double far = settings.align_distance;
  for (std::size_t k = 0; k < guards.size(); ++k) {
    Guard& g = guards[k];
    std::vector<std::pair<double, std::size_t>> near;  // other guards by focus distance
    for (std::size_t j = 0; j < guards.size(); ++j) {
      if (j != k) near.emplace_back((guards[j].p_W - g.p_W).squaredNorm(), j);
    }
    const auto n_near = std::min(near.size(), static_cast<std::size_t>(settings.align_neighbours));
    std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(n_near), near.end());
    std::vector<const Eigen::VectorXd*> seeds{&model.transport()};
    for (std::size_t m = 0; m < n_near; ++m) seeds.push_back(&guards[near[m].second].q);
    const bool is_far = std::all_of(seeds.begin(), seeds.end(), [&](const Eigen::VectorXd* q) {
      return space.distance(*q, g.q) > far;
    });
    if (!is_far) continue;
    robot::toolForwardKinematics(model, s.robot_data, g.q);
    robot::IkTarget target;
    target.kind = robot::IkTaskKind::kPositionAxis;
    target.p_BT = s.robot_data.X_BT.translation();
    target.direction_B = s.robot_data.X_BT.linear() * model.tool().axis_T;
    target.axis_tolerance = 0.0;
    for (const Eigen::VectorXd* seed : seeds) {
      const robot::IkResult res = ik.solve(s.robot_data, target, *seed, unused, accept);
      if (!res.ok() || !(space.distance(*seed, res.q) < space.distance(*seed, g.q))) continue;
      Candidate cand = makeCandidate(ctx, s, res.q, state);
      if (!std::includes(cand.guard.covered.begin(), cand.guard.covered.end(), g.covered.begin(),
                         g.covered.end())) {
        continue;
      }
      g = std::move(cand.guard);
      break;
    }
  }
}
}  // namespace

std::vector<Guard> RandomGuardSampler::select(const PlacementContext& ctx,
                                              const std::vector<int>& targets) const {
  const auto& validator = *ctx.validator;
  const auto& model = validator.robot();
  const TargetPoints& T = *ctx.targets;
  const double delta = ctx.task.coverage_radius;
  const Eigen::Isometry3d X_BW = ctx.X_WB.inverse();
  // 0 = not requested, 1 = requested and uncovered, 2 = requested and covered
  std::vector<std::uint8_t> state(T.size(), 0);
  for (int t : targets) state[static_cast<std::size_t>(t)] = 1;
  std::vector<int> uncovered = targets;
  tbb::enumerable_thread_specific<Scratch> scratch(
      [&] { return Scratch(validator, settings_.ik); });
  std::vector<Guard> guards;
  int failures = 0;
  const auto n_guards = static_cast<std::size_t>(std::max(1, settings_.n_guards));
  for (std::uint64_t it = 0; !uncovered.empty() && failures < settings_.f_max; ++it) {
    Rng pick(deriveSeed(ctx.seed, {ctx.stream, kPickStream, it}));
    const int x = uncovered[pick.below(uncovered.size())];
    const Eigen::Vector3d& p = T.p_W[static_cast<std::size_t>(x)];
    const Eigen::Vector3d& n = T.n_W[static_cast<std::size_t>(x)];
    std::vector<std::optional<Candidate>> candidates(n_guards);
    tbb::parallel_for(std::size_t{0}, n_guards, [&](std::size_t c) {
      Scratch& s = scratch.local();
      Rng rng(deriveSeed(ctx.seed, {ctx.stream, kCandidateStream, it, c}));
      const Eigen::Vector3d t1 = n.unitOrthogonal();
      const Eigen::Vector3d t2 = n.cross(t1);
      const double r = delta * settings_.sample_radius_fraction * std::sqrt(rng.uniform());
      const double phi = 2.0 * std::numbers::pi * rng.uniform();
      const Eigen::Vector3d p_sample = p + r * (std::cos(phi) * t1 + std::sin(phi) * t2);
      robot::IkTarget target;
      target.kind = robot::IkTaskKind::kPositionAxis;
      target.p_BT = X_BW * (p_sample + ctx.task.standoff * n);
      target.direction_B = X_BW.linear() * (-n);
      target.axis_tolerance = ctx.task.normal_tolerance;
      const auto accept = [&](const Eigen::VectorXd& q) {
        return validator.isValid(s.validator_data, q, ctx.X_WB);
      };
      const robot::IkResult res = s.ik.solve(s.robot_data, target, model.transport(), rng, accept);
      if (!res.ok()) return;
      candidates[c] = makeCandidate(ctx, s, res.q, state);
    });
    if (ctx.known_solution) {
      if (const Eigen::VectorXd* q = ctx.known_solution(x)) {
        candidates.emplace_back(makeCandidate(ctx, scratch.local(), *q, state));
      }
    }
    std::optional<Candidate> best;
    for (auto& c : candidates) {
      if (c && c->new_points > 0 && (!best || c->new_points > best->new_points)) {
        best = std::move(c);
      }
    }
    if (!best) {
      ++failures;
      continue;
    }
    failures = 0;
    for (int h : best->guard.covered) state[static_cast<std::size_t>(h)] = 2;
    std::erase_if(uncovered, [&](int t) { return state[static_cast<std::size_t>(t)] == 2; });
    guards.push_back(std::move(best->guard));
  }
  if (settings_.align_distance > 0.0) {
    alignBranches(ctx, settings_, scratch.local(), state, guards);
  }
  return guards;
}

}  // namespace placecover::coverage
