#pragma once
/// @file
/// The timing step after planning (issue 23): every partial solution's joint trajectory timed
/// with the time-optimal parameterisation (motion/time_parameterization.hpp), its blends
/// re-validated with the state validator at the partial's base pose.

#include "placecover/constraints/state_validator.hpp"
#include "placecover/coverage/coverage_types.hpp"
#include "placecover/motion/time_parameterization.hpp"
#include "placecover/placement/combined_planner.hpp"

namespace placecover::pipeline {

/// How the trajectories are timed.
struct TimingStepSettings {
  double blend_deviation = 0.05;  ///< rad or m, the same for every planning joint (0: stops)
  double check_step = 0.01;       ///< rad or m between re-validated blend states
  /// false (`guard_pass: stop`): every guard is passed exactly (a stop at a corner). true
  /// (`guard_pass: blend`): a guard gets a blend when the blend keeps its coverage
  /// (guardBlendKeepsCoverage), else it shrinks, down to the exact stop.
  bool blend_guards = false;
  double coverage_radius = 0.1;  ///< m, delta (blend_guards)
  double standoff = 0.0;         ///< m, tool focus = tool origin + standoff * tool axis
  /// The plan wrapped the continuous planning joints (algorithm.continuous_joints: wrap): their
  /// trajectories are unwrapped, and the timing records them as continuous.
  bool wrap_continuous = false;
  /// s: every timed trajectory is sampled at this step (t = 0, dt, 2 dt, ..., the end: the
  /// samples `placecover export --dt` writes) and each sample checked with the validator
  /// (PartialSolution::sample_check); 0: no check.
  double sample_dt = 0.0;
  /// With sample_dt: invalid samples are repaired, and the trajectory timed and checked again
  /// (at most kMaxRepairTimings timings): a sample on a blend halves that blend's deviation
  /// (below check_step / 8: a stop); a sample on a straight segment (the planned path itself
  /// invalid between the edge planner's checks) gets a detour: the segment's invalid stretch,
  /// widened by check_step on each side, is replaced by two segments through a point beside
  /// its middle, both valid at check_step / 16 (deterministic candidates, no random draws).
  /// The trajectory then has more waypoints (waypoint_guard -1); path_length_m grows by the
  /// detour's tool path. Off: the invalid samples are only counted (mode paper).
  bool repair = false;
};

/// Most parameterisations of one trajectory by the repair of its invalid samples.
inline constexpr int kMaxRepairTimings = 12;

/// Fraction of coverage_radius a blend at a guard keeps in hand: each point must come within
/// (1 - kGuardBlendMargin) delta of the focus at a checked state of the blend, so that the
/// timed trajectory sampled at 1 kHz or finer still passes within delta of it.
inline constexpr double kGuardBlendMargin = 0.01;

/// The plan's coverage assignment: per guard of @p plan, the points of plan.covered whose
/// nearest guard focus (among the guards covering them; ties: the lower guard index) is its.
std::vector<std::vector<int>> guardAssignment(const coverage::CoveragePlan& plan,
                                              const coverage::TargetPoints& targets);

/// True when every point of @p points comes within (1 - kGuardBlendMargin) @p coverage_radius
/// of the tool focus (base pose @p X_WB, @p standoff) at one of @p states at least.
bool guardBlendKeepsCoverage(const robot::RobotModel& model, robot::RobotData& data,
                             const Eigen::Isometry3d& X_WB, double coverage_radius, double standoff,
                             const std::vector<Eigen::VectorXd>& states,
                             const std::vector<int>& points, const coverage::TargetPoints& targets);

/// Times plan.trajectory of every partial solution of @p solution within @p limits (sets
/// PartialSolution::timing and Solution::timing_s). Each blend's states are checked with
/// @p validator at the partial's base pose; an invalid blend shrinks, down to a stop at its
/// waypoint. limits.continuous records the joints that wrapped in the plan (with
/// settings.wrap_continuous the continuous planning joints, else none): the planned
/// trajectories are already unwrapped with segments shorter than pi on them, so the
/// parameteriser's unwrapping leaves the validated path as it is; with `bounded` the continuous
/// joints were planned as revolute joints inside [-pi, pi] and are timed as such (unwrapping
/// would leave the validated path). Deterministic; partials in parallel.
/// With settings.blend_guards, @p targets (the plan's target points) must be given.
/// @throws InvalidArgument for blend_guards without targets
void timeSolution(placement::Solution& solution, const constraints::StateValidator& validator,
                  motion::TimingLimits limits, const TimingStepSettings& settings,
                  const coverage::TargetPoints* targets = nullptr);

/// The target points the tool focus passes within @p coverage_radius of along the timed
/// trajectory of @p part (motion::retime of its record), sampled every @p dt s and at every
/// waypoint time: the coverage recomputed from the timed path (ascending ids).
std::vector<int> timedCoverage(const placement::PartialSolution& part,
                               const robot::RobotModel& model,
                               const coverage::TargetPoints& targets, double coverage_radius,
                               double standoff, double dt);

/// |qd_j| / v_j along a timed trajectory (the report's speed chart).
struct SpeedRatios {
  std::vector<double> t;                   ///< s, evenly spaced, first 0 and last the duration
  std::vector<std::vector<double>> ratio;  ///< [joint][sample]
};

/// The trajectory @p timing records along @p waypoints (motion::retime), sampled at
/// @p samples + 1 evenly spaced times. @throws InvalidArgument as motion::retime
SpeedRatios speedRatios(const std::vector<Eigen::VectorXd>& waypoints,
                        const motion::TrajectoryTiming& timing, int samples = 400);

}  // namespace placecover::pipeline
