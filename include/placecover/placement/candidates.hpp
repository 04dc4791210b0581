#pragma once
/// @file
/// The finite set G of candidate base poses.

#include <Eigen/Geometry>
#include <vector>

#include "placecover/constraints/state_validator.hpp"

namespace placecover::placement {

/// A rectangular ground region sampled on a grid.
struct GroundRegion {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();  ///< m, world x-y
  Eigen::Vector2d max = Eigen::Vector2d::Zero();  ///< m
  double spacing = 1.0;     ///< m between grid points (points at min + k * spacing <= max)
  int yaw_count = 8;        ///< yaw angles per point, evenly spaced in [0, 2 pi)
  double yaw_offset = 0.0;  ///< rad added to every yaw
};

/// Grid poses of every region, in region/x/y/yaw order.
std::vector<Eigen::Isometry3d> gridPoses(const std::vector<GroundRegion>& regions);

/// Keeps the poses where the robot in its transport configuration is valid (no environment
/// collision, no self collision); in parallel, order kept.
std::vector<Eigen::Isometry3d> filterByTransport(const constraints::StateValidator& validator,
                                                 const std::vector<Eigen::Isometry3d>& poses);

}  // namespace placecover::placement
