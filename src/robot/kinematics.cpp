#include "placecover/robot/kinematics.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace placecover::robot {

RobotData::RobotData(const RobotModel& model)
    : q_full(Eigen::VectorXd::Zero(model.numDofs())),
      X_BL(model.links().size(), Eigen::Isometry3d::Identity()),
      J(6, model.numPlanning()),
      J_full(6, model.numDofs()),
      X_BJ(model.toolChain().size(), Eigen::Isometry3d::Identity()) {
  J.setZero();
  J_full.setZero();
}

namespace {
// Child pose in the parent frame for joint value v: X_PJ * motion(v).
inline void applyJoint(const Joint& jt, double v, Eigen::Isometry3d& X) {
  X = X * jt.X_PJ;
  if (jt.type == JointType::kPrismatic) {
    X.translation() += X.linear() * (jt.axis * v);
  } else if (jt.type != JointType::kFixed) {
    X.linear() = X.linear() * Eigen::AngleAxisd(v, jt.axis).toRotationMatrix();
  }
}

inline double jointValue(const Joint& jt, const Eigen::VectorXd& q_full) {
  return jt.dof >= 0 ? q_full[jt.dof] : 0.0;
}

// Walks the tool chain; fills the joint frames (before motion) when @p frames is given.
void walkToolChain(const RobotModel& model, RobotData& data,
                   std::vector<Eigen::Isometry3d>* frames) {
  Eigen::Isometry3d X = model.X_BR();
  const auto& chain = model.toolChain();
  const auto& joints = model.joints();
  for (std::size_t k = 0; k < chain.size(); ++k) {
    const Joint& jt = joints[static_cast<std::size_t>(chain[k])];
    if (frames != nullptr) (*frames)[k] = X * jt.X_PJ;
    applyJoint(jt, jointValue(jt, data.q_full), X);
  }
  data.X_BT = X * model.tool().X_LT;
}
}  // namespace

void forwardKinematics(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q) {
  model.expand(q, data.q_full);
  data.X_BL[0] = model.X_BR();
  for (const Joint& jt : model.joints()) {
    Eigen::Isometry3d X = data.X_BL[static_cast<std::size_t>(jt.parent_link)];
    applyJoint(jt, jointValue(jt, data.q_full), X);
    data.X_BL[static_cast<std::size_t>(jt.child_link)] = X;
  }
  data.X_BT = data.X_BL[static_cast<std::size_t>(model.tool().link)] * model.tool().X_LT;
}

void toolForwardKinematics(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q) {
  model.expand(q, data.q_full);
  walkToolChain(model, data, nullptr);
}

void toolJacobian(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q) {
  model.expand(q, data.q_full);
  walkToolChain(model, data, &data.X_BJ);
  const Eigen::Vector3d p_BT = data.X_BT.translation();
  const auto& chain = model.toolChain();
  const auto& joints = model.joints();
  const auto& terms = model.dofTerms();
  data.J.setZero();
  data.J_full.setZero();
  for (std::size_t k = 0; k < chain.size(); ++k) {
    const Joint& jt = joints[static_cast<std::size_t>(chain[k])];
    if (jt.dof < 0) continue;
    const Eigen::Vector3d axis = data.X_BJ[k].linear() * jt.axis;
    Eigen::Matrix<double, 6, 1> col;
    if (jt.type == JointType::kPrismatic) {
      col << axis, Eigen::Vector3d::Zero();
    } else {
      col << axis.cross(p_BT - data.X_BJ[k].translation()), axis;
    }
    data.J_full.col(jt.dof) = col;
    for (const auto& [i, coef] : terms[static_cast<std::size_t>(jt.dof)]) {
      data.J.col(i) += coef * col;
    }
  }
}

double jointLimitPenalty(const RobotModel& model, const Eigen::VectorXd& q, double k,
                         bool continuous_free) {
  double prod = 1.0;
  const auto& lo = model.lowerLimits();
  const auto& hi = model.upperLimits();
  const auto& planning = model.planningJoints();
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    if (continuous_free &&
        model.joints()[static_cast<std::size_t>(planning[static_cast<std::size_t>(i)])].type ==
            JointType::kContinuous) {
      continue;  // no stops (robot::JointSpace's rule)
    }
    const double range = hi[i] - lo[i];
    if (range <= 0.0) continue;
    prod *= std::max(0.0, (q[i] - lo[i]) * (hi[i] - q[i])) / (range * range);
  }
  return 1.0 - std::exp(-k * prod);
}

namespace {
// Product of the singular values of Jr: sqrt(det(Jr Jr^T)) for a wide or square Jr and
// sqrt(det(Jr^T Jr)) for a tall one (fewer joints than task rows, e.g. a planar 2R arm).
template <typename Derived>
double yoshikawa(const Eigen::MatrixBase<Derived>& Jr) {
  using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
  Small M;
  if (Jr.cols() >= Jr.rows()) {
    M.noalias() = Jr * Jr.transpose();
  } else {
    M.noalias() = Jr.transpose() * Jr;
  }
  return std::sqrt(std::max(0.0, M.determinant()));
}
}  // namespace

double manipulability(const RobotModel& model, const RobotData& data, const Eigen::VectorXd& q,
                      const ManipulabilitySettings& s) {
  double w = 0.0;
  switch (s.kind) {
    case ManipulabilityKind::kTranslation:
      w = yoshikawa(data.J.topRows<3>());
      break;
    case ManipulabilityKind::kRotation:
      w = yoshikawa(data.J.bottomRows<3>());
      break;
    case ManipulabilityKind::kFull: {
      if (data.J.cols() >= 6) {
        Eigen::Matrix<double, 6, 6> M = data.J * data.J.transpose();
        M.bottomRows<3>() *= s.rotation_weight;
        M.rightCols<3>() *= s.rotation_weight;
        w = std::sqrt(std::max(0.0, M.determinant()));
      } else {
        Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6> Jw = data.J;
        Jw.bottomRows<3>() *= s.rotation_weight;
        w = yoshikawa(Jw);
      }
      break;
    }
  }
  if (s.penalize_joint_limits) {
    w *= jointLimitPenalty(model, q, s.joint_limit_k, s.continuous_free);
  }
  return w;
}

Eigen::Vector3d centerOfMass(const RobotModel& model, const RobotData& data) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double mass = 0.0;
  const auto& links = model.links();
  for (std::size_t i = 0; i < links.size(); ++i) {
    const double m = links[i].inertial.mass;
    if (m <= 0.0) continue;
    sum += m * (data.X_BL[i] * links[i].inertial.p_LC);
    mass += m;
  }
  const Payload& p = model.payload();
  if (p.mass > 0.0) {
    sum += p.mass * (data.X_BL[static_cast<std::size_t>(p.link)] * p.p_LC);
    mass += p.mass;
  }
  return mass > 0.0 ? Eigen::Vector3d(sum / mass) : Eigen::Vector3d::Zero();
}

}  // namespace placecover::robot
