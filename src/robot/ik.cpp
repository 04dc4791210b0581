#include "placecover/robot/ik.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

#include "placecover/geometry/se3.hpp"

namespace placecover::robot {

void randomConfiguration(const RobotModel& model, Rng& rng, Eigen::VectorXd& q) {
  const auto& lo = model.lowerLimits();
  const auto& hi = model.upperLimits();
  q.resize(lo.size());
  for (Eigen::Index i = 0; i < q.size(); ++i) q[i] = rng.uniform(lo[i], hi[i]);
}

IkSolver::IkSolver(const RobotModel& model, IkSettings settings)
    : model_(model),
      settings_(settings),
      space_(model, settings.wrap_continuous),
      A_(6, model.numPlanning()),
      H_(model.numPlanning(), model.numPlanning()),
      g_(model.numPlanning()),
      dq_(model.numPlanning()),
      q_try_(model.numPlanning()),
      e_(6),
      e_try_(6) {}

// Fills the task residual e (first m rows) and its Jacobian A; returns m. Orientation rows of
// the axis task only ask for the excess of the axis angle over 80 % of the tolerance.
int IkSolver::residual(const RobotData& data, const IkTarget& t, Eigen::VectorXd& e,
                       Eigen::Matrix<double, 6, Eigen::Dynamic>& A, double& pos_err,
                       double& ori_err) {
  Eigen::Vector3d dp = t.p_BT - data.X_BT.translation();
  if (t.disc_radius > 0.0) {
    // Distance to the disc: to its plane inside its rim, else to the rim. A holds the exact
    // derivative of the offset to the nearest disc point (P: its projector).
    const Eigen::Vector3d& nrm = t.disc_normal_B;
    const Eigen::Vector3d in = -dp + dp.dot(nrm) * nrm;
    const double r = in.norm();
    Eigen::Matrix3d P = nrm * nrm.transpose();
    if (r > t.disc_radius) {
      const Eigen::Vector3d radial = in / r;
      const Eigen::Matrix3d tangential =
          Eigen::Matrix3d::Identity() - P - radial * radial.transpose();
      dp += in * (t.disc_radius / r);
      P += radial * radial.transpose() + (1.0 - t.disc_radius / r) * tangential;
    } else {
      dp += in;
    }
    A.topRows<3>().noalias() = P * data.J.topRows<3>();
  } else {
    A.topRows<3>() = data.J.topRows<3>();
  }
  pos_err = dp.norm();
  e.head<3>() = dp;
  ori_err = 0.0;
  switch (t.kind) {
    case IkTaskKind::kPosition:
      return 3;
    case IkTaskKind::kPositionAxis: {
      const Eigen::Vector3d a = data.X_BT.linear() * model_.tool().axis_T;
      const Eigen::Vector3d c = a.cross(t.direction_B);
      const double theta = std::atan2(c.norm(), a.dot(t.direction_B));
      ori_err = std::max(0.0, theta - t.axis_tolerance);
      const double inner = 0.8 * t.axis_tolerance;
      if (theta > inner && theta > 1e-12) {
        const Eigen::Vector3d axis =
            c.norm() > 1e-12 ? Eigen::Vector3d(c.normalized()) : a.unitOrthogonal();
        e.tail<3>() = axis * (theta - inner);
        const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - a * a.transpose();
        A.bottomRows<3>().noalias() = P * data.J.bottomRows<3>();
      } else {
        e.tail<3>().setZero();
        A.bottomRows<3>().setZero();
      }
      return 6;
    }
    case IkTaskKind::kPose: {
      const Eigen::AngleAxisd aa(t.R_BT * data.X_BT.linear().transpose());
      ori_err = std::abs(aa.angle());
      e.tail<3>() = aa.axis() * aa.angle();
      A.bottomRows<3>() = data.J.bottomRows<3>();
      return 6;
    }
  }
  return 3;
}

// One Levenberg-Marquardt descent from q; true when the tolerances are met.
bool IkSolver::attempt(RobotData& data, const IkTarget& target, Eigen::VectorXd& q, IkResult& r) {
  const auto& lo = model_.lowerLimits();
  const auto& hi = model_.upperLimits();
  space_.bound(q, lo, hi);
  Eigen::VectorXd& e = e_;
  Eigen::VectorXd& e_try = e_try_;
  double pos_err = 0;
  double ori_err = 0;
  toolJacobian(model_, data, q);
  int m = residual(data, target, e, A_, pos_err, ori_err);
  double cost = e.head(m).squaredNorm();
  double lambda = settings_.initial_damping;
  double window_cost = cost;
  for (int it = 0; it < settings_.max_iterations; ++it) {
    ++r.iterations;
    r.position_error = pos_err;
    r.orientation_error = ori_err;
    if (pos_err <= settings_.position_tolerance && ori_err <= settings_.orientation_tolerance) {
      return true;
    }
    if (settings_.stall_window > 0 && it > 0 && it % settings_.stall_window == 0) {
      if (cost > settings_.stall_ratio * window_cost) break;
      window_cost = cost;
    }
    H_.noalias() = A_.topRows(m).transpose() * A_.topRows(m);
    g_.noalias() = A_.topRows(m).transpose() * e.head(m);
    // Freeze joints pinned at a limit that the descent direction pushes further out: they would
    // only be clamped back and stall the step of the others.
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      if (space_.wraps(i)) continue;  // no stop
      const bool at_lower = q[i] <= lo[i] + 1e-12 && g_[i] < 0.0;
      const bool at_upper = q[i] >= hi[i] - 1e-12 && g_[i] > 0.0;
      if (at_lower || at_upper) {
        H_.row(i).setZero();
        H_.col(i).setZero();
        H_(i, i) = 1.0;
        g_[i] = 0.0;
      }
    }
    bool improved = false;
    while (!improved && lambda < 1e6) {
      H_.diagonal().array() += lambda;
      dq_ = H_.ldlt().solve(g_);
      H_.diagonal().array() -= lambda;
      const double step = dq_.cwiseAbs().maxCoeff();
      if (step > settings_.max_step) dq_ *= settings_.max_step / step;
      q_try_ = q + dq_;
      space_.bound(q_try_, lo, hi);
      toolJacobian(model_, data, q_try_);
      double pe = 0;
      double oe = 0;
      const int m_try = residual(data, target, e_try, A_, pe, oe);
      const double c_try = e_try.head(m_try).squaredNorm();
      if (c_try < cost) {
        q = q_try_;
        e.swap(e_try);
        m = m_try;
        cost = c_try;
        pos_err = pe;
        ori_err = oe;
        lambda = std::max(lambda * 0.3, 1e-9);
        improved = true;
      } else {
        lambda *= 5.0;
      }
    }
    if (!improved) break;
  }
  r.position_error = pos_err;
  r.orientation_error = ori_err;
  // A rejected try overwrites A_, but H_ and g_ of the current point are kept, and an accepted
  // try leaves A_ matching the new q.
  return pos_err <= settings_.position_tolerance && ori_err <= settings_.orientation_tolerance;
}

IkResult IkSolver::solve(RobotData& data, const IkTarget& target, const Eigen::VectorXd& seed,
                         Rng& rng, const std::function<bool(const Eigen::VectorXd&)>& accept) {
  IkResult r;
  r.q = seed;
  Eigen::VectorXd q = seed;
  Eigen::VectorXd best = seed;
  space_.bound(best, model_.lowerLimits(), model_.upperLimits());
  double best_cost = std::numeric_limits<double>::infinity();
  bool any_rejected = false;
  for (int a = 0; a < settings_.max_attempts; ++a) {
    ++r.attempts;
    if (a > 0) randomConfiguration(model_, rng, q);
    const bool converged = attempt(data, target, q, r);
    if (converged && (!accept || accept(q))) {
      r.status = IkStatus::kSuccess;
      r.q = q;
      return r;
    }
    any_rejected = any_rejected || converged;
    const double cost = r.position_error + r.orientation_error;
    if (cost < best_cost) {
      best_cost = cost;
      best = q;
    }
  }
  r.q = best;
  r.status = any_rejected ? IkStatus::kRejected : IkStatus::kNoConvergence;
  return r;
}

}  // namespace placecover::robot
