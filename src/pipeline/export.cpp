#include "placecover/pipeline/export.hpp"

#include <cmath>

#include "placecover/core/error.hpp"
#include "placecover/core/format.hpp"
#include "placecover/core/limits.hpp"
#include "placecover/motion/time_parameterization.hpp"

namespace placecover::pipeline {

namespace {}  // namespace

SampledTrajectory sampleStoredTrajectory(const StoredTrajectory& stored, double dt) {
  if (!(dt >= limits::kMinExportStep && dt <= limits::kMaxExportStep)) {
    throw InvalidArgument("the sampling step must be in [" +
                          formatNumber(limits::kMinExportStep, 10) + ", " +
                          formatNumber(limits::kMaxExportStep, 10) + "] s (docs/limits.md), got " +
                          formatNumber(dt, 10));
  }
  if (stored.duration_s / dt + 2.0 > limits::kMaxExportSamples) {
    throw InvalidArgument("a trajectory of " + formatNumber(stored.duration_s, 10) +
                          " s sampled every " + formatNumber(dt, 10) + " s has more than " +
                          formatNumber(limits::kMaxExportSamples, 10) +
                          " samples (docs/limits.md): use a larger step");
  }
  motion::TrajectoryTiming timing;
  timing.method = stored.method;
  timing.duration_s = stored.duration_s;
  timing.blend_deviation = stored.blend_deviation;
  timing.limits.max_velocity = stored.max_velocity;
  timing.limits.max_acceleration = stored.max_acceleration;
  timing.limits.continuous = stored.continuous;
  const std::unique_ptr<motion::TimedPath> path = motion::retime(stored.waypoints, timing);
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

}  // namespace placecover::pipeline
