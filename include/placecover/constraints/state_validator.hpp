#pragma once
/// @file
/// The one state validator shared by IK guard sampling and motion planning: joint limits,
/// task orientation, static stability, self-collision, environment collision (cheapest first).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>

#include "placecover/collision/collision.hpp"
#include "placecover/collision/collision_model.hpp"
#include "placecover/robot/kinematics.hpp"
#include "placecover/robot/robot_model.hpp"

namespace placecover::constraints {

/// Outcome of StateValidator::check (the first violated constraint).
enum class Validity {
  kValid,                 ///< every enabled constraint holds
  kJointLimits,           ///< a planning value or a coupled/locked value is out of its limits
  kSelfCollision,         ///< two checked robot links intersect
  kEnvironmentCollision,  ///< a robot link intersects the environment
  kUnstable,              ///< COM projection outside the shrunk support polygon
  kOrientation,           ///< tool axis outside the orientation cone
  /// a robot link is closer than the clearance to the environment (its padded shape touches,
  /// or the exact check of environment_clearance failed)
  kClearance,
};

/// Lower-case name of @p v ("valid", "joint limits", "self collision", ...).
const char* toString(Validity v);

/// Task orientation constraint: the tool axis (RobotModel::tool().axis_T) expressed in the base
/// frame must lie within @p tolerance of @p direction_B.
struct OrientationConstraint {
  bool enabled = false;                                     ///< off by default
  Eigen::Vector3d direction_B = -Eigen::Vector3d::UnitZ();  ///< non-zero, base frame
  double tolerance = 0.1;                                   ///< rad, in [0, pi]
};

/// What the validator checks (plain data).
struct ValidatorSettings {
  bool check_joint_limits = true;  ///< planning limits and coupled/locked URDF limits
  double limit_tolerance = 1e-9;   ///< rad or m
  bool check_self = true;          ///< self-collision (needs a CollisionModel)
  bool check_environment = true;   ///< environment collision (needs a CollisionModel)
  bool check_stability = true;     ///< skipped without a support polygon or mass
  /// m, finite, >= 0: with check_environment, every unpadded robot shape checked against the
  /// environment must be at least this far from it, checked exactly by FCL distance queries
  /// (slow: the planner keeps `task.clearance` by padding the collision model instead,
  /// collision::PaddingSettings, and leaves this 0). 0 (default): no distance query.
  double environment_clearance = 0.0;
  OrientationConstraint orientation;  ///< task orientation (off by default)
};

class StateValidator;

/// Per-thread scratch of the validator.
struct ValidatorData {
  /// Allocates everything StateValidator::check needs.
  explicit ValidatorData(const StateValidator& validator);

  robot::RobotData robot;  ///< FK results of the last check (link and tool poses)
  collision::CollisionData collision;
};

/// Validity of configurations of one robot in one collision model. Immutable and cheap to build
/// (it shares the models): make another one for other settings (e.g. another orientation).
class StateValidator {
 public:
  /// @param robot the robot (not null)
  /// @param collision may be null only when check_self and check_environment are false
  /// @throws InvalidArgument for a null robot, a missing collision model, a collision model of
  /// another robot, a zero orientation direction or a negative or non-finite clearance
  StateValidator(std::shared_ptr<const robot::RobotModel> robot,
                 std::shared_ptr<const collision::CollisionModel> collision,
                 ValidatorSettings settings = {});

  /// Checks planning configuration @p q with the base at @p X_WB (world frame). Order: joint
  /// limits, orientation, stability, self-collision, environment collision, environment
  /// clearance (only when environment_clearance > 0). Leaves the FK of
  /// @p q in data.robot (when the limits hold). Fills @p report (optional) on a collision.
  /// @throws InvalidArgument when q has the wrong size
  Validity check(ValidatorData& data, const Eigen::VectorXd& q, const Eigen::Isometry3d& X_WB,
                 collision::CollisionReport* report = nullptr) const;

  /// check(...) == Validity::kValid.
  bool isValid(ValidatorData& data, const Eigen::VectorXd& q, const Eigen::Isometry3d& X_WB) const {
    return check(data, q, X_WB) == Validity::kValid;
  }

  /// True when @p q (planning values) and its coupled/locked full values are within limits.
  bool withinLimits(const Eigen::VectorXd& q, Eigen::VectorXd& q_full_scratch) const;

  /// The robot.
  const robot::RobotModel& robot() const { return *robot_; }
  /// The robot, shared.
  const std::shared_ptr<const robot::RobotModel>& robotPtr() const { return robot_; }
  /// The collision model (may be null when collision checks are off).
  const std::shared_ptr<const collision::CollisionModel>& collisionPtr() const {
    return collision_;
  }
  /// The settings the validator was built with.
  const ValidatorSettings& settings() const { return settings_; }

 private:
  std::shared_ptr<const robot::RobotModel> robot_;
  std::shared_ptr<const collision::CollisionModel> collision_;
  ValidatorSettings settings_;
  Eigen::Vector3d direction_B_ = Eigen::Vector3d::Zero();  ///< normalised direction
  bool check_stability_ = false;
};

}  // namespace placecover::constraints
