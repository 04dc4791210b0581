#pragma once
/// @file
/// A static k-d tree over 3-D points (nanoflann) for radius queries.

#include <Eigen/Core>
#include <memory>
#include <vector>

namespace placecover::geometry {

/// Immutable point index; queries are const and thread-safe.
class PointIndex {
 public:
  /// Indexes @p points (copied).
  explicit PointIndex(std::vector<Eigen::Vector3d> points);
  ~PointIndex();
  PointIndex(PointIndex&&) noexcept;
  PointIndex& operator=(PointIndex&&) noexcept;

  /// Indices of all points within @p radius (m) of @p p, ascending by index.
  void radiusSearch(const Eigen::Vector3d& p, double radius, std::vector<int>& out) const;
  const std::vector<Eigen::Vector3d>& points() const;
  std::size_t size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace placecover::geometry
