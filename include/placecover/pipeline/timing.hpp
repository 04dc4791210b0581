#pragma once
/// @file
/// The timing step after planning (issue 23): every partial solution's joint trajectory timed
/// with the time-optimal parameterisation (motion/time_parameterization.hpp), its blends
/// re-validated with the state validator at the partial's base pose.

#include "placecover/constraints/state_validator.hpp"
#include "placecover/motion/time_parameterization.hpp"
#include "placecover/placement/combined_planner.hpp"

namespace placecover::pipeline {

/// How the trajectories are timed.
struct TimingStepSettings {
  double blend_deviation = 0.05;  ///< rad or m, the same for every planning joint (0: stops)
  double check_step = 0.01;       ///< rad or m between re-validated blend states
};

/// Times plan.trajectory of every partial solution of @p solution within @p limits (sets
/// PartialSolution::timing and Solution::timing_s). Each blend's states are checked with
/// @p validator at the partial's base pose; an invalid blend shrinks, down to a stop at its
/// waypoint. The planner plans continuous joints as revolute joints on their limits, so the
/// trajectories are timed along the planned path (limits.continuous is recorded as false: no
/// unwrapping, which would leave the validated path). Deterministic; partials in parallel.
void timeSolution(placement::Solution& solution, const constraints::StateValidator& validator,
                  motion::TimingLimits limits, const TimingStepSettings& settings);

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
