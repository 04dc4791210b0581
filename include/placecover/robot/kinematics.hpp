#pragma once
/// @file
/// Forward kinematics, tool Jacobian, manipulability and centre of mass (Model/Data split: the
/// model is const, all scratch lives in RobotData; no heap allocation after RobotData is built).

#include <vector>

#include "placecover/robot/robot_model.hpp"

namespace placecover::robot {

/// Per-thread scratch and results of the kinematics algorithms for one RobotModel.
struct RobotData {
  /// Allocates every buffer for @p model.
  explicit RobotData(const RobotModel& model);

  Eigen::VectorXd q_full;               ///< full joint vector of the last FK call
  std::vector<Eigen::Isometry3d> X_BL;  ///< link poses in the base frame (all-link FK)
  Eigen::Isometry3d X_BT = Eigen::Isometry3d::Identity();  ///< tool pose in the base frame
  Eigen::Matrix<double, 6, Eigen::Dynamic> J;       ///< tool Jacobian [v; w], planning columns
  Eigen::Matrix<double, 6, Eigen::Dynamic> J_full;  ///< tool Jacobian over full dofs
  std::vector<Eigen::Isometry3d> X_BJ;  ///< joint frames (after motion) along the tool chain
};

/// Computes every link pose (data.X_BL) and the tool pose (data.X_BT) for planning config @p q.
void forwardKinematics(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q);

/// Computes only the tool pose data.X_BT (walks the root -> tool chain; cheaper than all links).
void toolForwardKinematics(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q);

/// Tool pose and geometric tool Jacobian in the base frame (reference point: tool origin; rows
/// linear then angular), coupled joints folded into the planning columns. Fills X_BT, J, J_full.
void toolJacobian(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q);

/// Which part of the Jacobian the manipulability measures.
enum class ManipulabilityKind { kTranslation, kRotation, kFull };

/// Settings of the manipulability quality (defaults as in Simox's PoseQualityManipulability).
struct ManipulabilitySettings {
  ManipulabilityKind kind = ManipulabilityKind::kTranslation;
  double rotation_weight = 0.15;  ///< scale of the angular rows for kFull (m per rad)
  bool penalize_joint_limits = true;
  double joint_limit_k = 50.0;  ///< steepness of the joint-limit penalty
  /// Continuous planning joints have no stops and are left out of the penalty (the maps of
  /// `algorithm.continuous_joints: wrap`); false: their one period [-pi, pi] counts as limits, as
  /// for a revolute joint (Simox; the maps of `bounded`, mode paper).
  bool continuous_free = false;
};

/// Yoshikawa manipulability of data.J (call toolJacobian first): the product of the singular
/// values of the selected rows J_w, i.e. sqrt(det(J_w J_w^T)) (or sqrt(det(J_w^T J_w)) when there
/// are fewer joints than rows, as for a planar arm). Times the
/// joint-limit penalty 1 - exp(-k * prod_i (q_i - l_i)(u_i - q_i) / (u_i - l_i)^2) when enabled.
double manipulability(const RobotModel& model, const RobotData& data, const Eigen::VectorXd& q,
                      const ManipulabilitySettings& settings = {});

/// The joint-limit penalty factor alone, in [0, 1] (1 far from limits, 0 at a limit); with
/// @p continuous_free the continuous planning joints count as far from limits at any angle.
double jointLimitPenalty(const RobotModel& model, const Eigen::VectorXd& q, double k,
                         bool continuous_free = false);

/// Centre of mass of the whole robot plus payload in the base frame (call forwardKinematics
/// first). Returns the origin for a massless robot.
Eigen::Vector3d centerOfMass(const RobotModel& model, const RobotData& data);

}  // namespace placecover::robot
