#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <algorithm>
#include <cmath>

#include "mission_internal.hpp"
#include "placecover/core/error.hpp"
#include "placecover/robot/joint_space.hpp"

namespace placecover::mission {

namespace {

// One piece of a curve: signed length (m, < 0 backwards) and whether it is an arc.
struct Piece {
  double length = 0.0;
  bool arc = false;
};

}  // namespace

Pose2 planarPose(const Eigen::Isometry3d& X_WB) {
  return {X_WB.translation().x(), X_WB.translation().y(),
          std::atan2(X_WB.linear()(1, 0), X_WB.linear()(0, 0))};
}

double restToRestTime(double distance, double speed, double acceleration) {
  distance = std::abs(distance);
  if (acceleration <= 0.0) return distance / speed;
  if (distance >= speed * speed / acceleration) return distance / speed + speed / acceleration;
  return 2.0 * std::sqrt(distance / acceleration);
}

MotionModel::MotionModel(const robot::BaseModel& base) : base_(base), impl_(new Impl) {
  if (!base.given()) throw InvalidArgument("MotionModel: the robot has no base model");
  if (!(base.max_speed > 0.0) || !(base.max_yaw_rate > 0.0) || !(base.max_acceleration >= 0.0)) {
    throw InvalidArgument(
        "MotionModel: expected max_speed > 0, max_yaw_rate > 0 and "
        "max_acceleration >= 0");
  }
  if (base.motion == robot::BaseMotion::kCar) {
    if (!(base.turning_radius > 0.0)) {
      throw InvalidArgument("MotionModel: a car needs turning_radius > 0");
    }
    if (base.reverse) {
      impl_->space = std::make_shared<ompl::base::ReedsSheppStateSpace>(base.turning_radius);
    } else {
      impl_->space = std::make_shared<ompl::base::DubinsStateSpace>(base.turning_radius, false);
    }
  } else {
    impl_->space = std::make_shared<ompl::base::SE2StateSpace>();
  }
  ompl::base::RealVectorBounds bounds(2);
  bounds.setLow(-1.0);
  bounds.setHigh(1.0);
  impl_->space->setBounds(bounds);
}

MotionModel::~MotionModel() = default;

bool MotionModel::symmetric() const {
  return !(base_.motion == robot::BaseMotion::kCar && !base_.reverse);
}

namespace {

using ompl::base::DubinsStateSpace;
using ompl::base::ReedsSheppStateSpace;
using ompl::base::SE2StateSpace;

void setState(const Pose2& p, ompl::base::State* s) {
  auto* se2 = s->as<SE2StateSpace::StateType>();
  se2->setXY(p.x(), p.y());
  se2->setYaw(p.z());
}

Pose2 getState(const ompl::base::State* s) {
  const auto* se2 = s->as<SE2StateSpace::StateType>();
  return {se2->getX(), se2->getY(), se2->getYaw()};
}

// The car curve a -> b as pieces (m, signed).
void carPieces(const MotionModel& m, const Pose2& a, const Pose2& b, std::vector<Piece>& out) {
  const auto& space = m.impl().space;
  ompl::base::ScopedState<SE2StateSpace> sa(space), sb(space);
  setState(a, sa.get());
  setState(b, sb.get());
  const double rho = m.base().turning_radius;
  if (m.base().reverse) {
    const auto* rs = dynamic_cast<const ReedsSheppStateSpace*>(space.get());
    const auto path = rs->reedsShepp(sa.get(), sb.get());
    for (int i = 0; i < 5; ++i) {
      if (path.type_[i] == ReedsSheppStateSpace::RS_NOP || path.length_[i] == 0.0) continue;
      out.push_back({rho * path.length_[i], path.type_[i] != ReedsSheppStateSpace::RS_STRAIGHT});
    }
  } else {
    const auto* ds = dynamic_cast<const DubinsStateSpace*>(space.get());
    const auto path = ds->dubins(sa.get(), sb.get());
    for (int i = 0; i < 3; ++i) {
      if (path.length_[i] == 0.0) continue;
      out.push_back({rho * path.length_[i], path.type_[i] != DubinsStateSpace::DUBINS_STRAIGHT});
    }
  }
}

// Car travel time of pieces: rest to rest per direction of travel, arcs no faster than the yaw
// rate allows.
double carTime(const robot::BaseModel& base, const std::vector<Piece>& pieces) {
  const double v = base.max_speed;
  const double v_arc = std::min(v, base.max_yaw_rate * base.turning_radius);
  double t = 0.0;
  double run = 0.0;
  int sign = 0;
  for (const Piece& p : pieces) {
    const int s = p.length < 0.0 ? -1 : 1;
    if (s != sign && run > 0.0) {
      t += restToRestTime(run, v, base.max_acceleration);
      run = 0.0;
    }
    sign = s;
    run += std::abs(p.length);
    if (p.arc && v_arc < v) t += std::abs(p.length) * (1.0 / v_arc - 1.0 / v);
  }
  if (run > 0.0) t += restToRestTime(run, v, base.max_acceleration);
  return t;
}

// Diff drive: the heading of the straight part (forward or backward, whichever turns less) and
// the two turns.
struct TurnDriveTurn {
  double heading = 0.0;
  double turn1 = 0.0;
  double turn2 = 0.0;
  double distance = 0.0;
  bool backward = false;
};

TurnDriveTurn turnDriveTurn(const Pose2& a, const Pose2& b) {
  TurnDriveTurn t;
  t.distance = std::hypot(b.x() - a.x(), b.y() - a.y());
  if (t.distance < 1e-9) {
    t.heading = a.z();
    t.turn2 = robot::JointSpace::wrapAngle(b.z() - a.z());
    t.distance = 0.0;
    return t;
  }
  const double forward = std::atan2(b.y() - a.y(), b.x() - a.x());
  const double f1 = robot::JointSpace::wrapAngle(forward - a.z());
  const double f2 = robot::JointSpace::wrapAngle(b.z() - forward);
  const double backward = robot::JointSpace::wrapAngle(forward + M_PI);
  const double b1 = robot::JointSpace::wrapAngle(backward - a.z());
  const double b2 = robot::JointSpace::wrapAngle(b.z() - backward);
  if (std::abs(b1) + std::abs(b2) < std::abs(f1) + std::abs(f2) - 1e-12) {
    t = {backward, b1, b2, t.distance, true};
  } else {
    t = {forward, f1, f2, t.distance, false};
  }
  return t;
}

}  // namespace

double MotionModel::length(const Pose2& a, const Pose2& b) const {
  if (base_.motion != robot::BaseMotion::kCar) return std::hypot(b.x() - a.x(), b.y() - a.y());
  std::vector<Piece> pieces;
  carPieces(*this, a, b, pieces);
  double l = 0.0;
  for (const Piece& p : pieces) l += std::abs(p.length);
  return l;
}

double MotionModel::time(const Pose2& a, const Pose2& b) const { return pathTime({a, b}); }

double MotionModel::pathTime(const std::vector<Pose2>& w) const {
  const double v = base_.max_speed;
  const double acc = base_.max_acceleration;
  double t = 0.0;
  if (base_.motion == robot::BaseMotion::kCar) {
    std::vector<Piece> pieces;
    for (std::size_t i = 1; i < w.size(); ++i) carPieces(*this, w[i - 1], w[i], pieces);
    return carTime(base_, pieces);
  }
  for (std::size_t i = 1; i < w.size(); ++i) {
    if (base_.motion == robot::BaseMotion::kHolonomic) {
      const double d = std::hypot(w[i].x() - w[i - 1].x(), w[i].y() - w[i - 1].y());
      const double turn = std::abs(robot::JointSpace::wrapAngle(w[i].z() - w[i - 1].z()));
      t += std::max(restToRestTime(d, v, acc), turn / base_.max_yaw_rate);
    } else {
      const TurnDriveTurn tdt = turnDriveTurn(w[i - 1], w[i]);
      t += (std::abs(tdt.turn1) + std::abs(tdt.turn2)) / base_.max_yaw_rate +
           restToRestTime(tdt.distance, v, acc);
    }
  }
  return t;
}

double MotionModel::pathLength(const std::vector<Pose2>& w) const {
  double l = 0.0;
  for (std::size_t i = 1; i < w.size(); ++i) l += length(w[i - 1], w[i]);
  return l;
}

double MotionModel::lowerBound(const Pose2& a, const Pose2& b) const {
  if (base_.motion != robot::BaseMotion::kCar) return time(a, b);
  return restToRestTime(length(a, b), base_.max_speed, base_.max_acceleration);
}

namespace {

// Where a sampled pose lies on its curve, for timing it: holonomic: `offset` = the fraction of
// the segment; diff drive: `piece` 0 / 1 / 2 = first turn (rad) / drive (m) / last turn (rad) and
// `offset` into it; car: `piece` = the index of the curve's piece (carPieces) and `offset` (m)
// into it, or the piece count with offset 0 for a curve of zero length.
struct Mark {
  int piece = 0;
  double offset = 0.0;
};

int stepCount(double amount, double per) {
  return std::max(1, static_cast<int>(std::ceil(std::abs(amount) / per - 1e-9)));
}

// Time (s) at which a rest-to-rest motion over @p total (m, as restToRestTime) has covered @p x.
double restToRestTimeAt(double x, double total, double speed, double acceleration) {
  x = std::clamp(x, 0.0, total);
  if (acceleration <= 0.0) return x / speed;
  const double t_total = restToRestTime(total, speed, acceleration);
  const double ramp =
      total >= speed * speed / acceleration ? 0.5 * speed * speed / acceleration : 0.5 * total;
  if (x <= ramp) return std::sqrt(2.0 * x / acceleration);
  if (x >= total - ramp) return t_total - std::sqrt(2.0 * (total - x) / acceleration);
  return speed / acceleration + (x - ramp) / speed;
}

// The poses along the curve a -> b (a excluded, b included; see MotionModel::sample), and with
// @p marks where each lies on the curve.
void sampleCurve(const MotionModel& model, const Pose2& a, const Pose2& b, double step,
                 double radius, std::vector<Pose2>& out, std::vector<Mark>* marks) {
  const robot::BaseModel& base = model.base();
  const double yaw_step = step / std::max(radius, 1e-3);
  const auto mark = [marks](int piece, double offset) {
    if (marks != nullptr) marks->push_back({piece, offset});
  };
  if (base.motion == robot::BaseMotion::kHolonomic) {
    const double d = std::hypot(b.x() - a.x(), b.y() - a.y());
    const double turn = robot::JointSpace::wrapAngle(b.z() - a.z());
    const int n = std::max(stepCount(d, step), stepCount(turn, yaw_step));
    for (int k = 1; k <= n; ++k) {
      const double s = static_cast<double>(k) / n;
      out.emplace_back(a.x() + s * (b.x() - a.x()), a.y() + s * (b.y() - a.y()),
                       robot::JointSpace::wrapAngle(a.z() + s * turn));
      mark(0, s);
    }
    out.back() = b;
    return;
  }
  if (base.motion == robot::BaseMotion::kDiffDrive) {
    const TurnDriveTurn t = turnDriveTurn(a, b);
    if (t.turn1 != 0.0) {
      const int n = stepCount(t.turn1, yaw_step);
      for (int k = 1; k <= n; ++k) {
        out.emplace_back(a.x(), a.y(), robot::JointSpace::wrapAngle(a.z() + t.turn1 * k / n));
        mark(0, std::abs(t.turn1) * k / n);
      }
    }
    if (t.distance > 0.0) {
      const int n = stepCount(t.distance, step);
      for (int k = 1; k <= n; ++k) {
        const double s = static_cast<double>(k) / n;
        out.emplace_back(a.x() + s * (b.x() - a.x()), a.y() + s * (b.y() - a.y()), t.heading);
        mark(1, s * t.distance);
      }
    }
    const int n = stepCount(t.turn2, yaw_step);
    const Pose2 c(b.x(), b.y(), t.heading);
    for (int k = 1; k <= n; ++k) {
      out.emplace_back(c.x(), c.y(), robot::JointSpace::wrapAngle(c.z() + t.turn2 * k / n));
      mark(2, std::abs(t.turn2) * k / n);
    }
    out.back() = b;
    return;
  }
  // Car: sampled per piece of the curve, so that no two consecutive poses straddle a cusp or a
  // change of curvature.
  const auto& space = model.impl().space;
  ompl::base::ScopedState<SE2StateSpace> sa(space), sb(space), s(space);
  setState(a, sa.get());
  setState(b, sb.get());
  std::vector<Piece> pieces;
  carPieces(model, a, b, pieces);
  double total = 0.0;
  for (const Piece& p : pieces) total += std::abs(p.length);
  if (!(total > 0.0)) {
    out.push_back(b);
    mark(static_cast<int>(pieces.size()), 0.0);
    return;
  }
  const double r = base.turning_radius;
  bool first = true;
  ReedsSheppStateSpace::ReedsSheppPath rs_path;
  DubinsStateSpace::DubinsPath dubins_path;
  double done = 0.0;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const Piece& p = pieces[i];
    const double len = std::abs(p.length);
    const int n = std::max(stepCount(len, step), p.arc ? stepCount(len / r, yaw_step) : 1);
    for (int k = 1; k <= n; ++k) {
      const double t = std::min(1.0, (done + len * k / n) / total);
      if (base.reverse) {
        dynamic_cast<const ReedsSheppStateSpace*>(space.get())
            ->interpolate(sa.get(), sb.get(), t, first, rs_path, s.get());
      } else {
        dynamic_cast<const DubinsStateSpace*>(space.get())
            ->interpolate(sa.get(), sb.get(), t, first, dubins_path, s.get());
      }
      out.push_back(getState(s.get()));
      mark(static_cast<int>(i), len * k / n);
    }
    done += len;
  }
  out.back() = b;
}

// The start time (s) of every car piece under carTime's profile, and with @p at the time of
// (piece, offset): rest to rest per direction of travel, the arcs' slow-down spread along them.
// Entry pieces.size() is the total.
struct CarClock {
  CarClock(const robot::BaseModel& base, const std::vector<Piece>& pieces) : base_(base) {
    const double v = base.max_speed;
    const double v_arc = std::min(v, base.max_yaw_rate * base.turning_radius);
    slow_ = v_arc < v ? 1.0 / v_arc - 1.0 / v : 0.0;
    double t = 0.0;
    for (std::size_t i = 0; i < pieces.size();) {
      const int sign = pieces[i].length < 0.0 ? -1 : 1;
      std::size_t j = i;
      double run = 0.0;
      while (j < pieces.size() && (pieces[j].length < 0.0 ? -1 : 1) == sign) {
        run += std::abs(pieces[j].length);
        ++j;
      }
      double x = 0.0, extra = 0.0;
      for (std::size_t k = i; k < j; ++k) {
        info_.push_back({t, run, x, extra, pieces[k].arc});
        x += std::abs(pieces[k].length);
        if (pieces[k].arc) extra += std::abs(pieces[k].length) * slow_;
      }
      t += restToRestTime(run, v, base.max_acceleration) + extra;
      i = j;
    }
    total_ = t;
  }
  double at(const Mark& m) const {
    if (m.piece >= static_cast<int>(info_.size())) return total_;
    const Info& p = info_[static_cast<std::size_t>(m.piece)];
    return p.run_start +
           restToRestTimeAt(p.x + m.offset, p.run, base_.max_speed, base_.max_acceleration) +
           p.extra + (p.arc ? m.offset * slow_ : 0.0);
  }

 private:
  struct Info {
    double run_start, run, x, extra;  // run start time, run length, offset in run, slow-down
    bool arc;
  };
  const robot::BaseModel& base_;
  std::vector<Info> info_;
  double slow_ = 0.0;
  double total_ = 0.0;
};

}  // namespace

void MotionModel::sample(const Pose2& a, const Pose2& b, double step, double radius,
                         std::vector<Pose2>& out) const {
  sampleCurve(*this, a, b, step, radius, out, nullptr);
}

void MotionModel::sampleTimed(const std::vector<Pose2>& waypoints, double step, double radius,
                              std::vector<Pose2>& poses, std::vector<double>& times) const {
  poses.clear();
  times.clear();
  if (waypoints.empty()) return;
  poses.push_back(waypoints.front());
  times.push_back(0.0);
  std::vector<Mark> marks;
  if (base_.motion == robot::BaseMotion::kCar) {
    std::vector<Piece> pieces;
    for (std::size_t i = 1; i < waypoints.size(); ++i) {
      const auto first_piece = static_cast<int>(pieces.size());
      const std::size_t from = marks.size();
      sampleCurve(*this, waypoints[i - 1], waypoints[i], step, radius, poses, &marks);
      carPieces(*this, waypoints[i - 1], waypoints[i], pieces);
      for (std::size_t k = from; k < marks.size(); ++k) marks[k].piece += first_piece;
    }
    const CarClock clock(base_, pieces);
    for (const Mark& m : marks) times.push_back(clock.at(m));
    return;
  }
  const double v = base_.max_speed;
  const double acc = base_.max_acceleration;
  double t0 = 0.0;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const Pose2& a = waypoints[i - 1];
    const Pose2& b = waypoints[i];
    marks.clear();
    sampleCurve(*this, a, b, step, radius, poses, &marks);
    if (base_.motion == robot::BaseMotion::kHolonomic) {
      const double d = std::hypot(b.x() - a.x(), b.y() - a.y());
      const double turn = std::abs(robot::JointSpace::wrapAngle(b.z() - a.z()));
      const bool drive = restToRestTime(d, v, acc) >= turn / base_.max_yaw_rate;
      for (const Mark& m : marks) {
        times.push_back(t0 + (drive ? restToRestTimeAt(m.offset * d, d, v, acc)
                                    : m.offset * turn / base_.max_yaw_rate));
      }
    } else {
      const TurnDriveTurn tdt = turnDriveTurn(a, b);
      const double turn1 = std::abs(tdt.turn1) / base_.max_yaw_rate;
      const double drive = restToRestTime(tdt.distance, v, acc);
      for (const Mark& m : marks) {
        if (m.piece == 0) {
          times.push_back(t0 + m.offset / base_.max_yaw_rate);
        } else if (m.piece == 1) {
          times.push_back(t0 + turn1 + restToRestTimeAt(m.offset, tdt.distance, v, acc));
        } else {
          times.push_back(t0 + turn1 + drive + m.offset / base_.max_yaw_rate);
        }
      }
    }
    t0 += pathTime({a, b});
  }
}

}  // namespace placecover::mission
