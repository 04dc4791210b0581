#include "placecover/collision/footprint.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "fcl_types.hpp"
#include "placecover/core/error.hpp"
#include "placecover/geometry/convex_hull.hpp"

namespace placecover::collision {

/// Per clearance group of the environment: the prism padded by the group's clearance.
struct FootprintModel::Impl {
  std::vector<RobotShape> shapes;  ///< per group: hull geometry, local AABB and planes
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> prototypes;  ///< per group
};

namespace {

struct FootprintCollide {
  const fcl::CollisionObjectd* prism = nullptr;
  const RobotShape* shape = nullptr;
  const fcl::CollisionObjectd* hit = nullptr;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
};

bool footprintCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* cdata) {
  auto* c = static_cast<FootprintCollide*>(cdata);
  c->result.clear();
  fcl::collide(o1, o2, c->request, c->result);
  const fcl::CollisionObjectd* other = (o1 == c->prism) ? o2 : o1;
  if (!c->result.isCollision() && !insidePaddedHull(*c->prism, *c->shape, *other)) return false;
  c->hit = other;
  return true;
}

}  // namespace

FootprintModel::FootprintModel(std::shared_ptr<const CollisionModel> model,
                               const std::vector<Eigen::Vector2d>& polygon, double bottom,
                               double top)
    : model_(std::move(model)), impl_(std::make_unique<Impl>()) {
  if (!model_) throw InvalidArgument("FootprintModel: null collision model");
  if (polygon.size() < 3 || !(bottom < top) || !std::isfinite(bottom) || !std::isfinite(top)) {
    throw InvalidArgument(
        "FootprintModel: expected a polygon of >= 3 points and finite bottom < top");
  }
  double area = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
    area += a.x() * b.y() - a.y() * b.x();
    radius_ = std::max(radius_, a.norm());
  }
  if (!(std::abs(area) > 1e-12)) throw InvalidArgument("FootprintModel: degenerate polygon");
  std::vector<Eigen::Vector3d> corners;
  for (const Eigen::Vector2d& p : polygon) {
    corners.emplace_back(p.x(), p.y(), bottom);
    corners.emplace_back(p.x(), p.y(), top);
  }
  for (const EnvironmentGroup& g : model_->environment().groups) {
    RobotShape shape;
    shape.type = robot::ShapeType::kMesh;
    const geometry::TriangleMesh hull = g.clearance > 0.0
                                            ? geometry::paddedConvexHull(corners, g.clearance)
                                            : geometry::convexHull(corners);
    shape.planes = planesOf(hull);
    shape.geometry = makeBvh(hull);
    // FCL's constructor computes the geometry's local AABB (a write: single-threaded here).
    impl_->prototypes.push_back(std::make_unique<fcl::CollisionObjectd>(shape.geometry));
    const fcl::AABBd& box = shape.geometry->aabb_local;
    shape.aabb_center_S = box.center();
    shape.aabb_half_S = 0.5 * (box.max_ - box.min_);
    impl_->shapes.push_back(std::move(shape));
  }
}

FootprintModel::~FootprintModel() = default;

bool FootprintModel::collides(const Eigen::Isometry3d& X_WB, CollisionReport* report) const {
  const CollisionModel::Environment& env = model_->environment();
  for (std::size_t k = 0; k < env.groups.size(); ++k) {
    RobotObject prism(*impl_->prototypes[k]);
    prism.setPose(X_WB, impl_->shapes[k]);
    FootprintCollide c;
    c.prism = &prism;
    c.shape = &impl_->shapes[k];
    c.request.num_max_contacts = 1;
    c.request.enable_contact = false;
    env.groups[k].manager->collide(&prism, &c, &footprintCallback);
    if (c.hit == nullptr) continue;
    if (report != nullptr) {
      report->first = "footprint";
      report->second = "?";
      for (std::size_t i = 0; i < env.objects.size(); ++i) {
        if (env.objects[i].get() == c.hit) report->second = env.names[i];
      }
      report->distance = 0.0;
      report->padding = env.groups[k].clearance;
    }
    return true;
  }
  return false;
}

geometry::TriangleMesh environmentMesh(const CollisionModel& model, std::size_t i) {
  const CollisionModel::Environment& env = model.environment();
  if (i >= env.objects.size())
    throw InvalidArgument("environmentMesh: no item " + std::to_string(i));
  geometry::TriangleMesh mesh;
  const fcl::CollisionObjectd& obj = *env.objects[i];
  const auto* bvh = dynamic_cast<const fcl::BVHModel<fcl::OBBRSSd>*>(obj.collisionGeometry().get());
  if (bvh == nullptr) return mesh;
  const Eigen::Isometry3d X(obj.getTransform());
  for (int v = 0; v < bvh->num_vertices; ++v) mesh.vertices.push_back(X * bvh->vertices[v]);
  for (int t = 0; t < bvh->num_tris; ++t) {
    const fcl::Triangle& tri = bvh->tri_indices[t];
    mesh.triangles.emplace_back(static_cast<int>(tri[0]), static_cast<int>(tri[1]),
                                static_cast<int>(tri[2]));
  }
  return mesh;
}

}  // namespace placecover::collision
