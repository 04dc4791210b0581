#pragma once
/// @file
/// The immutable collision model (FCL 0.7 behind a pimpl): robot link geometry, environment BVHs
/// and the allowed-collision matrix. Shared read-only across threads as
/// std::shared_ptr<const CollisionModel>; queries take a per-thread CollisionData
/// (collision/collision.hpp).

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "placecover/collision/acm.hpp"
#include "placecover/geometry/mesh.hpp"
#include "placecover/robot/robot_model.hpp"

namespace placecover::collision {

/// Clearance to the environment kept by padding the robot geometry once, when the model is built
/// (MoveIt's link padding): a padded shape contains every point within its padding of the
/// original shape, so a contact-free padded shape is at least that far from the environment
/// and every check stays one contact query. Boxes grow by 2 x padding per extent, spheres and
/// cylinders by the padding in radius (cylinders also 2 x padding in length), meshes become the
/// padded convex hull of their vertices (geometry::paddedConvexHull, a solid). Self-collision
/// and the distance queries use the unpadded geometry. 0 everywhere (default): no padded shape.
struct PaddingSettings {
  /// m, finite, >= 0 (scenario `task.clearance`): padding of every robot shape outside the end
  /// effector; an EnvironmentMesh::clearance replaces it against that item.
  double links = 0.0;
  /// m, finite, >= 0 (scenario `task.tool_clearance`): padding of the end effector's shapes
  /// against every environment item.
  double tool = 0.0;
  /// The end effector (scenario `task.clearance_exempt_links`): link names whose shapes get
  /// `tool` instead of `links`. Unset: endEffectorLinks(), the rigid body of the tool link.
  std::optional<std::vector<std::string>> tool_links;
};

/// The links rigidly attached to the robot's tool link (itself included, and so the robot
/// config's tool.geometry, a shape of that link): the links reached from it through joints no
/// planning joint moves (fixed joints, and locked joints or couplings without planning terms),
/// in either direction, stopping at the nearest moving joint. Sorted link indices.
std::vector<int> endEffectorLinks(const robot::RobotModel& robot);

/// Settings of a CollisionModel (plain data; defaults as documented).
struct CollisionSettings {
  /// Random planning configurations used to find link pairs that never (or always) collide
  /// (MoveIt setup assistant style). 0 disables the sampling; so does a robot whose config says
  /// `acm: conservative` (RobotModel::acmMode()).
  int acm_samples = 5000;
  /// Seed of the ACM sampling stream.
  std::uint64_t acm_seed = 0;
  /// Also allow pairs that collide in every sample (MoveIt "always"; such pairs would make every
  /// configuration invalid, they are modelling artefacts).
  bool disable_always_colliding = true;
  /// Also allow pairs colliding at the transport configuration (MoveIt "default"; off).
  bool disable_default_colliding = false;
  /// Read and write the sampled ACM pairs from/to the cache folder.
  bool use_cache = true;
  /// Cache folder; empty: defaultCacheDir().
  std::filesystem::path cache_dir;
  /// Extra link pairs never checked for self-collision (link names).
  std::vector<std::pair<std::string, std::string>> allowed_pairs;
  /// Links never checked against the environment (e.g. wheels standing on a floor mesh).
  std::vector<std::string> environment_ignored_links;
  /// Environment clearance by padding (none by default).
  PaddingSettings padding;
};

/// A named environment mesh in the WORLD frame (m).
struct EnvironmentMesh {
  std::string name;             ///< reported by collision queries
  geometry::TriangleMesh mesh;  ///< world frame (m)
  /// m, finite, >= 0 (scenario item `clearance`): replaces PaddingSettings::links against this
  /// item (the end effector keeps PaddingSettings::tool). Unset: PaddingSettings::links.
  std::optional<double> clearance{};
};

/// How the ACM was obtained (for logs and tests).
struct AcmInfo {
  bool sampled = false;              ///< the sampling step ran or was read from the cache
  bool from_cache = false;           ///< the sampled pairs were read from cache_file
  std::filesystem::path cache_file;  ///< empty when the cache is unused
  int samples = 0;                   ///< configurations sampled
  double seconds = 0.0;              ///< time spent building the ACM (s)
};

/// The cache folder: $PLACECOVER_CACHE_DIR, else $XDG_CACHE_HOME/placecover, else
/// $HOME/.cache/placecover, else the system temp folder /placecover.
std::filesystem::path defaultCacheDir();

/// Immutable collision model of one robot and one environment. Robot primitives are solids;
/// meshes (robot and environment) are surfaces: a link entirely inside a closed environment mesh
/// without touching its triangles is not a collision (give obstacles a thickness or sample them
/// finely enough).
class CollisionModel {
 public:
  /// Builds robot shapes (box, cylinder along local z, sphere, meshes loaded with
  /// geometry::loadMesh and turned into OBBRSS BVHs), environment BVHs in a dynamic AABB tree, and
  /// the ACM (adjacent, fixed-rigid, static, SRDF, user, optional default, sampled pairs), and
  /// the padded shapes of CollisionSettings::padding.
  /// @throws InvalidArgument for a null robot, an empty environment mesh, an unknown link name
  /// in the settings or a negative or non-finite padding or clearance; ParseError from mesh
  /// loading.
  CollisionModel(std::shared_ptr<const robot::RobotModel> robot,
                 std::vector<EnvironmentMesh> environment = {}, CollisionSettings settings = {});
  ~CollisionModel();
  CollisionModel(const CollisionModel&) = delete;
  CollisionModel& operator=(const CollisionModel&) = delete;

  /// A model with the same robot geometry and ACM (shared, not rebuilt) and another environment.
  /// @throws InvalidArgument for an empty mesh.
  std::shared_ptr<const CollisionModel> withEnvironment(
      std::vector<EnvironmentMesh> environment) const;

  /// The robot.
  const robot::RobotModel& robot() const { return *robot_; }
  /// The robot, shared.
  const std::shared_ptr<const robot::RobotModel>& robotPtr() const { return robot_; }
  /// The settings the model was built with.
  const CollisionSettings& settings() const { return settings_; }

  /// The allowed-collision matrix over RobotModel link indices.
  const AllowedCollisionMatrix& acm() const;
  /// How the ACM was built.
  const AcmInfo& acmInfo() const;
  /// Link pairs (a < b, both with geometry) checked by selfCollision, in check order.
  const std::vector<std::pair<int, int>>& checkedLinkPairs() const;
  /// Number of shape pairs checked by selfCollision.
  std::size_t numCheckedShapePairs() const;

  /// Number of robot collision shapes (all links).
  std::size_t numRobotShapes() const;
  /// Link index of robot shape @p shape.
  int shapeLink(std::size_t shape) const;
  /// Number of environment meshes.
  std::size_t numEnvironmentMeshes() const;
  /// Name of environment mesh @p i.
  const std::string& environmentName(std::size_t i) const;
  /// Total environment triangles.
  std::size_t environmentTriangles() const;
  /// Link indices of the end effector (padded by PaddingSettings::tool), sorted.
  const std::vector<int>& endEffector() const;
  /// Padding (m) of robot shape @p shape against environment mesh @p mesh (0: unpadded).
  double padding(std::size_t shape, std::size_t mesh) const;
  /// Padded shapes built (one per robot shape and distinct padding value > 0).
  std::size_t numPaddedShapes() const;

  /// FCL robot geometry and ACM (defined in src/collision; shared by withEnvironment models).
  struct Robot;
  /// FCL environment objects and their broadphase tree (defined in src/collision).
  struct Environment;
  /// Internal: the robot geometry (src/collision only).
  const Robot& robotGeometry() const { return *robot_geom_; }
  /// Internal: the environment (src/collision only).
  const Environment& environment() const { return *env_; }

 private:
  CollisionModel(std::shared_ptr<const robot::RobotModel> robot, CollisionSettings settings,
                 std::shared_ptr<const Robot> robot_geom, std::vector<EnvironmentMesh> environment);

  std::shared_ptr<const robot::RobotModel> robot_;
  CollisionSettings settings_;
  std::shared_ptr<const Robot> robot_geom_;
  std::shared_ptr<const Environment> env_;
};

}  // namespace placecover::collision
