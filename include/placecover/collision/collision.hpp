#pragma once
/// @file
/// Collision queries (Model/Data split): the model is const and shared, all mutable state is in a
/// per-thread CollisionData. Queries do not allocate (except filling an optional report).

#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "placecover/collision/collision_model.hpp"
#include "placecover/robot/kinematics.hpp"

namespace placecover::collision {

/// Per-thread scratch of the collision queries: FCL objects for the robot shapes (sharing the
/// model's geometry) and request/result buffers. Build one per thread from the model.
class CollisionData {
 public:
  /// An empty data (usable with no model; queries on it throw InvalidArgument).
  CollisionData();
  /// Allocates everything the queries on @p model need.
  explicit CollisionData(const CollisionModel& model);
  ~CollisionData();
  CollisionData(const CollisionData& other);
  CollisionData& operator=(const CollisionData& other);
  CollisionData(CollisionData&& other) noexcept;
  CollisionData& operator=(CollisionData&& other) noexcept;

  /// FCL objects and buffers (defined in src/collision).
  struct Impl;
  /// Internal: the FCL scratch (src/collision only; valid() must be true).
  Impl& impl() { return *impl_; }
  /// True when built for a model.
  bool valid() const { return impl_ != nullptr; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// Diagnostics of the first contact (or the closest pair) found by a query.
struct CollisionReport {
  std::string first;      ///< robot link name
  std::string second;     ///< robot link name (self) or environment mesh name
  double distance = 0.0;  ///< m, distance queries only
  /// m, environment contacts only: the padding of the robot shape that touched (0: the shape
  /// itself touched; > 0: its padded form did, so it is closer than that, or touching).
  double padding = 0.0;
};

/// What environmentContact found.
enum class EnvironmentContact {
  kNone,     ///< no robot shape (padded where the model pads it) touches the environment
  kContact,  ///< an unpadded robot shape intersects the environment
  kPadding,  ///< a padded robot shape touches: the shape is closer than its padding
};

/// True when two checked robot link pairs (ACM applied) intersect. @p robot_data holds the link
/// poses X_BL after robot::forwardKinematics. Stops at the first contact; fills @p report
/// (optional) with the pair. @throws InvalidArgument when @p data was not built for @p model.
bool selfCollision(const CollisionModel& model, CollisionData& data,
                   const robot::RobotData& robot_data, CollisionReport* report = nullptr);

/// The environment check of the state validator, the robot base standing at @p X_WB (base pose
/// in the world): every robot shape (links in CollisionSettings::environment_ignored_links
/// excepted), tool side first, in its padded form against each environment item it is padded
/// for (CollisionSettings::padding, EnvironmentMesh::clearance), one contact query each. Stops at
/// the first contact; fills @p report (optional) with the pair and the shape's padding.
EnvironmentContact environmentContact(const CollisionModel& model, CollisionData& data,
                                      const robot::RobotData& robot_data,
                                      const Eigen::Isometry3d& X_WB,
                                      CollisionReport* report = nullptr);

/// environmentContact() != EnvironmentContact::kNone: true when a robot shape, padded where the
/// model pads it, touches the environment (without padding: intersects it).
bool environmentCollision(const CollisionModel& model, CollisionData& data,
                          const robot::RobotData& robot_data, const Eigen::Isometry3d& X_WB,
                          CollisionReport* report = nullptr);

/// True when an unpadded robot shape checked against the environment (as in environmentCollision)
/// comes closer than @p clearance (m, > 0) to an environment object: the exact clearance check
/// by FCL distance queries (the planner pads instead; this is its test oracle). Meant to run after
/// environmentCollision found no contact: each shape's AABB is inflated by @p clearance for the
/// broadphase, and only the environment objects whose AABBs it overlaps get an FCL distance
/// query; stops at the first pair closer than @p clearance (fills @p report, optional, with that
/// pair and its distance). False without environment.
bool environmentWithin(const CollisionModel& model, CollisionData& data,
                       const robot::RobotData& robot_data, const Eigen::Isometry3d& X_WB,
                       double clearance, CollisionReport* report = nullptr);

/// Minimum distance (m) between the unpadded robot shapes and the environment; 0 when touching or
/// intersecting, +infinity without environment. Much slower than environmentCollision.
double environmentDistance(const CollisionModel& model, CollisionData& data,
                           const robot::RobotData& robot_data, const Eigen::Isometry3d& X_WB,
                           CollisionReport* report = nullptr);

}  // namespace placecover::collision
