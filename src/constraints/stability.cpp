#include "placecover/constraints/stability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace placecover::constraints {
namespace {

double segmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                       const Eigen::Vector2d& p) {
  const Eigen::Vector2d e = b - a;
  const double len2 = e.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(e) / len2, 0.0, 1.0) : 0.0;
  return (a + t * e - p).norm();
}

}  // namespace

double signedDistanceToPolygon(const std::vector<Eigen::Vector2d>& polygon,
                               const Eigen::Vector2d& p) {
  const std::size_t n = polygon.size();
  if (n == 0) return std::numeric_limits<double>::infinity();
  if (n == 1) return -(p - polygon[0]).norm();
  double area2 = 0.0;  // twice the signed area: > 0 for counter-clockwise
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % n];
    area2 += a.x() * b.y() - b.x() * a.y();
  }
  double outside = std::numeric_limits<double>::infinity();
  double inside = std::numeric_limits<double>::infinity();
  bool is_inside = n >= 3 && area2 != 0.0;
  const double sign = area2 > 0.0 ? 1.0 : -1.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % n];
    outside = std::min(outside, segmentDistance(a, b, p));
    const Eigen::Vector2d e = b - a;
    const double len = e.norm();
    if (len == 0.0) continue;
    const double d = sign * (e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x())) / len;
    if (d < 0.0) is_inside = false;
    inside = std::min(inside, d);
  }
  return is_inside ? inside : -outside;
}

double stabilityMargin(const robot::RobotModel& model, const Eigen::Vector3d& p_BC) {
  return signedDistanceToPolygon(model.supportPolygon(), p_BC.head<2>());
}

bool isStable(const robot::RobotModel& model, const Eigen::Vector3d& p_BC) {
  return model.supportPolygon().empty() || stabilityMargin(model, p_BC) >= model.stabilityMargin();
}

}  // namespace placecover::constraints
