#pragma once
/// @file
/// Time parameterisation of joint paths (issue 23): a time-optimal path-following trajectory
/// within per-joint velocity and acceleration limits (phase plane, after Kunz & Stilman, RSS
/// 2012), with circular blends of bounded deviation at interior waypoints and exact stops where a
/// blend is impossible, plus the stop-at-every-waypoint trapezoidal baseline.
///
/// Contract shared by the planner, `placecover export` and Python:
/// - The geometry of a timed path is fully defined by its waypoints and the blend deviation used
///   at each waypoint (`TimedPath::blendDeviations()`); `timeParameterize(waypoints, limits,
///   {deviations fixed})` without a validator rebuilds the identical trajectory. solution.json
///   stores those deviations and the limits, so the export needs no robot or validator.
/// - Continuous joints (`TimingLimits::continuous`) are unwrapped before timing: each waypoint
///   is moved by a multiple of 2 pi to within pi of the previous one, so the sampled positions
///   may leave (-pi, pi]; the waypoints given stay as they are.
/// - Times are seconds from the start of the path; the trajectory starts and ends at rest.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "placecover/robot/robot_model.hpp"

namespace placecover::motion {

/// Per-joint limits of the planning joints (rad or m per s, per s^2), already scaled.
struct TimingLimits {
  Eigen::VectorXd max_velocity;      ///< > 0 each
  Eigen::VectorXd max_acceleration;  ///< > 0 each
  std::vector<bool> continuous;      ///< per joint (empty: none)
};

/// Checks a blended piece of the path: the dense states of one circular blend (already spaced at
/// no more than the edge check step). Returns false when any state is invalid; the blend then
/// shrinks (down to an exact stop at the waypoint).
using BlendCheck = std::function<bool(const std::vector<Eigen::VectorXd>& states)>;

/// Checks a blend at a waypoint marked exact (TimingOptions::exact): the waypoint's index (the
/// first of equal consecutive waypoints) and the blend's dense states (as BlendCheck's). Returns
/// true when the blend may replace the exact pass (for instance: the coverage that happens at the
/// waypoint is kept).
using ExactBlendCheck =
    std::function<bool(std::size_t waypoint, const std::vector<Eigen::VectorXd>& states)>;

/// How to parameterise.
struct TimingOptions {
  /// Largest distance per joint (rad or m) a blend may pass from its waypoint (each joint's
  /// component of the offset from the waypoint to the blend's middle, the path point nearest
  /// it; the blend also stays within half of each adjacent segment); one value per joint, or
  /// empty for no blends (stop at every waypoint that is a corner). Collinear waypoints need
  /// neither a blend nor a stop; a reversal always stops.
  Eigen::VectorXd max_deviation;
  /// When non-empty: the blend deviation to use at each waypoint (size = waypoints; the
  /// Euclidean joint-space distance from the waypoint to the blend's middle, as
  /// TimedPath::blendDeviations() reports it), 0 = stop; overrides max_deviation and skips
  /// shrinking (used to rebuild a stored trajectory).
  std::vector<double> fixed_deviations;
  /// Waypoints the trajectory must pass exactly: no blend there (a stop at a corner) unless
  /// exact_check accepts one. The planner marks the guards, where the coverage happens.
  /// Size = waypoints, or empty for none.
  std::vector<bool> exact;
  /// Optional: an exact waypoint gets a blend after all when this accepts it (and check does);
  /// a rejected blend shrinks as one check rejects, down to the exact stop. Unset: exact
  /// waypoints are never blended.
  ExactBlendCheck exact_check;
  /// Optional: the largest blend deviation at each waypoint (size = waypoints; Euclidean, as
  /// TimedPath::blendDeviations() reports it; 0 = no blend there), on top of max_deviation;
  /// equal consecutive waypoints take the smallest of theirs. Empty: no cap. The timing step
  /// uses it to shrink a blend whose timed samples were found invalid (pipeline/timing.hpp).
  std::vector<double> max_blend;
  BlendCheck check;                ///< optional re-validation of each blend
  double check_step = 0.01;        ///< rad or m between checked blend states
  double integration_step = 1e-3;  ///< s, phase-plane integration step
};

/// One sample of a timed trajectory.
struct TimedState {
  double t = 0.0;       ///< s
  Eigen::VectorXd q;    ///< positions (continuous joints unwrapped)
  Eigen::VectorXd qd;   ///< velocities
  Eigen::VectorXd qdd;  ///< accelerations
};

/// A timed trajectory along a joint path (immutable once built).
class TimedPath {
 public:
  virtual ~TimedPath() = default;
  virtual double duration() const = 0;                             ///< s
  virtual TimedState sample(double t) const = 0;                   ///< clamped to [0, duration]
  virtual const std::vector<double>& waypointTimes() const = 0;    ///< time nearest each waypoint
  virtual const std::vector<double>& blendDeviations() const = 0;  ///< used at each waypoint
  virtual std::string method() const = 0;                          ///< "totg" or "trapezoidal"
  /// Samples at t = 0, dt, 2 dt, ..., and exactly at duration() (dt > 0).
  std::vector<TimedState> sampleEvery(double dt) const;
};

/// Time-optimal parameterisation (phase plane, blends, exact stops). The time law is computed on
/// a grid of path intervals of constant path acceleration (about integration_step long at the
/// top path speed): a backward pass gives the largest path speed from which the end is still
/// reachable (the envelope of the backward integrations from every switching point), a forward
/// pass from rest takes the largest feasible acceleration under it; every limit holds at both
/// ends of every interval. When check is set, each blend's states are checked in waypoint
/// order; a rejected blend's deviation is halved (four times at most), then it becomes a stop.
/// @throws InvalidArgument on sizes that differ, non-finite values or limits <= 0
std::unique_ptr<TimedPath> timeParameterize(const std::vector<Eigen::VectorXd>& waypoints,
                                            const TimingLimits& limits,
                                            const TimingOptions& options = {});

/// The baseline: a synchronised trapezoidal (or triangular) profile per segment, stopping at
/// every waypoint.
std::unique_ptr<TimedPath> trapezoidalStops(const std::vector<Eigen::VectorXd>& waypoints,
                                            const TimingLimits& limits);

/// The planning joints' limits of @p model: velocity from the URDF `<limit velocity>` (or robot
/// config `joint_limits`), acceleration from robot config `joint_limits` (MoveIt
/// joint_limits.yaml format), both times the model's velocity / acceleration scale; coupled and
/// mimic joints' limits hold through their coupling coefficients; continuous joints flagged.
/// @throws InvalidArgument naming the first planning joint without a usable limit
TimingLimits limitsOf(const robot::RobotModel& model);

/// What solution.json keeps of a timed path (`trajectory.timing`): with the waypoints, enough to
/// rebuild it (retime) without a robot or a validator.
struct TrajectoryTiming {
  std::string method;                   ///< "totg" or "trapezoidal"; empty: not timed
  double duration_s = 0.0;              ///< TimedPath::duration()
  std::vector<double> waypoint_time_s;  ///< TimedPath::waypointTimes()
  std::vector<double> blend_deviation;  ///< TimedPath::blendDeviations()
  TimingLimits limits;                  ///< the limits it was timed with
};

/// The record of @p path timed with @p limits.
TrajectoryTiming timingOf(const TimedPath& path, const TimingLimits& limits);

/// Rebuilds the trajectory @p timing records along @p waypoints (the waypoints it was timed
/// along): method "totg" with the recorded deviations fixed (default integration step, as the
/// planner uses), "trapezoidal" as trapezoidalStops.
/// @throws InvalidArgument for an unknown method or sizes that differ
std::unique_ptr<TimedPath> retime(const std::vector<Eigen::VectorXd>& waypoints,
                                  const TrajectoryTiming& timing);

/// The lower bound sum over segments of max_j |dq_j| / v_j (s).
double velocityLowerBound(const std::vector<Eigen::VectorXd>& waypoints,
                          const TimingLimits& limits);

}  // namespace placecover::motion
