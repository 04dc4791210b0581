#include "placecover/reachability/direction_set.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "placecover/core/error.hpp"

namespace placecover::reachability {

DirectionSet::DirectionSet(int n) {
  if (n < kMinDirections || n > kMaxDirections) {
    throw InvalidArgument("DirectionSet: expected " + std::to_string(kMinDirections) + ".." +
                          std::to_string(kMaxDirections) + " directions, got " + std::to_string(n));
  }
  const double golden_angle = std::numbers::pi * (3.0 - std::sqrt(5.0));
  dirs_.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / n;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = golden_angle * i;
    dirs_.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
    dirs_.back().normalize();
  }
  for (const auto& d : dirs_) {
    xs_.push_back(d.x());
    ys_.push_back(d.y());
    zs_.push_back(d.z());
  }
  buildTable();
}

int DirectionSet::nearestExhaustive(const Eigen::Vector3d& d) const {
  if (!d.allFinite()) return 0;
  int best = 0;
  double best_dot = -2.0;
  for (std::size_t b = 0; b < xs_.size(); ++b) {
    const double dot = xs_[b] * d.x() + ys_[b] * d.y() + zs_[b] * d.z();
    if (dot > best_dot) {
      best_dot = dot;
      best = static_cast<int>(b);
    }
  }
  return best;
}

double DirectionSet::binRadius() const {
  if (dirs_.empty()) return 0.0;
  return std::acos(std::max(-1.0, 1.0 - 2.0 / static_cast<double>(dirs_.size())));
}

namespace {
// Unit direction of cube-map face @p face at face coordinates (u, v) in [-1, 1].
Eigen::Vector3d faceDirection(int face, double u, double v) {
  const double s = face % 2 == 0 ? 1.0 : -1.0;
  Eigen::Vector3d d;
  if (face < 2) {
    d = {s, u, v};
  } else if (face < 4) {
    d = {u, s, v};
  } else {
    d = {u, v, s};
  }
  return d.normalized();
}

double angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.dot(b), -1.0, 1.0));
}
}  // namespace

// For each cell with centre c and angular radius rho, the nearest bin of any direction in it is
// within angle(c, nearest(c)) + 2 rho of c (triangle inequality): those bins are the candidates.
// The angle from c is quasi-convex over the cell's (gnomonic) square, so rho is at a corner.
void DirectionSet::buildTable() {
  constexpr double kSlack = 1e-6;  // rad, covers round-off
  const double h = 2.0 / kCells;
  cell_begin_.assign(1, 0);
  cell_bins_.clear();
  for (int face = 0; face < 6; ++face) {
    for (int j = 0; j < kCells; ++j) {
      for (int i = 0; i < kCells; ++i) {
        const double u0 = -1.0 + h * i, v0 = -1.0 + h * j;
        const Eigen::Vector3d c = faceDirection(face, u0 + h / 2, v0 + h / 2);
        double min_dot = 1.0;
        for (const auto& [u, v] : {std::pair{u0, v0}, std::pair{u0 + h, v0}, std::pair{u0, v0 + h},
                                   std::pair{u0 + h, v0 + h}}) {
          min_dot = std::min(min_dot, c.dot(faceDirection(face, u, v)));
        }
        const double rho = std::acos(std::clamp(min_dot, -1.0, 1.0));
        const double limit =
            angle(c, dirs_[static_cast<std::size_t>(nearestExhaustive(c))]) + 2.0 * rho + kSlack;
        const double cos_limit = limit >= std::numbers::pi ? -2.0 : std::cos(limit);
        for (std::size_t b = 0; b < dirs_.size(); ++b) {
          if (c.dot(dirs_[b]) >= cos_limit) cell_bins_.push_back(static_cast<std::uint8_t>(b));
        }
        cell_begin_.push_back(static_cast<std::uint32_t>(cell_bins_.size()));
      }
    }
  }
}

}  // namespace placecover::reachability
