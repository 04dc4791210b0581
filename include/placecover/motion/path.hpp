#pragma once
/// @file
/// Joint-space paths (piecewise-linear in the planning joints) and dense checks along them:
/// validity by interpolation at a fixed joint step, joint-space and tool (workspace) length.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "placecover/constraints/state_validator.hpp"
#include "placecover/robot/kinematics.hpp"
#include "placecover/robot/robot_model.hpp"

namespace placecover::motion {

/// A joint-space path: waypoints (planning values, rad or m) joined by straight segments.
using JointPath = std::vector<Eigen::VectorXd>;

/// Number of equal sub-steps a segment a -> b is cut into so that no joint moves more than
/// @p step between consecutive samples: max(1, ceil(|b - a|_inf / step)).
/// @throws InvalidArgument when @p step <= 0 or the sizes differ
int segmentSteps(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double step);

/// True when every dense sample of the segment @p a -> @p b after @p a is valid: the states
/// a + (s / k)(b - a) for s = 1..k, k = segmentSteps(a, b, step), the last one being @p b
/// exactly; @p a itself is not checked. Checks in bisection order (coarse to fine) so a
/// blocked segment fails early. @p scratch is resized to the configuration size if needed.
/// @throws InvalidArgument when @p step <= 0 or the sizes differ from the robot's
bool validateSegment(const constraints::StateValidator& validator, constraints::ValidatorData& data,
                     const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                     const Eigen::Isometry3d& X_WB, double step, Eigen::VectorXd& scratch);

/// True when every waypoint and every interpolated configuration on every segment is valid
/// (StateValidator::check == kValid) with the base at @p X_WB. Segments are sampled at
/// segmentSteps(a, b, step) equal sub-steps, so no joint moves more than @p step (rad or m)
/// between two checked configurations. An empty path is valid.
/// @throws InvalidArgument when @p step <= 0 or a waypoint has the wrong size
bool validatePath(const constraints::StateValidator& validator, constraints::ValidatorData& data,
                  const JointPath& path, const Eigen::Isometry3d& X_WB, double step);

/// Index of the first invalid sample along @p path at @p step, counted over the densely
/// interpolated sequence (waypoint 0 is sample 0); -1 when the whole path is valid. Same
/// sampling as validatePath.
long firstInvalidSample(const constraints::StateValidator& validator,
                        constraints::ValidatorData& data, const JointPath& path,
                        const Eigen::Isometry3d& X_WB, double step);

/// Length (m) of the tool-origin curve along @p path: tool FK (robot::toolForwardKinematics) at
/// the same dense samples as validatePath, summing |p_BT(i+1) - p_BT(i)|. Independent of the
/// base pose. 0 for fewer than two waypoints.
/// @throws InvalidArgument when @p step <= 0 or a waypoint has the wrong size
double toolPathLength(const robot::RobotModel& model, robot::RobotData& data, const JointPath& path,
                      double step);

/// Euclidean joint-space length of @p path: sum of |q(i+1) - q(i)|_2 (mixed rad / m).
double jointPathLength(const JointPath& path);

}  // namespace placecover::motion
