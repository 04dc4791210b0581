#pragma once
/// @file
/// An admissible lower bound on the length of a base leg around the environment (the lazy tour's
/// bound, tighter than the obstacle-free curve where an obstacle stands between two placements).

#include <Eigen/Core>
#include <vector>

#include "placecover/constraints/state_validator.hpp"
#include "placecover/robot/base_model.hpp"

namespace placecover::mission {

/// The shortest path of the base origin in the plane around the environment: a disc about the
/// base axis that every valid pose keeps free of the environment (the footprint's inscribed disc,
/// or without a footprint the widest disc about the base axis inside a robot box or cylinder with
/// a vertical axis in the transport configuration), its radius less the check step
/// (poses are checked only that far apart); each environment triangle clipped to the disc's height
/// band, projected and grown by an octagon inscribed in the disc is an obstacle the base origin
/// cannot enter (an inner approximation of the true region, so the bound stays a bound). The path
/// is the shortest one through the obstacles' visibility graph. Items of more than
/// kMaxItemTriangles triangles are left out (still a bound). Immutable, thread-safe.
class PlaneBound {
 public:
  static constexpr std::size_t kMaxItemTriangles = 64;

  /// @param z the base's height (m, world); @param check_step the legs' check step (m)
  PlaneBound(const constraints::StateValidator& validator, const robot::BaseModel& base, double z,
             double check_step);

  /// The shortest length (m) of the base origin's path between every two of @p points around the
  /// obstacles (symmetric; >= the straight distance, equal where nothing is in the way or no path
  /// around exists, and for a point inside an obstacle, where no valid pose should be).
  Eigen::MatrixXd lengths(const std::vector<Eigen::Vector2d>& points) const;
  /// Number of obstacle polygons (0: the bound is the straight distance).
  std::size_t obstacles() const { return polygons_.size(); }

 private:
  /// Convex polygons, counter-clockwise.
  std::vector<std::vector<Eigen::Vector2d>> polygons_;
  /// The polygons' corners that lie in no other polygon's interior (the graph's nodes).
  std::vector<Eigen::Vector2d> corners_;
  /// Lengths between the corners (infinity: not visible).
  Eigen::MatrixXd corner_length_;

  bool visible(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  bool inside(const Eigen::Vector2d& p) const;
};

}  // namespace placecover::mission
