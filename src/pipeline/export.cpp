#include "placecover/pipeline/export.hpp"

#include <algorithm>
#include <cmath>

#include "placecover/core/error.hpp"
#include "placecover/core/format.hpp"
#include "placecover/core/limits.hpp"
#include "placecover/motion/time_parameterization.hpp"

namespace placecover::pipeline {

namespace {
// The step's range and the sample count of @p what lasting @p duration s (docs/limits.md): the
// one check of the arm trajectories and the base legs.
void checkSampling(const std::string& what, double duration, double dt) {
  if (!(dt >= limits::kMinExportStep && dt <= limits::kMaxExportStep)) {
    throw InvalidArgument("the sampling step must be in [" +
                          formatNumber(limits::kMinExportStep, 10) + ", " +
                          formatNumber(limits::kMaxExportStep, 10) + "] s (docs/limits.md), got " +
                          formatNumber(dt, 10));
  }
  if (duration / dt + 2.0 > limits::kMaxExportSamples) {
    throw InvalidArgument(what + " of " + formatNumber(duration, 10) + " s sampled every " +
                          formatNumber(dt, 10) + " s has more than " +
                          formatNumber(limits::kMaxExportSamples, 10) +
                          " samples (docs/limits.md): use a larger step");
  }
}
}  // namespace

motion::TrajectoryTiming timingOf(const StoredTrajectory& stored) {
  motion::TrajectoryTiming timing;
  timing.method = stored.method;
  timing.duration_s = stored.duration_s;
  timing.blend_deviation = stored.blend_deviation;
  timing.limits.max_velocity = stored.max_velocity;
  timing.limits.max_acceleration = stored.max_acceleration;
  timing.limits.continuous = stored.continuous;
  return timing;
}

SampledTrajectory sampleStoredTrajectory(const StoredTrajectory& stored, double dt) {
  checkSampling("a trajectory", stored.duration_s, dt);
  const std::unique_ptr<motion::TimedPath> path =
      motion::retime(stored.waypoints, timingOf(stored));
  const double duration = path->duration();
  if (!(std::abs(duration - stored.duration_s) <= 1e-6 + 1e-9 * stored.duration_s)) {
    throw InvalidArgument(
        "the trajectory rebuilt from the waypoints, limits and blend "
        "deviations lasts " +
        formatNumber(duration, 10) + " s, not the stored " + formatNumber(stored.duration_s, 10) +
        " s");
  }
  SampledTrajectory out;
  out.index = stored.index;
  out.pose_index = stored.pose_index;
  out.X_WB = stored.X_WB;
  out.duration_s = duration;
  // Times are written in whole nanoseconds (time_from_start): keep them strictly increasing
  // there, and the exact end.
  const auto ns = [](double t) { return std::llround(t * 1e9); };
  for (const motion::TimedState& s : path->sampleEvery(dt)) {
    if (!out.t.empty() && ns(s.t) <= ns(out.t.back())) {
      if (s.t < duration) continue;
      out.t.pop_back();  // the end replaces a sample less than a nanosecond before it
      out.q.pop_back();
      out.qd.pop_back();
      out.qdd.pop_back();
    }
    out.t.push_back(s.t);
    out.q.push_back(s.q);
    out.qd.push_back(s.qd);
    out.qdd.push_back(s.qdd);
  }
  if (out.t.empty()) throw InvalidArgument("the trajectory has no samples");
  // At rest at both ends (the parameteriser starts and ends at rest; what is left is rounding).
  for (std::size_t i : {std::size_t{0}, out.t.size() - 1}) {
    out.qd[i].setZero();
    out.qdd[i].setZero();
  }
  return out;
}

std::vector<SampledTrajectory> sampleStoredTrajectories(const std::vector<StoredTrajectory>& stored,
                                                        double dt) {
  std::vector<SampledTrajectory> out;
  for (std::size_t i = 0; i < stored.size(); ++i) {
    try {
      out.push_back(sampleStoredTrajectory(stored[i], dt));
    } catch (const InvalidArgument& e) {
      throw InvalidArgument("key 'partial_solutions[" + std::to_string(i) +
                            "].trajectory.timing': " + e.what());
    }
  }
  return out;
}

namespace {
std::string endName(int partial) {
  return partial < 0 ? std::string("start") : "partial " + std::to_string(partial);
}
}  // namespace

SampledLeg sampleStoredLeg(const StoredLeg& leg, double dt) {
  checkSampling("a leg", leg.time_s, dt);
  SampledLeg out;
  out.index = leg.index;
  out.from = leg.from;
  out.to = leg.to;
  out.motion = leg.motion;
  out.length_m = leg.length_m;
  out.duration_s = leg.time_s;
  const auto& times = leg.path_time_s;
  if (leg.path.empty() || times.size() != leg.path.size()) {
    throw InvalidArgument("a leg needs one path time per path pose");
  }
  // The base pose at (x, y, yaw) on the leg's height.
  const auto planar = [&](double x, double y, double yaw) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    X.translation() = Eigen::Vector3d(x, y, leg.z);
    return X;
  };
  const auto stored = [&](std::size_t i) {
    return planar(leg.path[i].x(), leg.path[i].y(), leg.path[i].z());
  };
  const auto poseAt = [&](double t) {
    if (leg.path.size() == 1) return stored(0);
    // The last stored pose at or before t, and the next.
    const auto it = std::upper_bound(times.begin(), times.end(), t);
    const std::size_t j = std::min<std::size_t>(
        leg.path.size() - 1,
        static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - times.begin())));
    const std::size_t i = j - 1;
    const double span = times[j] - times[i];
    const double f = span > 0.0 ? std::clamp((t - times[i]) / span, 0.0, 1.0) : 1.0;
    const Eigen::Vector3d& a = leg.path[i];
    const Eigen::Vector3d& b = leg.path[j];
    return planar(a.x() + f * (b.x() - a.x()), a.y() + f * (b.y() - a.y()),
                  a.z() + f * std::remainder(b.z() - a.z(), 2.0 * M_PI));
  };
  const auto ns = [](double t) { return std::llround(t * 1e9); };
  const double end = leg.time_s;
  for (std::uint64_t k = 0;; ++k) {
    const double t = static_cast<double>(k) * dt;
    if (t >= end || ns(t) >= ns(end)) break;
    out.t.push_back(t);
    out.X_WB.push_back(poseAt(t));
  }
  if (!out.t.empty() && ns(out.t.back()) >= ns(end)) {
    out.t.pop_back();
    out.X_WB.pop_back();
  }
  // The exact ends: the first and the last stored pose.
  if (out.t.empty()) {
    out.t.push_back(0.0);
    out.X_WB.push_back(stored(0));
  } else {
    out.X_WB.front() = stored(0);
  }
  if (ns(end) > ns(out.t.back())) {
    out.t.push_back(end);
    out.X_WB.push_back(stored(leg.path.size() - 1));
  }
  return out;
}

std::vector<SampledLeg> sampleStoredLegs(const std::vector<StoredLeg>& legs, double dt,
                                         std::vector<std::string>* left_out) {
  std::vector<SampledLeg> out;
  for (const StoredLeg& leg : legs) {
    if (!leg.found()) {
      if (left_out != nullptr) {
        left_out->push_back("leg " + std::to_string(leg.index) + " (" + endName(leg.from) + " -> " +
                            endName(leg.to) + "): status " + leg.status + ", no path: left out");
      }
      continue;
    }
    try {
      out.push_back(sampleStoredLeg(leg, dt));
    } catch (const InvalidArgument& e) {
      throw InvalidArgument("key 'mission.legs[" + std::to_string(leg.index) + "]': " + e.what());
    }
  }
  return out;
}

}  // namespace placecover::pipeline
