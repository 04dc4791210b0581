#pragma once
// Internal: the FCL side of CollisionModel / CollisionData (never included by public headers).

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/collision_geometry.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include <memory>
#include <string>
#include <vector>

#include "placecover/collision/collision.hpp"
#include "placecover/collision/collision_model.hpp"
#include "placecover/geometry/mesh.hpp"

namespace placecover::collision {

/// One robot collision shape.
struct RobotShape {
  int link = -1;
  robot::ShapeType type = robot::ShapeType::kBox;  ///< what the geometry is
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< primitives: as robot::Shape::size
  Eigen::Isometry3d X_LS = Eigen::Isometry3d::Identity();
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  Eigen::Vector3d aabb_center_S = Eigen::Vector3d::Zero();  ///< local AABB centre (shape frame)
  Eigen::Vector3d aabb_half_S = Eigen::Vector3d::Zero();    ///< local AABB half extents
  /// Padded meshes only: the padded hull's planes (n, d: n . p_S <= d inside), shape frame. The
  /// hull is checked as a triangle surface; these find an environment object inside it.
  std::vector<Eigen::Vector4d> planes;
};

/// Robot geometry plus ACM; shared by models that differ only by environment.
struct CollisionModel::Robot {
  std::vector<RobotShape> shapes;
  /// Prototype objects (built once, single-threaded: FCL's constructor writes the geometry's
  /// local AABB); CollisionData copies them.
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> prototypes;
  std::vector<std::vector<int>> link_shapes;  ///< shape indices per link
  AllowedCollisionMatrix acm;
  AcmInfo acm_info;
  std::vector<std::pair<int, int>> checked_links;
  std::vector<std::pair<int, int>> checked_shapes;
};

/// Environment items of one clearance value, and the form each robot shape is checked in.
struct EnvironmentGroup {
  double clearance = 0.0;  ///< padding of the non-end-effector shapes against these items (m)
  /// Broadphase tree over the group (null: the group is every object, use Environment::manager).
  std::unique_ptr<fcl::DynamicAABBTreeCollisionManagerd> own_manager;
  fcl::DynamicAABBTreeCollisionManagerd* manager = nullptr;
  /// Per robot shape: index into Environment::padded, or -1 to check the shape itself.
  std::vector<int> padded_of_shape;
};

/// Environment objects in a broadphase tree.
struct CollisionModel::Environment {
  std::vector<std::string> names;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;  ///< same order as names
  std::unique_ptr<fcl::DynamicAABBTreeCollisionManagerd> manager;
  std::vector<int> checked_shapes;  ///< robot shapes checked against the environment, tool first
  std::size_t triangles = 0;
  std::vector<double> object_padding;    ///< per object: padding of the non-end-effector shapes
  std::vector<EnvironmentGroup> groups;  ///< by clearance, ascending; one group without padding
  /// Padded robot shapes (link, frame and AABB as the source shape; padded geometry).
  std::vector<RobotShape> padded;
  std::vector<double> padded_amount;  ///< its padding (m)
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> padded_prototypes;
  std::vector<int> end_effector;    ///< link indices padded by PaddingSettings::tool
  std::vector<char> shape_is_tool;  ///< per robot shape
};

/// A robot shape object whose pose and (tight, oriented-box based) AABB are set directly.
class RobotObject : public fcl::CollisionObjectd {
 public:
  explicit RobotObject(const fcl::CollisionObjectd& prototype) : fcl::CollisionObjectd(prototype) {}
  /// Sets the pose X (shape in the query frame) and the AABB of the rotated local box.
  void setPose(const Eigen::Isometry3d& X, const RobotShape& shape) {
    setTransform(X);
    const Eigen::Vector3d c = X * shape.aabb_center_S;
    const Eigen::Vector3d h = X.linear().cwiseAbs() * shape.aabb_half_S;
    aabb.min_ = c - h;
    aabb.max_ = c + h;
  }
  /// Grows the AABB by @p margin (m) on every side (reset by the next setPose).
  void inflateAabb(double margin) {
    const Eigen::Vector3d m = Eigen::Vector3d::Constant(margin);
    aabb.min_ -= m;
    aabb.max_ += m;
  }
};

/// Per-thread scratch.
struct CollisionData::Impl {
  const CollisionModel::Robot* robot = nullptr;  ///< the geometry the objects were copied from
  std::vector<RobotObject> objects;
  /// The environment the padded objects were copied from (null: none yet).
  const CollisionModel::Environment* env = nullptr;
  std::vector<RobotObject> padded;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::DistanceRequestd distance_request;
  fcl::DistanceResultd distance_result;
};

/// Points @p data at @p robot and copies the prototype objects.
void initData(const CollisionModel::Robot& robot, CollisionData::Impl& data);

/// Points @p data's padded objects at @p env (copies its padded prototypes when it changed).
void initPadded(const CollisionModel::Environment& env, CollisionData::Impl& data);

/// Sets every robot object's pose to X_QB * X_BL * X_LS (Q = query frame).
void updatePoses(const CollisionModel::Robot& robot, CollisionData::Impl& data,
                 const robot::RobotData& robot_data, const Eigen::Isometry3d& X_QB);

/// True when shapes @p i and @p j (poses already set) intersect: AABB test, then narrow phase.
bool shapesCollide(CollisionData::Impl& data, int i, int j);

/// An OBBRSS BVH over @p mesh.
std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> makeBvh(const geometry::TriangleMesh& mesh);

/// The planes (n, d: n . p <= d inside) of a convex hull's triangles.
std::vector<Eigen::Vector4d> planesOf(const geometry::TriangleMesh& hull);

/// True when a vertex of @p env lies inside the convex hull @p robot whose planes are those of
/// @p shape (pose set): a part of an environment object inside the hull touches no hull triangle.
/// Only an object whose bounding box lies inside the hull's can be inside it.
bool insidePaddedHull(const fcl::CollisionObjectd& robot, const RobotShape& shape,
                      const fcl::CollisionObjectd& env);

/// Builds the ACM and the checked pair lists of @p robot_geom (shapes already built).
void buildAcm(const robot::RobotModel& model, const CollisionSettings& settings,
              CollisionModel::Robot& robot_geom);

}  // namespace placecover::collision
