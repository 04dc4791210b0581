#pragma once
/// @file
/// Static stability: the centre of mass projected on the base x-y plane must lie inside the
/// support polygon, at least RobotModel::stabilityMargin() from its boundary.

#include <Eigen/Core>
#include <vector>

#include "placecover/robot/robot_model.hpp"

namespace placecover::constraints {

/// Signed distance (m) from @p p to the boundary of the convex polygon @p polygon (vertices in
/// either winding order): positive inside, negative outside. A polygon of one or two points has
/// no inside (minus the distance to the point or segment); +infinity for an empty polygon.
double signedDistanceToPolygon(const std::vector<Eigen::Vector2d>& polygon,
                               const Eigen::Vector2d& p);

/// Signed distance (m) of the COM @p p_BC (base frame; z ignored) to the boundary of
/// model.supportPolygon(): positive inside. +infinity when the robot has no support polygon.
double stabilityMargin(const robot::RobotModel& model, const Eigen::Vector3d& p_BC);

/// True when stabilityMargin(model, p_BC) >= model.stabilityMargin() (always true without a
/// support polygon).
bool isStable(const robot::RobotModel& model, const Eigen::Vector3d& p_BC);

}  // namespace placecover::constraints
