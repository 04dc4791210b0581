#pragma once
/// @file
/// Inverse kinematics of the tool frame: damped least squares (Levenberg-Marquardt style adaptive
/// damping) with joint limits and seeded random restarts. Failure is a status, not an exception.

#include <functional>

#include "placecover/core/rng.hpp"
#include "placecover/robot/joint_space.hpp"
#include "placecover/robot/kinematics.hpp"

namespace placecover::robot {

/// What the tool has to achieve.
enum class IkTaskKind {
  kPosition,      ///< tool origin at p_BT
  kPositionAxis,  ///< tool origin at p_BT and tool axis within axis_tolerance of direction_B
  kPose,          ///< tool origin at p_BT and tool orientation R_BT
};

/// An IK target in the base frame.
struct IkTarget {
  IkTaskKind kind = IkTaskKind::kPosition;
  Eigen::Vector3d p_BT = Eigen::Vector3d::Zero();          ///< m
  Eigen::Vector3d direction_B = Eigen::Vector3d::UnitZ();  ///< unit, kPositionAxis
  double axis_tolerance = 0.0;                             ///< rad, kPositionAxis
  Eigen::Matrix3d R_BT = Eigen::Matrix3d::Identity();      ///< kPose
  /// > 0: the tool origin only has to reach the disc of this radius around p_BT in the plane
  /// through p_BT normal to disc_normal_B (the position error is the distance to the disc), m
  double disc_radius = 0.0;
  Eigen::Vector3d disc_normal_B = Eigen::Vector3d::UnitZ();  ///< unit, with disc_radius > 0
};

/// Solver settings (units: m, rad).
struct IkSettings {
  int max_iterations = 60;  ///< per attempt
  int max_attempts = 30;    ///< first from the seed, then random restarts
  double position_tolerance = 1e-4;
  double orientation_tolerance = 1e-3;
  double initial_damping = 1e-3;  ///< lambda^2 of the damped least squares step
  double max_step = 0.5;          ///< largest joint change per iteration (rad or m)
  /// Stall test, off at 0: an attempt gives up once its cost has fallen by less than
  /// stall_ratio over the last stall_window iterations (a target out of reach creeps towards a
  /// local minimum; the verified relation uses it, guard sampling does not).
  int stall_window = 0;
  double stall_ratio = 0.5;  ///< in (0, 1): the cost must fall below this fraction per window
  /// Continuous planning joints wrap (robot::JointSpace): a step across +-pi comes out on the
  /// other side (normalised to [-pi, pi]) instead of stopping at +-pi as at a joint limit.
  bool wrap_continuous = false;
};

/// Outcome of a solve.
enum class IkStatus { kSuccess, kNoConvergence, kRejected };

/// Result of a solve. q is the best configuration found (within limits) in every case.
struct IkResult {
  IkStatus status = IkStatus::kNoConvergence;
  Eigen::VectorXd q;
  double position_error = 0.0;     ///< m
  double orientation_error = 0.0;  ///< rad (axis excess over tolerance, or pose angle)
  int attempts = 0;
  int iterations = 0;
  bool ok() const { return status == IkStatus::kSuccess; }
};

/// IK solver with its own scratch: one per thread.
class IkSolver {
 public:
  /// @param model the robot (must outlive the solver)
  IkSolver(const RobotModel& model, IkSettings settings = {});

  /// Solves for @p target starting at @p seed, then from random configurations drawn from
  /// @p rng. @p accept (optional) can reject a converged solution (e.g. in collision); the
  /// solver then restarts. Uses @p data as FK scratch.
  IkResult solve(RobotData& data, const IkTarget& target, const Eigen::VectorXd& seed, Rng& rng,
                 const std::function<bool(const Eigen::VectorXd&)>& accept = {});

  const IkSettings& settings() const { return settings_; }

 private:
  bool attempt(RobotData& data, const IkTarget& target, Eigen::VectorXd& q, IkResult& r);
  int residual(const RobotData& data, const IkTarget& target, Eigen::VectorXd& e,
               Eigen::Matrix<double, 6, Eigen::Dynamic>& A, double& pos_err, double& ori_err);

  const RobotModel& model_;
  IkSettings settings_;
  JointSpace space_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> A_;
  Eigen::MatrixXd H_;
  Eigen::VectorXd g_, dq_, q_try_, e_, e_try_;
};

/// Draws a uniform random planning configuration within the limits.
void randomConfiguration(const RobotModel& model, Rng& rng, Eigen::VectorXd& q);

}  // namespace placecover::robot
