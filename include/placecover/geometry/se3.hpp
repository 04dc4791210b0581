#pragma once
/// @file
/// SE(3) helpers on Eigen. Poses are Eigen::Isometry3d named X_AB (pose of frame B in frame A).

#include <Eigen/Geometry>

namespace placecover::geometry {

/// Rotation from URDF roll-pitch-yaw (fixed axes X, then Y, then Z): R = Rz(yaw) Ry(pitch)
/// Rx(roll).
Eigen::Matrix3d rotationFromRpy(double roll, double pitch, double yaw);
/// Roll-pitch-yaw of @p R (inverse of rotationFromRpy away from pitch = +-pi/2).
Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& R);
/// Pose from translation @p xyz (m) and URDF rpy (rad).
Eigen::Isometry3d poseFromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy);
/// Planar base pose: translation (x, y, 0) and rotation yaw about +z.
Eigen::Isometry3d planarPose(double x, double y, double yaw);
/// Angle (rad) between two non-zero vectors, in [0, pi].
double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace placecover::geometry
