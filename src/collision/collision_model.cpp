#include "placecover/collision/collision_model.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <set>
#include <tuple>

#include "fcl_types.hpp"
#include "placecover/core/error.hpp"
#include "placecover/core/log.hpp"
#include "placecover/geometry/convex_hull.hpp"

namespace placecover::collision {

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

std::vector<Eigen::Vector4d> planesOf(const geometry::TriangleMesh& hull) {
  std::vector<Eigen::Vector4d> planes;
  for (const Eigen::Vector3i& t : hull.triangles) {
    const Eigen::Vector3d& a = hull.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d n = (hull.vertices[static_cast<std::size_t>(t[1])] - a)
                                  .cross(hull.vertices[static_cast<std::size_t>(t[2])] - a)
                                  .normalized();
    planes.emplace_back(n.x(), n.y(), n.z(), n.dot(a));
  }
  return planes;
}

namespace {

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
      shape.type = s.type;
      shape.size = s.size;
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

// The shape grown by @p pad (m, > 0): it contains every point within pad of the shape. A box or
// mesh becomes its padded (bevelled) convex hull as a triangle surface (BVH-BVH queries are much
// cheaper than FCL's convex-vs-triangle GJK) with the hull's planes for the containment test.
std::shared_ptr<fcl::CollisionGeometryd> paddedGeometry(const RobotShape& shape, double pad,
                                                        std::vector<Eigen::Vector4d>& planes) {
  switch (shape.type) {
    case robot::ShapeType::kBox: {
      std::vector<Eigen::Vector3d> corners;
      for (int k = 0; k < 8; ++k) {
        corners.push_back(
            0.5 * shape.size.cwiseProduct(Eigen::Vector3d(
                      (k & 1) != 0 ? 1 : -1, (k & 2) != 0 ? 1 : -1, (k & 4) != 0 ? 1 : -1)));
      }
      const geometry::TriangleMesh hull = geometry::paddedConvexHull(corners, pad);
      planes = planesOf(hull);
      return makeBvh(hull);
    }
    case robot::ShapeType::kCylinder:
      return std::make_shared<fcl::Cylinderd>(shape.size.x() + pad, shape.size.y() + 2.0 * pad);
    case robot::ShapeType::kSphere:
      return std::make_shared<fcl::Sphered>(shape.size.x() + pad);
    case robot::ShapeType::kMesh: {
      const auto& bvh = static_cast<const Bvh&>(*shape.geometry);
      std::vector<Eigen::Vector3d> points(bvh.vertices, bvh.vertices + bvh.num_vertices);
      const geometry::TriangleMesh hull = geometry::paddedConvexHull(points, pad, false);
      planes = planesOf(hull);
      return makeBvh(hull);
    }
  }
  throw InvalidArgument("CollisionModel: unknown shape type");
}

void checkPadding(double v, const std::string& what) {
  if (!(v >= 0.0) || !std::isfinite(v)) {
    throw InvalidArgument("CollisionModel: expected a finite " + what + " >= 0, got " +
                          std::to_string(v));
  }
}

std::vector<int> resolveEndEffector(const robot::RobotModel& model, const PaddingSettings& pad) {
  if (!pad.tool_links) return endEffectorLinks(model);
  std::vector<int> links;
  for (const std::string& name : *pad.tool_links) {
    const int l = model.linkIndex(name);
    if (l < 0) {
      throw InvalidArgument("PaddingSettings::tool_links: robot '" + model.name() +
                            "' has no link '" + name + "'");
    }
    links.push_back(l);
  }
  std::sort(links.begin(), links.end());
  links.erase(std::unique(links.begin(), links.end()), links.end());
  return links;
}

// Groups the environment by clearance and builds the padded robot shapes each group needs.
void buildPadding(const robot::RobotModel& model, const PaddingSettings& pad,
                  const CollisionModel::Robot& robot_geom, CollisionModel::Environment& env) {
  checkPadding(pad.links, "clearance (PaddingSettings::links)");
  checkPadding(pad.tool, "tool clearance (PaddingSettings::tool)");
  env.end_effector = resolveEndEffector(model, pad);
  env.shape_is_tool.assign(robot_geom.shapes.size(), 0);
  for (std::size_t s = 0; s < robot_geom.shapes.size(); ++s) {
    env.shape_is_tool[s] = std::binary_search(env.end_effector.begin(), env.end_effector.end(),
                                              robot_geom.shapes[s].link)
                               ? 1
                               : 0;
  }
  const std::set<double> values(env.object_padding.begin(), env.object_padding.end());
  std::map<std::pair<int, double>, int> made;
  for (const double clearance : values) {
    EnvironmentGroup g;
    g.clearance = clearance;
    if (values.size() == 1) {
      g.manager = env.manager.get();
    } else {
      g.own_manager = std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>();
      for (std::size_t o = 0; o < env.objects.size(); ++o) {
        if (env.object_padding[o] == clearance) g.own_manager->registerObject(env.objects[o].get());
      }
      g.own_manager->setup();
      g.manager = g.own_manager.get();
    }
    g.padded_of_shape.assign(robot_geom.shapes.size(), -1);
    for (std::size_t s = 0; s < robot_geom.shapes.size(); ++s) {
      const double v = env.shape_is_tool[s] != 0 ? pad.tool : clearance;
      if (!(v > 0.0)) continue;
      const auto key = std::make_pair(static_cast<int>(s), v);
      auto it = made.find(key);
      if (it == made.end()) {
        RobotShape padded = robot_geom.shapes[s];
        padded.geometry = paddedGeometry(robot_geom.shapes[s], v, padded.planes);
        auto proto = std::make_unique<fcl::CollisionObjectd>(padded.geometry);
        const fcl::AABBd& box = padded.geometry->aabb_local;
        padded.aabb_center_S = box.center();
        padded.aabb_half_S = 0.5 * (box.max_ - box.min_);
        it = made.emplace(key, static_cast<int>(env.padded.size())).first;
        env.padded.push_back(std::move(padded));
        env.padded_amount.push_back(v);
        env.padded_prototypes.push_back(std::move(proto));
      }
      g.padded_of_shape[s] = it->second;
    }
    env.groups.push_back(std::move(g));
  }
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
    if (m.clearance) checkPadding(*m.clearance, "clearance of environment item '" + m.name + "'");
    auto obj = std::make_unique<fcl::CollisionObjectd>(makeBvh(m.mesh));
    obj->computeAABB();
    env->object_padding.push_back(m.clearance.value_or(settings.padding.links));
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
  buildPadding(model, settings.padding, robot_geom, *env);
  return env;
}

}  // namespace

std::vector<int> endEffectorLinks(const robot::RobotModel& robot) {
  const auto& joints = robot.joints();
  const auto& terms = robot.dofTerms();
  const auto moves = [&](const robot::Joint& j) {
    return j.type != robot::JointType::kFixed && !terms[static_cast<std::size_t>(j.dof)].empty();
  };
  std::vector<char> in(robot.links().size(), 0);
  std::vector<int> todo{robot.tool().link};
  in[static_cast<std::size_t>(robot.tool().link)] = 1;
  while (!todo.empty()) {
    const int l = todo.back();
    todo.pop_back();
    for (const robot::Joint& j : joints) {
      if (moves(j) || (j.parent_link != l && j.child_link != l)) continue;
      const int other = j.parent_link == l ? j.child_link : j.parent_link;
      if (in[static_cast<std::size_t>(other)] == 0) {
        in[static_cast<std::size_t>(other)] = 1;
        todo.push_back(other);
      }
    }
  }
  std::vector<int> links;
  for (std::size_t l = 0; l < in.size(); ++l) {
    if (in[l] != 0) links.push_back(static_cast<int>(l));
  }
  return links;
}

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
const std::vector<int>& CollisionModel::endEffector() const { return env_->end_effector; }
double CollisionModel::padding(std::size_t shape, std::size_t mesh) const {
  const double clearance = env_->object_padding.at(mesh);
  return env_->shape_is_tool.at(shape) != 0 ? settings_.padding.tool : clearance;
}
std::size_t CollisionModel::numPaddedShapes() const { return env_->padded.size(); }

}  // namespace placecover::collision
