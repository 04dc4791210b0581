#pragma once
/// @file
/// Base legs between placements: the base's motion model (holonomic, diff drive turn-drive-turn,
/// car-like Reeds-Shepp or Dubins curves), its travel time, and collision-free legs planned with
/// OMPL (RRTConnect in SE(2), Dubins or Reeds-Shepp space) with the robot in its transport
/// configuration checked by the state validator.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <vector>

#include "placecover/constraints/state_validator.hpp"
#include "placecover/robot/base_model.hpp"

namespace placecover::mission {

/// A planar base pose: x, y (m, world) and yaw (rad).
using Pose2 = Eigen::Vector3d;

/// The planar pose of @p X_WB (its translation's x, y and the yaw of its x axis).
Pose2 planarPose(const Eigen::Isometry3d& X_WB);

/// Time (s) to travel @p distance (m) from rest to rest at speeds <= @p speed (m/s) and
/// accelerations <= @p acceleration (m/s^2; 0: none, speed changes are instantaneous).
double restToRestTime(double distance, double speed, double acceleration);

/// The base's motion model: the obstacle-free curve between two poses, its length, travel time
/// and sampled poses. Thread-safe (const).
class MotionModel {
 public:
  /// @throws InvalidArgument for a base without a motion model, a car without a positive turning
  /// radius, or non-positive speeds
  explicit MotionModel(const robot::BaseModel& base);
  ~MotionModel();
  MotionModel(const MotionModel&) = delete;
  MotionModel& operator=(const MotionModel&) = delete;

  const robot::BaseModel& base() const { return base_; }
  /// True when the curve b -> a is the curve a -> b reversed (all models but Dubins).
  bool symmetric() const;
  /// Length (m) of the base origin's path along the curve a -> b (diff drive and holonomic: the
  /// straight distance; car: the shortest Reeds-Shepp or Dubins curve).
  double length(const Pose2& a, const Pose2& b) const;
  /// Travel time (s) along the curve a -> b: holonomic max(translation, rotation) time; diff drive
  /// turn, drive (forward or backward, whichever turns less), turn; car: rest-to-rest per
  /// direction of travel (stops at cusps), arcs at min(max_speed, max_yaw_rate x radius).
  double time(const Pose2& a, const Pose2& b) const;
  /// Travel time (s) along the waypoints' curves, stopping at every waypoint for holonomic and
  /// diff drive and at every change of direction for a car.
  double pathTime(const std::vector<Pose2>& waypoints) const;
  /// Length (m) along the waypoints' curves.
  double pathLength(const std::vector<Pose2>& waypoints) const;
  /// A lower bound (s) on the travel time of any path a -> b: time() for holonomic and diff
  /// drive, rest-to-rest over the shortest curve's length for a car.
  double lowerBound(const Pose2& a, const Pose2& b) const;
  /// Appends the poses along the curve a -> b (a excluded, b included) with at most @p step m of
  /// travel of the base origin and at most @p step / @p radius rad of yaw between two of them.
  void sample(const Pose2& a, const Pose2& b, double step, double radius,
              std::vector<Pose2>& out) const;
  /// The poses along the waypoints' curves (waypoints.front(), then sample() of each curve) in
  /// @p poses, and in @p times the time (s, 0 at the first pose) at which the base passes each
  /// under the profile time() and pathTime() assume: holonomic and diff drive rest to rest per
  /// curve (translation rest to rest, turns at max_yaw_rate; a holonomic curve whose turn takes
  /// longer turns at max_yaw_rate throughout), a car rest to rest per direction of travel with
  /// the arcs' slow-down spread evenly along them. The last time is pathTime(waypoints) up to
  /// rounding. Times never decrease.
  void sampleTimed(const std::vector<Pose2>& waypoints, double step, double radius,
                   std::vector<Pose2>& poses, std::vector<double>& times) const;

  struct Impl;  ///< OMPL spaces (src/mission only)
  const Impl& impl() const { return *impl_; }

 private:
  robot::BaseModel base_;
  std::unique_ptr<Impl> impl_;
};

/// Settings of BasePlanner (plain data).
struct BasePlannerSettings {
  double time_limit = 10.0;          ///< s, wall-clock budget of a leg's search
  std::uint64_t max_samples = 5000;  ///< deterministic budget: random samples per search (0: none)
  /// Searches per leg whose obstacle-free curve is invalid, each from its own stream (the first
  /// from the leg's seed); the fastest path is kept. A path within 1 % of the leg's lower bound
  /// ends the loop early. planMission's lazy rounds search once per leg and give the final tour's
  /// searched legs all of them.
  int searches = 3;
  double check_step = 0.02;  ///< m of base travel between checked poses
  double path_step = 0.1;    ///< m between the poses of BaseLeg::path
  /// m: the sampling region is the box of every endpoint grown by this much.
  double margin = 2.0;
  /// Region the search samples (x, y; m). Empty: the endpoints' box grown by margin.
  Eigen::AlignedBox2d bounds;
};

/// How a leg was found.
enum class LegStatus {
  kDirect,       ///< the obstacle-free curve is valid
  kPlanned,      ///< planned with RRTConnect and shortened (the fastest of the searches)
  kFailed,       ///< no valid path within the budgets
  kInvalidEnds,  ///< an endpoint is invalid with the robot in its transport configuration
};

/// "direct", "planned", "failed" or "invalid endpoint".
const char* toString(LegStatus s);

/// One base leg.
struct BaseLeg {
  LegStatus status = LegStatus::kFailed;
  std::vector<Pose2> waypoints;  ///< from, ..., to (curves of the motion model between them)
  std::vector<Pose2> path;       ///< sampled at <= path_step m (from and to included)
  /// s from the leg's start at which the base passes each pose of path (MotionModel::sampleTimed;
  /// 0 first, time_s last)
  std::vector<double> path_time_s;
  double length_m = 0.0;
  double time_s = 0.0;
  std::uint64_t samples = 0;  ///< random samples of the searches
  bool found() const { return status == LegStatus::kDirect || status == LegStatus::kPlanned; }
};

/// The leg @p leg reversed (b -> a) for a symmetric motion model.
BaseLeg reversed(const BaseLeg& leg);

/// Plans base legs for one robot in one environment: the robot in its transport configuration at
/// every checked pose (the validator's check), or, when the base model has a footprint
/// (robot::BaseFootprint), that prism against the validator's environment instead. Not thread-safe
/// (one per thread); deterministic: plan() gives the same leg for the same endpoints and seed
/// whatever ran before (samples drawn from placecover::Rng).
class BasePlanner {
 public:
  /// @param z height (m) and @p validator the check of the robot at every base pose
  /// @throws InvalidArgument as MotionModel, for a null validator or bad settings
  BasePlanner(std::shared_ptr<const constraints::StateValidator> validator,
              std::shared_ptr<const MotionModel> model, BasePlannerSettings settings, double z);
  ~BasePlanner();
  BasePlanner(const BasePlanner&) = delete;
  BasePlanner& operator=(const BasePlanner&) = delete;

  /// Plans a leg a -> b: the obstacle-free curve when valid, else the fastest of
  /// BasePlannerSettings::searches RRTConnect searches, each shortened.
  BaseLeg plan(const Pose2& a, const Pose2& b, std::uint64_t seed);
  /// True when the robot (transport configuration) is valid at pose @p p (with a footprint: the
  /// footprint touches no environment item, padded as the links are).
  bool validPose(const Pose2& p);
  /// True when every pose along the curve a -> b (check_step apart) is valid (a not checked).
  bool validMotion(const Pose2& a, const Pose2& b);
  /// The yaw check radius (m): the largest horizontal distance of the robot's geometry in its
  /// transport configuration (or of the footprint) from the base's z axis (yaw steps are
  /// check_step / radius).
  double radius() const;
  const MotionModel& model() const;

  struct Impl;  ///< OMPL internals (src/mission only)

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace placecover::mission
