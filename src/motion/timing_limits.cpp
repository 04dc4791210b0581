// motion::limitsOf: the planning joints' velocity and acceleration limits of a robot model
// (issue 23, docs/robot-config.md "Velocity and acceleration limits").

#include <cmath>
#include <vector>

#include "placecover/core/error.hpp"
#include "placecover/core/format.hpp"
#include "placecover/core/limits.hpp"
#include "placecover/motion/time_parameterization.hpp"

namespace placecover::motion {

namespace {

// A limit a planning joint can be timed with: finite, > 0 and within the range.
bool usable(double v, double most) { return std::isfinite(v) && v > 0.0 && v <= most; }
}  // namespace

TimingLimits limitsOf(const robot::RobotModel& model) {
  const int np = model.numPlanning();
  TimingLimits out;
  out.max_velocity.resize(np);
  out.max_acceleration.resize(np);
  out.continuous.assign(static_cast<std::size_t>(np), false);
  for (int i = 0; i < np; ++i) {
    const robot::Joint& j = model.joints()[static_cast<std::size_t>(
        model.planningJoints()[static_cast<std::size_t>(i)])];
    if (!usable(j.max_velocity, limits::kMaxJointVelocity)) {
      throw InvalidArgument("planning joint '" + j.name +
                            "' has no usable velocity limit (URDF <limit velocity=\"" +
                            formatNumber(j.max_velocity) + "\">; set joint_limits." + j.name +
                            ".max_velocity in (0, " + formatNumber(limits::kMaxJointVelocity) +
                            "] in the robot config; docs/robot-config.md)");
    }
    if (!usable(j.max_acceleration, limits::kMaxJointAcceleration)) {
      throw InvalidArgument("planning joint '" + j.name +
                            "' has no acceleration limit (set joint_limits." + j.name +
                            ".max_acceleration in the robot config; docs/robot-config.md)");
    }
    out.max_velocity[i] = j.max_velocity;
    out.max_acceleration[i] = j.max_acceleration;
    out.continuous[static_cast<std::size_t>(i)] = j.type == robot::JointType::kContinuous;
  }
  // A driven joint c = sum_k a_k q_k + b (coupling or mimic) with a limit L_c: each planning
  // joint k of its terms gets at most L_c / sum |a_k|, so |dc/dt| <= sum |a_k| |dq_k/dt| <= L_c
  // (the same for the acceleration).
  std::vector<bool> planning_dof(static_cast<std::size_t>(model.numDofs()), false);
  for (int j : model.planningJoints()) {
    planning_dof[static_cast<std::size_t>(model.joints()[static_cast<std::size_t>(j)].dof)] = true;
  }
  for (int dof = 0; dof < model.numDofs(); ++dof) {
    const auto& terms = model.dofTerms()[static_cast<std::size_t>(dof)];
    if (terms.empty() || planning_dof[static_cast<std::size_t>(dof)]) continue;  // locked, planned
    const robot::Joint& c = model.joints()[static_cast<std::size_t>(model.dofJoint(dof))];
    double sum = 0.0;
    for (const auto& [k, a] : terms) sum += std::abs(a);
    for (const auto& [k, a] : terms) {
      if (c.max_velocity > 0.0) {
        out.max_velocity[k] = std::min(out.max_velocity[k], c.max_velocity / sum);
      }
      if (c.max_acceleration > 0.0) {
        out.max_acceleration[k] = std::min(out.max_acceleration[k], c.max_acceleration / sum);
      }
    }
  }
  out.max_velocity *= model.velocityScale();
  out.max_acceleration *= model.accelerationScale();
  return out;
}

}  // namespace placecover::motion
