#include "placecover/constraints/state_validator.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "placecover/constraints/stability.hpp"
#include "placecover/core/error.hpp"
#include "placecover/geometry/se3.hpp"

namespace placecover::constraints {

const char* toString(Validity v) {
  switch (v) {
    case Validity::kValid:
      return "valid";
    case Validity::kJointLimits:
      return "joint limits";
    case Validity::kSelfCollision:
      return "self collision";
    case Validity::kEnvironmentCollision:
      return "environment collision";
    case Validity::kUnstable:
      return "unstable";
    case Validity::kOrientation:
      return "orientation";
    case Validity::kClearance:
      return "clearance";
  }
  return "unknown";
}

ValidatorData::ValidatorData(const StateValidator& validator)
    : robot(validator.robot()),
      collision(validator.collisionPtr() ? collision::CollisionData(*validator.collisionPtr())
                                         : collision::CollisionData()) {}

StateValidator::StateValidator(std::shared_ptr<const robot::RobotModel> robot,
                               std::shared_ptr<const collision::CollisionModel> collision,
                               ValidatorSettings settings)
    : robot_(std::move(robot)), collision_(std::move(collision)), settings_(std::move(settings)) {
  if (!robot_) throw InvalidArgument("StateValidator: robot model is null");
  if (!collision_ && (settings_.check_self || settings_.check_environment)) {
    throw InvalidArgument(
        "StateValidator: check_self/check_environment need a CollisionModel, got null");
  }
  if (collision_ && collision_->robotPtr() != robot_ &&
      collision_->robot().hash() != robot_->hash()) {
    throw InvalidArgument("StateValidator: the CollisionModel is for robot '" +
                          collision_->robot().name() + "', not '" + robot_->name() + "'");
  }
  if (!(settings_.environment_clearance >= 0.0) ||
      !std::isfinite(settings_.environment_clearance)) {
    throw InvalidArgument("StateValidator: expected a finite environment_clearance >= 0, got " +
                          std::to_string(settings_.environment_clearance));
  }
  const OrientationConstraint& o = settings_.orientation;
  if (o.enabled) {
    if (!(o.direction_B.norm() > 0.0)) {
      throw InvalidArgument("StateValidator: orientation direction_B must be non-zero");
    }
    if (!(o.tolerance >= 0.0)) {
      throw InvalidArgument("StateValidator: expected orientation tolerance >= 0, got " +
                            std::to_string(o.tolerance));
    }
    direction_B_ = o.direction_B.normalized();
  }
  // A massless robot (no URDF inertials) has no centre of mass to check.
  check_stability_ =
      settings_.check_stability && !robot_->supportPolygon().empty() && robot_->totalMass() > 0.0;
}

bool StateValidator::withinLimits(const Eigen::VectorXd& q, Eigen::VectorXd& q_full) const {
  const double tol = settings_.limit_tolerance;
  if (!robot_->withinLimits(q, tol)) return false;
  robot_->expand(q, q_full);
  const Eigen::VectorXd& lo = robot_->dofLower();
  const Eigen::VectorXd& hi = robot_->dofUpper();
  for (Eigen::Index d = 0; d < q_full.size(); ++d) {
    const robot::Joint& j =
        robot_->joints()[static_cast<std::size_t>(robot_->dofJoint(static_cast<int>(d)))];
    if (j.type == robot::JointType::kContinuous) continue;
    if (q_full[d] < lo[d] - tol || q_full[d] > hi[d] + tol) return false;
  }
  return true;
}

Validity StateValidator::check(ValidatorData& data, const Eigen::VectorXd& q,
                               const Eigen::Isometry3d& X_WB,
                               collision::CollisionReport* report) const {
  if (q.size() != robot_->numPlanning()) {
    throw InvalidArgument("StateValidator::check: expected q of size " +
                          std::to_string(robot_->numPlanning()) + ", got " +
                          std::to_string(q.size()));
  }
  if (settings_.check_joint_limits && !withinLimits(q, data.robot.q_full)) {
    return Validity::kJointLimits;
  }
  robot::forwardKinematics(*robot_, data.robot, q);
  const OrientationConstraint& o = settings_.orientation;
  if (o.enabled) {
    const Eigen::Vector3d axis_B = data.robot.X_BT.linear() * robot_->tool().axis_T;
    if (geometry::angleBetween(axis_B, direction_B_) > o.tolerance) return Validity::kOrientation;
  }
  if (check_stability_ && !isStable(*robot_, robot::centerOfMass(*robot_, data.robot))) {
    return Validity::kUnstable;
  }
  if (settings_.check_self &&
      collision::selfCollision(*collision_, data.collision, data.robot, report)) {
    return Validity::kSelfCollision;
  }
  if (settings_.check_environment) {
    switch (collision::environmentContact(*collision_, data.collision, data.robot, X_WB, report)) {
      case collision::EnvironmentContact::kNone:
        break;
      case collision::EnvironmentContact::kContact:
        return Validity::kEnvironmentCollision;
      case collision::EnvironmentContact::kPadding:
        return Validity::kClearance;
    }
  }
  if (settings_.check_environment && settings_.environment_clearance > 0.0 &&
      collision::environmentWithin(*collision_, data.collision, data.robot, X_WB,
                                   settings_.environment_clearance, report)) {
    return Validity::kClearance;
  }
  return Validity::kValid;
}

}  // namespace placecover::constraints
