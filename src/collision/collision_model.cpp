#include "placecover/collision/collision_model.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>

#include <cstdint>
#include <cstdlib>
#include <map>
#include <tuple>

#include "fcl_types.hpp"
#include "placecover/core/error.hpp"
#include "placecover/core/log.hpp"

namespace placecover::collision {
namespace {

using Bvh = fcl::BVHModel<fcl::OBBRSSd>;

std::shared_ptr<Bvh> makeBvh(const geometry::TriangleMesh& mesh) {
  std::vector<fcl::Vector3d> points(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const Eigen::Vector3i& t : mesh.triangles) {
    triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                           static_cast<std::size_t>(t[2]));
  }
  auto bvh = std::make_shared<Bvh>();
  bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
  bvh->addSubModel(points, triangles);
  bvh->endModel();
  return bvh;
}

using MeshKey = std::tuple<std::string, double, double, double>;

std::shared_ptr<fcl::CollisionGeometryd> makeGeometry(
    const robot::Shape& shape,
    std::map<MeshKey, std::shared_ptr<fcl::CollisionGeometryd>>& meshes) {
  switch (shape.type) {
    case robot::ShapeType::kBox:
      return std::make_shared<fcl::Boxd>(shape.size.x(), shape.size.y(), shape.size.z());
    case robot::ShapeType::kCylinder:
      return std::make_shared<fcl::Cylinderd>(shape.size.x(), shape.size.y());
    case robot::ShapeType::kSphere:
      return std::make_shared<fcl::Sphered>(shape.size.x());
    case robot::ShapeType::kMesh: {
      const MeshKey key{shape.mesh_path.string(), shape.scale.x(), shape.scale.y(),
                        shape.scale.z()};
      auto it = meshes.find(key);
      if (it == meshes.end()) {
        it = meshes.emplace(key, makeBvh(geometry::loadMesh(shape.mesh_path, shape.scale))).first;
      }
      return it->second;
    }
  }
  throw InvalidArgument("CollisionModel: unknown shape type");
}

bool degenerate(const robot::Shape& shape) {
  switch (shape.type) {
    case robot::ShapeType::kBox:
      return !(shape.size.minCoeff() > 0.0);
    case robot::ShapeType::kCylinder:
      return !(shape.size.x() > 0.0 && shape.size.y() > 0.0);
    case robot::ShapeType::kSphere:
      return !(shape.size.x() > 0.0);
    case robot::ShapeType::kMesh:
      return false;
  }
  return true;
}

std::shared_ptr<CollisionModel::Robot> buildRobot(const robot::RobotModel& model,
                                                  const CollisionSettings& settings) {
  auto geom = std::make_shared<CollisionModel::Robot>();
  std::map<MeshKey, std::shared_ptr<fcl::CollisionGeometryd>> meshes;
  const auto& links = model.links();
  geom->link_shapes.resize(links.size());
  for (std::size_t l = 0; l < links.size(); ++l) {
    for (const robot::Shape& s : links[l].collisions) {
      if (degenerate(s)) {
        log::warn("CollisionModel: robot '" + model.name() + "': link '" + links[l].name +
                  "' has a collision shape of zero size; ignored");
        continue;
      }
      RobotShape shape;
      shape.link = static_cast<int>(l);
      shape.X_LS = s.X_LS;
      shape.geometry = makeGeometry(s, meshes);
      // FCL's constructor computes the geometry's local AABB (a write: single-threaded here).
      auto proto = std::make_unique<fcl::CollisionObjectd>(shape.geometry);
      const fcl::AABBd& box = shape.geometry->aabb_local;
      shape.aabb_center_S = box.center();
      shape.aabb_half_S = 0.5 * (box.max_ - box.min_);
      geom->link_shapes[l].push_back(static_cast<int>(geom->shapes.size()));
      geom->shapes.push_back(std::move(shape));
      geom->prototypes.push_back(std::move(proto));
    }
  }
  buildAcm(model, settings, *geom);
  return geom;
}

std::shared_ptr<CollisionModel::Environment> buildEnvironment(
    const robot::RobotModel& model, const CollisionSettings& settings,
    const CollisionModel::Robot& robot_geom, std::vector<EnvironmentMesh> environment) {
  auto env = std::make_shared<CollisionModel::Environment>();
  env->manager = std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>();
  for (EnvironmentMesh& m : environment) {
    if (m.mesh.empty()) {
      throw InvalidArgument("CollisionModel: environment mesh '" + m.name + "' has no triangle");
    }
    auto obj = std::make_unique<fcl::CollisionObjectd>(makeBvh(m.mesh));
    obj->computeAABB();
    env->names.push_back(std::move(m.name));
    env->triangles += m.mesh.size();
    env->manager->registerObject(obj.get());
    env->objects.push_back(std::move(obj));
  }
  env->manager->setup();

  std::vector<char> ignored(model.links().size(), 0);
  for (const std::string& name : settings.environment_ignored_links) {
    const int l = model.linkIndex(name);
    if (l < 0) {
      throw InvalidArgument("CollisionSettings::environment_ignored_links: robot '" + model.name() +
                            "' has no link '" + name + "'");
    }
    ignored[static_cast<std::size_t>(l)] = 1;
  }
  // Tool side first: distal links are the likeliest to touch the environment.
  for (std::size_t s = robot_geom.shapes.size(); s-- > 0;) {
    if (!ignored[static_cast<std::size_t>(robot_geom.shapes[s].link)]) {
      env->checked_shapes.push_back(static_cast<int>(s));
    }
  }
  return env;
}

}  // namespace

std::filesystem::path defaultCacheDir() {
  if (const char* dir = std::getenv("PLACECOVER_CACHE_DIR"); dir != nullptr && *dir != '\0') {
    return dir;
  }
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0') {
    return std::filesystem::path(xdg) / "placecover";
  }
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    return std::filesystem::path(home) / ".cache" / "placecover";
  }
  return std::filesystem::temp_directory_path() / "placecover";
}

CollisionModel::CollisionModel(std::shared_ptr<const robot::RobotModel> robot,
                               std::vector<EnvironmentMesh> environment, CollisionSettings settings)
    : robot_(std::move(robot)), settings_(std::move(settings)) {
  if (!robot_) throw InvalidArgument("CollisionModel: robot model is null");
  robot_geom_ = buildRobot(*robot_, settings_);
  env_ = buildEnvironment(*robot_, settings_, *robot_geom_, std::move(environment));
}

CollisionModel::CollisionModel(std::shared_ptr<const robot::RobotModel> robot,
                               CollisionSettings settings, std::shared_ptr<const Robot> robot_geom,
                               std::vector<EnvironmentMesh> environment)
    : robot_(std::move(robot)), settings_(std::move(settings)), robot_geom_(std::move(robot_geom)) {
  env_ = buildEnvironment(*robot_, settings_, *robot_geom_, std::move(environment));
}

CollisionModel::~CollisionModel() = default;

std::shared_ptr<const CollisionModel> CollisionModel::withEnvironment(
    std::vector<EnvironmentMesh> environment) const {
  return std::shared_ptr<const CollisionModel>(
      new CollisionModel(robot_, settings_, robot_geom_, std::move(environment)));
}

const AllowedCollisionMatrix& CollisionModel::acm() const { return robot_geom_->acm; }
const AcmInfo& CollisionModel::acmInfo() const { return robot_geom_->acm_info; }
const std::vector<std::pair<int, int>>& CollisionModel::checkedLinkPairs() const {
  return robot_geom_->checked_links;
}
std::size_t CollisionModel::numCheckedShapePairs() const {
  return robot_geom_->checked_shapes.size();
}
std::size_t CollisionModel::numRobotShapes() const { return robot_geom_->shapes.size(); }
int CollisionModel::shapeLink(std::size_t shape) const {
  return robot_geom_->shapes.at(shape).link;
}
std::size_t CollisionModel::numEnvironmentMeshes() const { return env_->names.size(); }
const std::string& CollisionModel::environmentName(std::size_t i) const {
  return env_->names.at(i);
}
std::size_t CollisionModel::environmentTriangles() const { return env_->triangles; }

}  // namespace placecover::collision
