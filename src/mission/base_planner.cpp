#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "mission_internal.hpp"
#include "placecover/collision/footprint.hpp"
#include "placecover/core/error.hpp"
#include "placecover/core/rng.hpp"
#include "placecover/geometry/se3.hpp"
#include "placecover/robot/joint_space.hpp"

namespace placecover::mission {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

constexpr std::uint64_t kBaseSamplerStream = 0xba5e;
constexpr int kTightenPasses = 4;                // corner-tightening rounds after the shortcuts
constexpr std::uint64_t kSearchStream = 0x5ea6;  // the streams of a leg's further searches

Pose2 poseOf(const ob::State* s) {
  const auto* se2 = s->as<ob::SE2StateSpace::StateType>();
  return {se2->getX(), se2->getY(), se2->getYaw()};
}

// OMPL's SO(2) holds yaw in [-pi, pi): +pi is out of its bounds.
void toState(const Pose2& p, ob::State* s) {
  auto* se2 = s->as<ob::SE2StateSpace::StateType>();
  se2->setXY(p.x(), p.y());
  const double yaw = robot::JointSpace::wrapAngle(p.z());
  se2->setYaw(yaw >= M_PI ? yaw - 2.0 * M_PI : yaw);
}

// Uniform (x, y) in the bounds and yaw in [-pi, pi) from a placecover::Rng stream.
class SeededSe2Sampler final : public ob::StateSampler {
 public:
  SeededSe2Sampler(const ob::StateSpace* space, const Eigen::AlignedBox2d& box, std::uint64_t seed,
                   std::uint64_t& counter)
      : ob::StateSampler(space), box_(box), stream_(seed), counter_(counter) {}
  void sampleUniform(ob::State* state) override {
    ++counter_;
    toState({stream_.uniform(box_.min().x(), box_.max().x()),
             stream_.uniform(box_.min().y(), box_.max().y()), stream_.uniform(-M_PI, M_PI)},
            state);
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    ++counter_;
    const Pose2 c = poseOf(near);
    const Pose2 p(
        std::clamp(c.x() + stream_.uniform(-distance, distance), box_.min().x(), box_.max().x()),
        std::clamp(c.y() + stream_.uniform(-distance, distance), box_.min().y(), box_.max().y()),
        robot::JointSpace::wrapAngle(c.z() + stream_.uniform(-distance, distance)));
    toState(p, state);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override {
    sampleUniformNear(state, mean, std_dev);
  }

 private:
  Eigen::AlignedBox2d box_;
  Rng stream_;
  std::uint64_t& counter_;
};

}  // namespace

const char* toString(LegStatus s) {
  switch (s) {
    case LegStatus::kDirect:
      return "direct";
    case LegStatus::kPlanned:
      return "planned";
    case LegStatus::kFailed:
      return "failed";
    case LegStatus::kInvalidEnds:
      return "invalid endpoint";
  }
  return "failed";
}

BaseLeg reversed(const BaseLeg& leg) {
  BaseLeg r = leg;
  std::reverse(r.waypoints.begin(), r.waypoints.end());
  std::reverse(r.path.begin(), r.path.end());
  // Driven backwards in time: the profiles of a symmetric model are symmetric.
  r.path_time_s.clear();
  for (auto t = leg.path_time_s.rbegin(); t != leg.path_time_s.rend(); ++t) {
    r.path_time_s.push_back(leg.time_s - *t);
  }
  if (!r.path_time_s.empty()) {
    r.path_time_s.front() = 0.0;
    r.path_time_s.back() = leg.time_s;
  }
  return r;
}

struct BasePlanner::Impl {
  Impl(std::shared_ptr<const constraints::StateValidator> v, std::shared_ptr<const MotionModel> m,
       BasePlannerSettings s, double z_in);
  ~Impl();
  bool validPose(const Pose2& p);
  bool validMotion(const Pose2& a, const Pose2& b);
  std::vector<Pose2> shorten(std::vector<Pose2> w);
  std::vector<Pose2> search(const Pose2& a, const Pose2& b, std::uint64_t seed_in);

  std::shared_ptr<const constraints::StateValidator> validator;
  std::shared_ptr<const MotionModel> model;
  BasePlannerSettings settings;
  double z = 0.0;
  constraints::ValidatorData data;
  double radius = 0.5;
  /// The transport configuration apart from the environment: -1 not checked yet, 0 invalid (every
  /// pose is), 1 valid (a pose needs only the environment checks).
  int transport = -1;
  /// base.footprint: the prism checked at every pose instead of the robot (null: the robot)
  std::unique_ptr<collision::FootprintModel> footprint;
  std::vector<Pose2> scratch;
  std::shared_ptr<ob::SE2StateSpace> space;
  ob::SpaceInformationPtr si;
  std::shared_ptr<og::RRTConnect> rrt;
  std::uint64_t seed = 0, samplers = 0, samples = 0;
};

namespace {

// The largest horizontal distance of the robot's geometry from the base z axis with the robot
// in its transport configuration (link origins plus the shapes' bounding radii, and the support
// polygon), at least 0.1 m.
double sweepRadius(const constraints::StateValidator& v, constraints::ValidatorData& data) {
  const robot::RobotModel& robot = v.robot();
  v.check(data, robot.transport(), Eigen::Isometry3d::Identity());
  double r = 0.1;
  for (const auto& p : robot.supportPolygon()) r = std::max(r, p.norm());
  const auto& links = robot.links();
  for (std::size_t i = 0; i < links.size() && i < data.robot.X_BL.size(); ++i) {
    for (const auto& s : links[i].collisions) {
      const Eigen::Vector3d c = data.robot.X_BL[i] * s.X_LS.translation();
      double extent = 0.0;
      switch (s.type) {
        case robot::ShapeType::kBox:
          extent = 0.5 * s.size.norm();
          break;
        case robot::ShapeType::kCylinder:
          extent = std::hypot(s.size.x(), 0.5 * s.size.y());
          break;
        case robot::ShapeType::kSphere:
          extent = s.size.x();
          break;
        default:
          extent = 0.3;  // a mesh: its size is not known here
          break;
      }
      r = std::max(r, std::hypot(c.x(), c.y()) + extent);
    }
  }
  return r;
}

class PoseChecker final : public ob::StateValidityChecker {
 public:
  PoseChecker(const ob::SpaceInformationPtr& si, BasePlanner::Impl& impl)
      : ob::StateValidityChecker(si), impl_(impl) {}
  bool isValid(const ob::State* state) const override { return impl_.validPose(poseOf(state)); }

 private:
  BasePlanner::Impl& impl_;
};

class CurveValidator final : public ob::MotionValidator {
 public:
  CurveValidator(const ob::SpaceInformationPtr& si, BasePlanner::Impl& impl)
      : ob::MotionValidator(si), impl_(impl) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    return impl_.validMotion(poseOf(s1), poseOf(s2));
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    const bool ok = checkMotion(s1, s2);
    if (!ok) {
      if (last_valid.first != nullptr) si_->copyState(last_valid.first, s1);
      last_valid.second = 0.0;
    }
    return ok;
  }

 private:
  BasePlanner::Impl& impl_;
};

}  // namespace

BasePlanner::Impl::Impl(std::shared_ptr<const constraints::StateValidator> v,
                        std::shared_ptr<const MotionModel> m, BasePlannerSettings s, double z_in)
    : validator(std::move(v)),
      model(std::move(m)),
      settings(std::move(s)),
      z(z_in),
      data(*validator) {
  if (!model) throw InvalidArgument("BasePlanner: null motion model");
  if (!(settings.check_step > 0.0) || !(settings.path_step > 0.0) || !(settings.time_limit > 0.0) ||
      settings.bounds.isEmpty()) {
    throw InvalidArgument(
        "BasePlanner: expected check_step > 0, path_step > 0, time_limit > 0 and non-empty "
        "bounds");
  }
  const robot::BaseModel& base = model->base();
  if (base.footprint.given()) {
    if (!validator->collisionPtr()) {
      throw InvalidArgument("BasePlanner: a footprint needs a validator with a collision model");
    }
    const robot::BaseFootprint& fp = base.footprint;
    footprint = std::make_unique<collision::FootprintModel>(validator->collisionPtr(), fp.polygon,
                                                            fp.bottom, fp.bottom + fp.height);
    radius = std::max(0.1, footprint->radius());
  } else {
    radius = sweepRadius(*validator, data);
  }
  if (base.motion == robot::BaseMotion::kCar && base.reverse) {
    space = std::make_shared<ob::ReedsSheppStateSpace>(base.turning_radius);
  } else if (base.motion == robot::BaseMotion::kCar) {
    space = std::make_shared<ob::DubinsStateSpace>(base.turning_radius, false);
  } else {
    space = std::make_shared<ob::SE2StateSpace>();
  }
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, settings.bounds.min().x());
  bounds.setLow(1, settings.bounds.min().y());
  bounds.setHigh(0, settings.bounds.max().x());
  bounds.setHigh(1, settings.bounds.max().y());
  space->setBounds(bounds);
  Impl* self = this;
  const Eigen::AlignedBox2d box = settings.bounds;
  space->setStateSamplerAllocator([self, box](const ob::StateSpace* ss) -> ob::StateSamplerPtr {
    const std::uint64_t stream = deriveSeed(self->seed, {kBaseSamplerStream, self->samplers++});
    return std::make_shared<SeededSe2Sampler>(ss, box, stream, self->samples);
  });
  si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<PoseChecker>(si, *this));
  si->setMotionValidator(std::make_shared<CurveValidator>(si, *this));
  si->setup();
  rrt = std::make_shared<og::RRTConnect>(si);
  rrt->setNearestNeighbors<ompl::NearestNeighborsLinear>();  // exact, tie order = insertion
}

BasePlanner::Impl::~Impl() {
  if (rrt) rrt->clear();
}

bool BasePlanner::Impl::validPose(const Pose2& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(p.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.x(), p.y(), z);
  if (footprint) return !footprint->collides(X);
  // The transport configuration's limits, orientation, stability and self collision do not
  // depend on the base pose: the first check settles them (its FK stays in data.robot), and
  // later poses only need the validator's environment checks (the same verdicts, no FK).
  if (transport < 0) {
    const constraints::Validity v = validator->check(data, validator->robot().transport(), X);
    transport = v == constraints::Validity::kValid ||
                        v == constraints::Validity::kEnvironmentCollision ||
                        v == constraints::Validity::kClearance
                    ? 1
                    : 0;
    return v == constraints::Validity::kValid;
  }
  if (transport == 0) return false;
  const constraints::ValidatorSettings& vs = validator->settings();
  if (!vs.check_environment) return true;
  const collision::CollisionModel& cm = *validator->collisionPtr();
  if (collision::environmentContact(cm, data.collision, data.robot, X) !=
      collision::EnvironmentContact::kNone) {
    return false;
  }
  return !(
      vs.environment_clearance > 0.0 &&
      collision::environmentWithin(cm, data.collision, data.robot, X, vs.environment_clearance));
}

// Every sampled pose, coarse to fine (the poses 1-based at multiples of the largest power of two
// first, then the odd multiples of each half of it): the same verdict as in order along the
// curve, but a blocked curve is usually found after a few checks instead of halfway along it.
bool BasePlanner::Impl::validMotion(const Pose2& a, const Pose2& b) {
  scratch.clear();
  model->sample(a, b, settings.check_step, radius, scratch);
  const std::size_t n = scratch.size();
  std::size_t top = 1;
  while (top * 2 <= n) top *= 2;
  for (std::size_t s = top; s >= 1; s /= 2) {
    for (std::size_t k = s; k <= n; k += s) {
      if (s < top && (k / s) % 2 == 0) continue;  // checked at a coarser level
      if (!validPose(scratch[k - 1])) return false;
    }
  }
  return true;
}

// Greedy shortcuts: from each kept waypoint, the farthest later one of a halving sequence of
// candidates whose curve is valid.
std::vector<Pose2> BasePlanner::Impl::shorten(std::vector<Pose2> w) {
  std::vector<Pose2> out{w.front()};
  std::size_t i = 0;
  while (i + 1 < w.size()) {
    std::size_t next = i + 1;
    for (std::size_t j = w.size() - 1; j > i + 1; j = i + (j - i) / 2) {
      if (validMotion(w[i], w[j])) {
        next = j;
        break;
      }
    }
    out.push_back(w[next]);
    i = next;
  }
  return out;
}

BasePlanner::BasePlanner(std::shared_ptr<const constraints::StateValidator> validator,
                         std::shared_ptr<const MotionModel> model, BasePlannerSettings settings,
                         double z) {
  if (!validator) throw InvalidArgument("BasePlanner: null validator");
  impl_ = std::make_unique<Impl>(std::move(validator), std::move(model), std::move(settings), z);
}

BasePlanner::~BasePlanner() = default;

bool BasePlanner::validPose(const Pose2& p) { return impl_->validPose(p); }
bool BasePlanner::validMotion(const Pose2& a, const Pose2& b) { return impl_->validMotion(a, b); }
double BasePlanner::radius() const { return impl_->radius; }
const MotionModel& BasePlanner::model() const { return *impl_->model; }

// One search a -> b from stream @p seed: RRTConnect, shortcuts, corner tightening, every curve
// re-validated. The waypoints, or empty when no valid path was found within the budgets.
std::vector<Pose2> BasePlanner::Impl::search(const Pose2& a, const Pose2& b,
                                             std::uint64_t seed_in) {
  seed = seed_in;
  samplers = 0;
  rrt->clear();
  ob::ScopedState<> start(space), goal(space);
  toState(a, start.get());
  toState(b, goal.get());
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal);
  rrt->setProblemDefinition(pdef);
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(settings.time_limit));
  const std::uint64_t max_samples = settings.max_samples;
  const std::uint64_t first = samples;
  const Impl* c = this;
  const ob::PlannerTerminationCondition ptc([c, deadline, max_samples, first] {
    return (max_samples > 0 && c->samples - first >= max_samples) || Clock::now() >= deadline;
  });
  const ob::PlannerStatus status = rrt->solve(ptc);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    rrt->clear();
    return {};
  }
  const auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();
  std::vector<Pose2> w;
  for (std::size_t i = 0; i < path.getStateCount(); ++i) w.push_back(poseOf(path.getState(i)));
  rrt->clear();
  w.front() = a;
  w.back() = b;
  w = shorten(std::move(w));
  // Tighten the corners: halve every segment (the middle pose of its curve) and shorten again,
  // keeping the result when it is faster.
  for (int pass = 0; pass < kTightenPasses && w.size() > 2; ++pass) {
    std::vector<Pose2> finer{w.front()};
    for (std::size_t i = 1; i < w.size(); ++i) {
      scratch.clear();
      model->sample(w[i - 1], w[i], settings.path_step, radius, scratch);
      if (scratch.size() > 2) finer.push_back(scratch[scratch.size() / 2]);
      finer.push_back(w[i]);
    }
    std::vector<Pose2> tighter = shorten(std::move(finer));
    // A car's sub-curve to a middle pose need not be the shortest curve there: re-check.
    bool valid = true;
    for (std::size_t i = 1; i < tighter.size() && valid; ++i) {
      valid = validMotion(tighter[i - 1], tighter[i]);
    }
    if (!valid || model->pathTime(tighter) >= model->pathTime(w)) break;
    w = std::move(tighter);
  }
  for (std::size_t i = 1; i < w.size(); ++i) {
    if (!validMotion(w[i - 1], w[i])) return {};  // e.g. a reversed Dubins edge
  }
  return w;
}

BaseLeg BasePlanner::plan(const Pose2& a, const Pose2& b, std::uint64_t seed) {
  Impl& m = *impl_;
  BaseLeg leg;
  m.samples = 0;
  if (!m.validPose(a) || !m.validPose(b)) {
    leg.status = LegStatus::kInvalidEnds;
    return leg;
  }
  if (m.validMotion(a, b)) {
    leg.status = LegStatus::kDirect;
    leg.waypoints = {a, b};
  } else {
    // Best of several searches (the first from @p seed itself): one RRT's detours vary a lot
    // from seed to seed; a search whose path is within 1 % of the lower bound ends the loop.
    const double bound = m.model->lowerBound(a, b);
    double best = 0.0;
    for (int k = 0; k < std::max(1, m.settings.searches); ++k) {
      const std::uint64_t s =
          k == 0 ? seed : deriveSeed(seed, {kSearchStream, static_cast<std::uint64_t>(k)});
      std::vector<Pose2> w = m.search(a, b, s);
      if (w.empty()) continue;
      const double t = m.model->pathTime(w);
      if (leg.waypoints.empty() || t < best) {
        best = t;
        leg.waypoints = std::move(w);
      }
      if (best <= 1.01 * bound) break;
    }
    leg.samples = m.samples;
    if (leg.waypoints.empty()) return leg;  // kFailed
    leg.status = LegStatus::kPlanned;
  }
  const MotionModel& model = *m.model;
  model.sampleTimed(leg.waypoints, m.settings.path_step, 1.0, leg.path, leg.path_time_s);
  leg.length_m = model.pathLength(leg.waypoints);
  leg.time_s = model.pathTime(leg.waypoints);
  leg.path_time_s.back() = leg.time_s;  // the same number as time_s, not its rounding
  return leg;
}

}  // namespace placecover::mission
