#pragma once
/// @file
/// `placecover export` and `pc.export`: the timed trajectory of a partial solution as solution.json
/// stores it (`trajectory.timing`, docs/solution-format.md), rebuilt with
/// motion::timeParameterize (or the trapezoidal baseline) and sampled at a fixed step.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "placecover/motion/time_parameterization.hpp"

namespace placecover::pipeline {

/// One partial solution's stored trajectory.
struct StoredTrajectory {
  int index = 0;                                           ///< partial_solutions[].index
  int pose_index = -1;                                     ///< row of candidate_poses
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  ///< the base pose
  std::vector<Eigen::VectorXd> waypoints;                  ///< planning configurations
  std::string method;                                      ///< "totg" | "trapezoidal"
  double duration_s = 0.0;
  std::vector<double> blend_deviation;  ///< per waypoint (totg)
  Eigen::VectorXd max_velocity;         ///< per joint, already scaled
  Eigen::VectorXd max_acceleration;
  std::vector<bool> continuous;
};

/// A trajectory sampled at t = 0, dt, 2 dt, ... and exactly at its end (strictly increasing
/// times; the first and the last sample at rest: velocities and accelerations exactly 0).
struct SampledTrajectory {
  int index = 0;
  int pose_index = -1;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  double duration_s = 0.0;
  std::vector<double> t;
  std::vector<Eigen::VectorXd> q, qd, qdd;
};

/// The timing record of @p stored (what motion::retime rebuilds the trajectory from).
motion::TrajectoryTiming timingOf(const StoredTrajectory& stored);

/// Rebuilds @p stored and samples it every @p dt.
/// @throws InvalidArgument when dt is outside [limits::kMinExportStep, limits::kMaxExportStep],
/// the samples would be more than limits::kMaxExportSamples, the method is unknown, or the
/// rebuilt duration differs from the stored one (a file edited by hand, or written by another
/// parameteriser)
SampledTrajectory sampleStoredTrajectory(const StoredTrajectory& stored, double dt);

/// sampleStoredTrajectory of each; an error starts "key 'partial_solutions[I].trajectory.timing':"
/// (the caller adds the file).
std::vector<SampledTrajectory> sampleStoredTrajectories(const std::vector<StoredTrajectory>& stored,
                                                        double dt);

/// One base leg of solution.json's `mission.legs` (docs/solution-format.md), as stored.
struct StoredLeg {
  int index = 0;                      ///< mission.legs[] index (driving order)
  int from = -1;                      ///< partial solution index, -1: mission.start
  int to = -1;                        ///< partial solution index, -1: mission.start (return)
  std::string motion;                 ///< holonomic | diff_drive | car
  std::string status;                 ///< direct | planned | failed | invalid endpoint
  double z = 0.0;                     ///< height of the base frame (m): the placements'
  std::vector<Eigen::Vector3d> path;  ///< [x, y, yaw] (m, m, rad), world
  std::vector<double> path_time_s;    ///< s from the leg's start, one per path pose
  double length_m = 0.0;
  double time_s = 0.0;
  /// The leg has a path (status direct or planned).
  bool found() const { return status == "direct" || status == "planned"; }
};

/// A base leg sampled at t = 0, dt, 2 dt, ... and exactly at its end (strictly increasing times
/// in whole nanoseconds; first pose = the leg's start, last = its end).
struct SampledLeg {
  int index = 0;
  int from = -1;
  int to = -1;
  std::string motion;
  double length_m = 0.0;
  double duration_s = 0.0;
  std::vector<double> t;
  std::vector<Eigen::Isometry3d> X_WB;  ///< base poses (world)
};

/// Samples @p leg (found) every @p dt along its path by its path times: x, y and yaw (the short
/// way) linear in time between two stored poses, which are at most 0.1 m and 0.1 rad apart.
/// @throws InvalidArgument for a step outside [limits::kMinExportStep, limits::kMaxExportStep] or
/// more than limits::kMaxExportSamples samples
SampledLeg sampleStoredLeg(const StoredLeg& leg, double dt);

/// sampleStoredLeg of each found leg, in order; @p left_out (optional) gets one line per leg
/// without a path ("leg 2 (partial 1 -> partial 3): status failed, no path: left out").
std::vector<SampledLeg> sampleStoredLegs(const std::vector<StoredLeg>& legs, double dt,
                                         std::vector<std::string>* left_out = nullptr);

}  // namespace placecover::pipeline
