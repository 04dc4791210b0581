#pragma once
/// @file
/// The immutable robot model: kinematic tree, geometry, planning chain, couplings, tool, stability
/// data. Built by the loaders (robot/urdf_loader.hpp, io/robot_config.hpp), shared read-only.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "placecover/robot/base_model.hpp"

namespace placecover::robot {

/// Joint kinds placecover supports (floating and planar are rejected by the loader).
enum class JointType { kFixed, kRevolute, kContinuous, kPrismatic };

/// Shape kinds of link geometry.
enum class ShapeType { kBox, kCylinder, kSphere, kMesh };

/// A geometric primitive or mesh attached to a link.
struct Shape {
  ShapeType type = ShapeType::kBox;
  /// box: full extents (m); cylinder: (radius, length, 0), axis = local z; sphere: (radius, 0, 0)
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  std::filesystem::path mesh_path;                         ///< mesh: resolved file path
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();         ///< mesh: per-axis scale
  Eigen::Isometry3d X_LS = Eigen::Isometry3d::Identity();  ///< shape frame in the link frame
};

/// Mass properties of a link (the rotational inertia is not needed for static stability).
struct Inertial {
  double mass = 0.0;                               ///< kg
  Eigen::Vector3d p_LC = Eigen::Vector3d::Zero();  ///< centre of mass in the link frame (m)
};

/// How the collision model builds the allowed-collision matrix (robot config key `acm`).
enum class AcmMode {
  /// Default: besides the structural and SRDF pairs, drop the pairs never (or always) seen
  /// colliding in random samples of the planning joints (CollisionSettings::acm_samples).
  kSampled,
  /// Check every pair that is not adjacent, rigid, static or disabled by the SRDF: no sampling.
  kConservative,
};

/// A rigid body of the tree.
struct Link {
  std::string name;
  int parent_joint = -1;  ///< index into RobotModel::joints(), -1 for the root
  Inertial inertial;
  std::vector<Shape> visuals;
  std::vector<Shape> collisions;
};

/// A joint between a parent and a child link.
struct Joint {
  std::string name;
  JointType type = JointType::kFixed;
  int parent_link = -1;
  int child_link = -1;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  ///< joint frame in parent at q = 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();         ///< unit axis in the joint frame
  double lower = 0.0;  ///< rad or m (continuous: -pi, one period; no stop)
  double upper = 0.0;  ///< rad or m (continuous: +pi, one period; no stop)
  /// rad/s or m/s, 0 when unknown: the URDF `<limit velocity>`, or the robot config's
  /// `joint_limits` velocity where that is lower (unscaled; motion::limitsOf scales it)
  double max_velocity = 0.0;
  double max_acceleration = 0.0;  ///< rad/s^2 or m/s^2 (robot config `joint_limits`), 0: none
  double max_jerk = 0.0;          ///< rad/s^3 or m/s^3 (robot config `joint_limits`), 0: none
  int dof = -1;  ///< index into the full joint vector (non-fixed joints only), else -1
  /// URDF mimic: value = multiplier * value(mimic_joint) + offset (resolved by the model).
  std::string mimic_joint;
  double mimic_multiplier = 1.0;
  double mimic_offset = 0.0;
};

/// A linear coupling q_joint = sum(coefficient_k * q_k) + offset, q_k planning joints.
/// Generalises URDF mimic (e.g. a self-levelling basket: q_level = -q_boom - q_jib).
struct JointCoupling {
  std::string joint;
  std::vector<std::pair<std::string, double>> terms;  ///< (joint name, coefficient)
  double offset = 0.0;
};

/// The tool (end effector) frame: a fixed offset from a link.
struct ToolFrame {
  int link = -1;
  Eigen::Isometry3d X_LT = Eigen::Isometry3d::Identity();  ///< tool frame in the link frame
  /// Unit tool axis in the tool frame: the direction that faces the surface for coverage.
  Eigen::Vector3d axis_T = Eigen::Vector3d::UnitZ();
};

/// A point mass carried at a link (kg, position in that link's frame).
struct Payload {
  double mass = 0.0;
  int link = -1;
  Eigen::Vector3d p_LC = Eigen::Vector3d::Zero();
};

/// Everything a RobotModel is made of; validated and resolved by RobotModel's constructor.
struct RobotDescription {
  std::string name;
  std::vector<Link> links;    ///< any order; resolved into a topological order
  std::vector<Joint> joints;  ///< parent_link / child_link index into links
  std::string base_link;      ///< frame all kinematic quantities are expressed in
  std::string tool_link;
  Eigen::Isometry3d X_LT = Eigen::Isometry3d::Identity();
  Eigen::Vector3d tool_axis_T = Eigen::Vector3d::UnitZ();
  /// m: the tool's footprint across its pass (robot config `tool.width`; 0: not given; not part
  /// of hash(): only the swept-coverage figures use it).
  double tool_width = 0.0;
  std::vector<std::string> planning_joints;
  std::vector<std::pair<std::string, double>> locked_values;  ///< non-planning joint values
  std::vector<JointCoupling> couplings;
  std::vector<std::pair<std::string, double>> transport;                 ///< planning joint values
  std::vector<std::pair<std::string, std::string>> disabled_collisions;  ///< link pairs (SRDF)
  std::vector<Eigen::Vector2d> support_polygon;  ///< in the base frame (m), convex
  double stability_margin = 0.0;                 ///< m
  double payload_mass = 0.0;
  std::string payload_link;
  Eigen::Vector3d payload_p_LC = Eigen::Vector3d::Zero();
  AcmMode acm_mode = AcmMode::kSampled;  ///< how the ACM is built (robot config `acm`)
  /// Factors in (0, 1] on every joint's velocity / acceleration limit (robot config
  /// `velocity_scale` x `default_velocity_scaling_factor`, the same for acceleration).
  double velocity_scale = 1.0;
  double acceleration_scale = 1.0;
  std::string source;  ///< file the description came from, for error messages
  /// How the base moves between placements (robot config `base:`; not part of hash()).
  BaseModel base;
};

/// Immutable, shareable robot model. Link order is topological (parent before child); the
/// root is link 0. "Full" vectors have one entry per non-fixed joint; "planning" vectors one per
/// planning joint. Every full value is an affine function of the planning values.
class RobotModel {
 public:
  /// Resolves and validates @p d. @throws ParseError (file = d.source) naming the bad element.
  explicit RobotModel(RobotDescription d);

  const std::string& name() const { return name_; }
  const std::vector<Link>& links() const { return links_; }
  /// Joints in topological order: a joint comes after the joint of its parent link.
  const std::vector<Joint>& joints() const { return joints_; }
  /// Index of a link or joint by name, -1 when absent.
  int linkIndex(const std::string& name) const;
  int jointIndex(const std::string& name) const;

  /// Number of non-fixed joints (size of the full joint vector).
  int numDofs() const { return static_cast<int>(dof_joint_.size()); }
  /// Number of planning joints (size of a configuration q).
  int numPlanning() const { return static_cast<int>(planning_dofs_.size()); }
  /// Joint index of each planning joint.
  const std::vector<int>& planningJoints() const { return planning_joints_; }
  /// Names of the planning joints, in order.
  std::vector<std::string> planningJointNames() const;
  /// Lower / upper limits of the planning joints (rad or m). A continuous joint has no stops:
  /// its entries are one period, [-pi, pi], the range samplers draw from and the range mode
  /// `continuous_joints: bounded` keeps it in (robot/joint_space.hpp).
  const Eigen::VectorXd& lowerLimits() const { return lower_; }
  const Eigen::VectorXd& upperLimits() const { return upper_; }
  /// The transport configuration (planning values).
  const Eigen::VectorXd& transport() const { return transport_; }
  /// True when every planning value is within its limits (tolerance @p eps); a continuous joint
  /// accepts any angle (it has no stops).
  bool withinLimits(const Eigen::VectorXd& q, double eps = 1e-9) const;

  /// Writes the full joint vector for planning configuration @p q (size numPlanning()).
  void expand(const Eigen::VectorXd& q, Eigen::VectorXd& q_full) const;
  /// d q_full / d q: the affine map's matrix (numDofs x numPlanning).
  const Eigen::MatrixXd& couplingMatrix() const { return coupling_A_; }
  /// Constant part of the affine map (numDofs).
  const Eigen::VectorXd& couplingOffset() const { return coupling_b_; }
  /// Joint index of full-vector entry @p dof.
  int dofJoint(int dof) const { return dof_joint_[static_cast<std::size_t>(dof)]; }
  /// True when full entry @p dof has a limit to respect (coupled or locked joints are checked
  /// against their URDF limits by the validator).
  const Eigen::VectorXd& dofLower() const { return dof_lower_; }
  const Eigen::VectorXd& dofUpper() const { return dof_upper_; }

  int baseLink() const { return base_link_; }
  const ToolFrame& tool() const { return tool_; }
  /// Joints (indices) on the path root -> tool link, in order.
  const std::vector<int>& toolChain() const { return tool_chain_; }
  /// Joints on the path root -> base link (empty when the base is the root).
  const std::vector<int>& baseChain() const { return base_chain_; }
  /// Pose of the root link in the base frame (constant: the base never moves with q).
  const Eigen::Isometry3d& X_BR() const { return X_BR_; }
  /// For each full dof: the (planning index, coefficient) pairs of its coupling row.
  const std::vector<std::vector<std::pair<int, double>>>& dofTerms() const { return dof_terms_; }

  const std::vector<std::pair<int, int>>& disabledCollisions() const { return disabled_; }
  const std::vector<Eigen::Vector2d>& supportPolygon() const { return support_; }
  double stabilityMargin() const { return margin_; }
  const Payload& payload() const { return payload_; }
  /// Total mass including payload (kg).
  double totalMass() const { return total_mass_; }
  /// File the model was loaded from ("" when built in code).
  const std::string& source() const { return source_; }
  /// How the collision model builds the allowed-collision matrix.
  AcmMode acmMode() const { return acm_mode_; }
  /// How the base moves between placements (robot config `base:`; kNone when not given).
  const BaseModel& base() const { return base_; }
  /// The tool's footprint width (m, robot config `tool.width`; 0 when not given).
  double toolWidth() const { return tool_width_; }
  /// Factors in (0, 1] on the joints' velocity and acceleration limits (motion::limitsOf).
  double velocityScale() const { return velocity_scale_; }
  double accelerationScale() const { return acceleration_scale_; }

  /// Stable hash of everything the kinematics and geometry depend on: tree, origins, axes,
  /// limits, planning joints, locked values, couplings, tool frame, collision shapes (for a mesh:
  /// the bytes of its file, so an edited mesh gets a new hash and no stale cache).
  std::uint64_t hash() const { return hash_; }

 private:
  void resolveTree(RobotDescription& d);
  void resolveDofs(const RobotDescription& d);
  void resolveTool(const RobotDescription& d);
  void resolveMisc(const RobotDescription& d);
  void computeHash();
  [[noreturn]] void fail(const std::string& what) const;

  std::string name_, source_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  std::vector<int> dof_joint_, planning_joints_, planning_dofs_, tool_chain_, base_chain_;
  Eigen::VectorXd lower_, upper_, transport_, coupling_b_, dof_lower_, dof_upper_;
  Eigen::MatrixXd coupling_A_;
  std::vector<bool> continuous_;  ///< per planning joint, empty when none is continuous
  Eigen::Isometry3d X_BR_ = Eigen::Isometry3d::Identity();
  std::vector<std::vector<std::pair<int, double>>> dof_terms_;
  int base_link_ = 0;
  ToolFrame tool_;
  std::vector<std::pair<int, int>> disabled_;
  std::vector<Eigen::Vector2d> support_;
  double margin_ = 0.0;
  Payload payload_;
  double total_mass_ = 0.0;
  AcmMode acm_mode_ = AcmMode::kSampled;
  BaseModel base_;
  double tool_width_ = 0.0;
  double velocity_scale_ = 1.0;
  double acceleration_scale_ = 1.0;
  std::uint64_t hash_ = 0;
};

}  // namespace placecover::robot
