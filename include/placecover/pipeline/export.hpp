#pragma once
/// @file
/// `placecover export` and `pc.export`: the timed trajectory of a partial solution as solution.json
/// stores it (`trajectory.timing`, docs/solution-format.md), rebuilt with
/// motion::timeParameterize (or the trapezoidal baseline) and sampled at a fixed step.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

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

}  // namespace placecover::pipeline
