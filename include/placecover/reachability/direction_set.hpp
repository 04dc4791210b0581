#pragma once
/// @file
/// A fixed set of unit directions on a Fibonacci sphere: the tool-axis bins of the reachability
/// map's orientation layer.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace placecover::reachability {

/// Smallest and largest supported number of direction bins.
inline constexpr int kMinDirections = 1;
inline constexpr int kMaxDirections = 256;

/// N nearly uniformly spread unit directions (spherical Fibonacci lattice, golden-angle spiral
/// from +z to -z). Immutable; nearest-bin lookups are const, thread-safe and allocation-free.
class DirectionSet {
 public:
  /// An empty set (size 0).
  DirectionSet() = default;
  /// The Fibonacci set of @p n directions. @throws InvalidArgument unless
  /// kMinDirections <= n <= kMaxDirections.
  explicit DirectionSet(int n);

  /// Number of directions.
  int size() const { return static_cast<int>(dirs_.size()); }
  /// Direction @p i (unit, frame of the caller: the base frame in the map).
  const Eigen::Vector3d& operator[](int i) const { return dirs_[static_cast<std::size_t>(i)]; }
  /// All directions.
  const std::vector<Eigen::Vector3d>& directions() const { return dirs_; }

  /// Index of the direction with the largest dot product with @p d (need not be unit; ties go
  /// to the lower index; a zero or non-finite @p d gives 0). Exact, through a cube-map table of
  /// candidate bins per cell (a few dot products instead of size()).
  int nearest(const Eigen::Vector3d& d) const {
    const double ax = std::abs(d.x()), ay = std::abs(d.y()), az = std::abs(d.z());
    if (!(ax + ay + az > 0.0) || !(ax + ay + az < kInf)) return 0;
    int face;
    double m, u, v;
    if (ax >= ay && ax >= az) {
      face = d.x() >= 0.0 ? 0 : 1;
      m = ax, u = d.y(), v = d.z();
    } else if (ay >= az) {
      face = d.y() >= 0.0 ? 2 : 3;
      m = ay, u = d.x(), v = d.z();
    } else {
      face = d.z() >= 0.0 ? 4 : 5;
      m = az, u = d.x(), v = d.y();
    }
    const double scale = 0.5 * kCells / m;
    const int i = std::min(kCells - 1, static_cast<int>((u + m) * scale));
    const int j = std::min(kCells - 1, static_cast<int>((v + m) * scale));
    const std::size_t cell =
        (static_cast<std::size_t>(face * kCells + j) * kCells) + static_cast<std::size_t>(i);
    int best = 0;
    double best_dot = -2.0;
    for (std::uint32_t k = cell_begin_[cell]; k < cell_begin_[cell + 1]; ++k) {
      const std::size_t b = cell_bins_[k];
      const double dot = xs_[b] * d.x() + ys_[b] * d.y() + zs_[b] * d.z();
      if (dot > best_dot) {
        best_dot = dot;
        best = static_cast<int>(b);
      }
    }
    return best;
  }

  /// Largest codes[i] over the directions i with dot(direction i, @p d) >= @p min_dot (0 when
  /// none); @p codes has size() entries. Branch-free over all directions.
  std::uint8_t maxWithin(const Eigen::Vector3d& d, double min_dot,
                         const std::uint8_t* codes) const {
    const std::size_t n = xs_.size();
    double dots[kMaxDirections];  // two passes: both vectorise
    for (std::size_t i = 0; i < n; ++i) dots[i] = xs_[i] * d.x() + ys_[i] * d.y() + zs_[i] * d.z();
    int best = 0;
    for (std::size_t i = 0; i < n; ++i) {
      best = std::max(best, codes[i] & -static_cast<int>(dots[i] >= min_dot));
    }
    return static_cast<std::uint8_t>(best);
  }

  /// nearest() by testing every direction (the reference the table is checked against).
  int nearestExhaustive(const Eigen::Vector3d& d) const;

  /// Half-angle (rad) of the cap a direction bin covers on average: acos(1 - 2 / N).
  double binRadius() const;

 private:
  static constexpr int kCells = 32;  // cube-map cells per face edge
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  void buildTable();

  std::vector<Eigen::Vector3d> dirs_;
  std::vector<double> xs_, ys_, zs_;       // structure of arrays for nearest()
  std::vector<std::uint32_t> cell_begin_;  // 6 * kCells^2 + 1 offsets into cell_bins_
  std::vector<std::uint8_t> cell_bins_;    // candidate bins per cell, ascending
};

}  // namespace placecover::reachability
