#include "placecover/motion/path.hpp"

#include <bit>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "placecover/core/error.hpp"

namespace placecover::motion {
namespace {

void checkStep(const char* fn, double step) {
  if (!(step > 0.0) || !std::isfinite(step)) {
    throw InvalidArgument(std::string(fn) + ": expected step > 0, got " + std::to_string(step));
  }
}

void checkSize(const char* fn, const Eigen::VectorXd& q, Eigen::Index n, std::size_t i) {
  if (q.size() != n) {
    throw InvalidArgument(std::string(fn) + ": expected waypoint " + std::to_string(i) +
                          " of size " + std::to_string(n) + ", got " + std::to_string(q.size()));
  }
}

// Calls visit(q) on waypoint 0 and then on every dense sample of every segment (segment ends
// included, bit-exact), in path order; stops and returns the sample index when visit returns
// false, -1 otherwise.
template <typename Visit>
long forEachSample(const char* fn, const JointPath& path, Eigen::Index n, double step,
                   Visit&& visit) {
  checkStep(fn, step);
  if (path.empty()) return -1;
  checkSize(fn, path[0], n, 0);
  if (!visit(path[0])) return 0;
  Eigen::VectorXd q(n);
  long index = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Eigen::VectorXd& a = path[i - 1];
    const Eigen::VectorXd& b = path[i];
    checkSize(fn, b, n, i);
    const int k = segmentSteps(a, b, step);
    for (int s = 1; s < k; ++s) {
      const double t = static_cast<double>(s) / static_cast<double>(k);
      q.noalias() = a + t * (b - a);
      ++index;
      if (!visit(q)) return index;
    }
    ++index;
    if (!visit(b)) return index;
  }
  return -1;
}

}  // namespace

int segmentSteps(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double step) {
  checkStep("segmentSteps", step);
  if (a.size() != b.size()) {
    throw InvalidArgument("segmentSteps: expected equal sizes, got " + std::to_string(a.size()) +
                          " and " + std::to_string(b.size()));
  }
  if (a.size() == 0) return 1;
  const double d = (b - a).cwiseAbs().maxCoeff();
  if (!(d > 0.0)) return 1;
  const double k = std::ceil(d / step * (1.0 - 1e-12));
  if (!(k < static_cast<double>(std::numeric_limits<int>::max()))) {
    std::ostringstream msg;
    msg << "segmentSteps: expected a check step that splits a segment of " << d
        << " (rad or m) into at most " << std::numeric_limits<int>::max() << " samples, got step "
        << step << " (algorithm.edge_check_step and joint limits: docs/limits.md)";
    throw InvalidArgument(msg.str());
  }
  return k < 1.0 ? 1 : static_cast<int>(k);
}

long firstInvalidSample(const constraints::StateValidator& validator,
                        constraints::ValidatorData& data, const JointPath& path,
                        const Eigen::Isometry3d& X_WB, double step) {
  return forEachSample("firstInvalidSample", path, validator.robot().numPlanning(), step,
                       [&](const Eigen::VectorXd& q) {
                         return validator.check(data, q, X_WB) == constraints::Validity::kValid;
                       });
}

bool validateSegment(const constraints::StateValidator& validator, constraints::ValidatorData& data,
                     const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                     const Eigen::Isometry3d& X_WB, double step, Eigen::VectorXd& scratch) {
  const Eigen::Index n = validator.robot().numPlanning();
  checkSize("validateSegment", a, n, 0);
  checkSize("validateSegment", b, n, 1);
  const int k = segmentSteps(a, b, step);
  if (validator.check(data, b, X_WB) != constraints::Validity::kValid) return false;
  if (k < 2) return true;
  scratch.resize(n);
  // Every s in [1, k) once, grouped by its largest power-of-two divisor, largest first.
  for (unsigned stride = std::bit_floor(static_cast<unsigned>(k - 1)); stride >= 1U; stride /= 2U) {
    for (unsigned s = stride; s < static_cast<unsigned>(k); s += 2U * stride) {
      const double t = static_cast<double>(s) / static_cast<double>(k);
      scratch.noalias() = a + t * (b - a);
      if (validator.check(data, scratch, X_WB) != constraints::Validity::kValid) return false;
    }
  }
  return true;
}

bool validatePath(const constraints::StateValidator& validator, constraints::ValidatorData& data,
                  const JointPath& path, const Eigen::Isometry3d& X_WB, double step) {
  checkStep("validatePath", step);
  if (path.empty()) return true;
  const Eigen::Index n = validator.robot().numPlanning();
  checkSize("validatePath", path[0], n, 0);
  if (validator.check(data, path[0], X_WB) != constraints::Validity::kValid) return false;
  Eigen::VectorXd scratch(n);
  for (std::size_t i = 1; i < path.size(); ++i) {
    checkSize("validatePath", path[i], n, i);
    if (!validateSegment(validator, data, path[i - 1], path[i], X_WB, step, scratch)) {
      return false;
    }
  }
  return true;
}

double toolPathLength(const robot::RobotModel& model, robot::RobotData& data, const JointPath& path,
                      double step) {
  double length = 0.0;
  bool first = true;
  Eigen::Vector3d prev = Eigen::Vector3d::Zero();
  forEachSample("toolPathLength", path, model.numPlanning(), step, [&](const Eigen::VectorXd& q) {
    robot::toolForwardKinematics(model, data, q);
    const Eigen::Vector3d p = data.X_BT.translation();
    if (!first) length += (p - prev).norm();
    prev = p;
    first = false;
    return true;
  });
  return length;
}

double jointPathLength(const JointPath& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

}  // namespace placecover::motion
