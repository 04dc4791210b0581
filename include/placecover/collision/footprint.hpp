#pragma once
/// @file
/// The base footprint check of the base legs (robot config `base.footprint`, issue 24): a solid
/// vertical prism over a convex polygon in the base frame, checked against a collision model's
/// environment in place of the whole robot, padded as the robot's links are (the model's
/// PaddingSettings::links, an environment item's clearance instead where it has one); and the
/// environment's triangles for the mission's planar bound.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "placecover/collision/collision.hpp"
#include "placecover/collision/collision_model.hpp"
#include "placecover/geometry/mesh.hpp"

namespace placecover::collision {

/// A footprint prism against one collision model's environment. Immutable after construction;
/// collides() is thread-safe (its FCL objects are per call).
class FootprintModel {
 public:
  /// @param polygon the prism's cross-section (m, base frame), convex, >= 3 points, any winding
  /// @param bottom, top z range (m, base frame) of the prism, bottom < top
  /// @throws InvalidArgument for a null model, fewer than 3 points, a degenerate polygon or
  /// bottom >= top
  FootprintModel(std::shared_ptr<const CollisionModel> model,
                 const std::vector<Eigen::Vector2d>& polygon, double bottom, double top);
  ~FootprintModel();
  FootprintModel(const FootprintModel&) = delete;
  FootprintModel& operator=(const FootprintModel&) = delete;

  /// True when the prism with the base at @p X_WB (world) touches an environment item, in its
  /// form padded by the item's clearance (the links' padding) where that is > 0: one contact
  /// query per clearance group, and an item inside the prism counts. Fills @p report (optional):
  /// first "footprint", second the item, padding the prism's padding.
  bool collides(const Eigen::Isometry3d& X_WB, CollisionReport* report = nullptr) const;
  /// The largest horizontal distance (m) of the polygon from the base axis.
  double radius() const { return radius_; }

  struct Impl;  ///< FCL objects (src/collision only)

 private:
  std::shared_ptr<const CollisionModel> model_;
  std::unique_ptr<Impl> impl_;
  double radius_ = 0.0;
};

/// The triangles of environment item @p i of @p model (world frame, as the model holds them).
/// @throws InvalidArgument for an index out of range
geometry::TriangleMesh environmentMesh(const CollisionModel& model, std::size_t i);

}  // namespace placecover::collision
