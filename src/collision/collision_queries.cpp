#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "fcl_types.hpp"
#include "placecover/collision/collision.hpp"
#include "placecover/core/error.hpp"

namespace placecover::collision {

CollisionData::CollisionData() = default;
CollisionData::~CollisionData() = default;
CollisionData::CollisionData(CollisionData&& other) noexcept = default;
CollisionData& CollisionData::operator=(CollisionData&& other) noexcept = default;

CollisionData::CollisionData(const CollisionModel& model) : impl_(std::make_unique<Impl>()) {
  initData(model.robotGeometry(), *impl_);
  initPadded(model.environment(), *impl_);
}

void initPadded(const CollisionModel::Environment& env, CollisionData::Impl& data) {
  if (data.env == &env) return;
  data.env = &env;
  data.padded.clear();
  data.padded.reserve(env.padded_prototypes.size());
  for (const auto& proto : env.padded_prototypes) data.padded.emplace_back(*proto);
}

void initData(const CollisionModel::Robot& robot, CollisionData::Impl& data) {
  data.robot = &robot;
  data.objects.clear();
  data.objects.reserve(robot.prototypes.size());
  for (const auto& proto : robot.prototypes) data.objects.emplace_back(*proto);
  data.request.num_max_contacts = 1;
  data.request.enable_contact = false;
  data.result.clear();
}

CollisionData::CollisionData(const CollisionData& other)
    : impl_(other.impl_ ? std::make_unique<Impl>(*other.impl_) : nullptr) {}

CollisionData& CollisionData::operator=(const CollisionData& other) {
  if (this != &other) impl_ = other.impl_ ? std::make_unique<Impl>(*other.impl_) : nullptr;
  return *this;
}

void updatePoses(const CollisionModel::Robot& robot, CollisionData::Impl& data,
                 const robot::RobotData& robot_data, const Eigen::Isometry3d& X_QB) {
  for (std::size_t s = 0; s < robot.shapes.size(); ++s) {
    const RobotShape& shape = robot.shapes[s];
    data.objects[s].setPose(
        X_QB * robot_data.X_BL[static_cast<std::size_t>(shape.link)] * shape.X_LS, shape);
  }
}

bool shapesCollide(CollisionData::Impl& data, int i, int j) {
  const RobotObject& a = data.objects[static_cast<std::size_t>(i)];
  const RobotObject& b = data.objects[static_cast<std::size_t>(j)];
  if (!a.getAABB().overlap(b.getAABB())) return false;
  data.result.clear();
  fcl::collide(&a, &b, data.request, data.result);
  return data.result.isCollision();
}

bool insidePaddedHull(const fcl::CollisionObjectd& robot, const RobotShape& shape,
                      const fcl::CollisionObjectd& env) {
  const fcl::AABBd& a = env.getAABB();
  const fcl::AABBd& b = robot.getAABB();
  if (!((a.min_.array() >= b.min_.array()).all() && (a.max_.array() <= b.max_.array()).all())) {
    return false;
  }
  const auto* bvh = dynamic_cast<const fcl::BVHModel<fcl::OBBRSSd>*>(env.collisionGeometry().get());
  if (bvh == nullptr) return false;
  const Eigen::Isometry3d X_SE(robot.getTransform().inverse() * env.getTransform());
  for (int v = 0; v < bvh->num_vertices; ++v) {
    const Eigen::Vector3d p = X_SE * bvh->vertices[v];
    if (std::all_of(shape.planes.begin(), shape.planes.end(),
                    [&](const Eigen::Vector4d& pl) { return pl.head<3>().dot(p) <= pl[3]; })) {
      return true;
    }
  }
  return false;
}

namespace {

CollisionData::Impl& checkedData(const CollisionModel& model, CollisionData& data,
                                 const robot::RobotData& robot_data, const char* function) {
  if (!data.valid() || data.impl().robot != &model.robotGeometry()) {
    throw InvalidArgument(std::string(function) +
                          ": CollisionData was not built for this CollisionModel");
  }
  if (robot_data.X_BL.size() != model.robot().links().size()) {
    throw InvalidArgument(std::string(function) + ": expected RobotData with " +
                          std::to_string(model.robot().links().size()) + " link poses, got " +
                          std::to_string(robot_data.X_BL.size()));
  }
  return data.impl();
}

const std::string& linkName(const CollisionModel& model, int shape) {
  return model.robot()
      .links()[static_cast<std::size_t>(model.shapeLink(static_cast<std::size_t>(shape)))]
      .name;
}

const std::string& envName(const CollisionModel::Environment& env, const fcl::CollisionObjectd* o) {
  for (std::size_t i = 0; i < env.objects.size(); ++i) {
    if (env.objects[i].get() == o) return env.names[i];
  }
  static const std::string kUnknown = "?";
  return kUnknown;
}

struct EnvCollide {
  CollisionData::Impl* data = nullptr;
  const fcl::CollisionObjectd* robot = nullptr;
  const fcl::CollisionObjectd* hit = nullptr;
  const RobotShape* padded = nullptr;  ///< a padded hull (planes set) checked as a surface
};

bool envCollideCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* cdata) {
  auto* c = static_cast<EnvCollide*>(cdata);
  c->data->result.clear();
  fcl::collide(o1, o2, c->data->request, c->data->result);
  const fcl::CollisionObjectd* other = (o1 == c->robot) ? o2 : o1;
  if (!c->data->result.isCollision() &&
      (c->padded == nullptr || !insidePaddedHull(*c->robot, *c->padded, *other))) {
    return false;
  }
  c->hit = other;
  return true;
}

struct EnvDistance {
  CollisionData::Impl* data = nullptr;
  const fcl::CollisionObjectd* robot = nullptr;
  const fcl::CollisionObjectd* closest = nullptr;
  double min_distance = std::numeric_limits<double>::infinity();
};

bool envDistanceCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* cdata,
                         double& dist) {
  auto* c = static_cast<EnvDistance*>(cdata);
  c->data->distance_result.clear();
  const double d =
      std::max(0.0, fcl::distance(o1, o2, c->data->distance_request, c->data->distance_result));
  if (d < c->min_distance) {
    c->min_distance = d;
    c->closest = (o1 == c->robot) ? o2 : o1;
  }
  dist = std::min(dist, d);
  return d <= 0.0;
}

struct EnvWithin {
  CollisionData::Impl* data = nullptr;
  const fcl::CollisionObjectd* robot = nullptr;
  double clearance = 0.0;
  const fcl::CollisionObjectd* hit = nullptr;
  double distance = 0.0;
};

// Broadphase collide over the inflated robot AABB: every candidate pair gets a distance query;
// true (stop) at the first pair closer than the clearance.
bool envWithinCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* cdata) {
  auto* c = static_cast<EnvWithin*>(cdata);
  c->data->distance_result.clear();
  const double d = fcl::distance(o1, o2, c->data->distance_request, c->data->distance_result);
  if (!(d < c->clearance)) return false;  // FCL reports -1 for intersecting pairs: closer
  c->hit = (o1 == c->robot) ? o2 : o1;
  c->distance = std::max(0.0, d);
  return true;
}

}  // namespace

bool selfCollision(const CollisionModel& model, CollisionData& data,
                   const robot::RobotData& robot_data, CollisionReport* report) {
  CollisionData::Impl& d = checkedData(model, data, robot_data, "selfCollision");
  const CollisionModel::Robot& robot = model.robotGeometry();
  if (robot.checked_shapes.empty()) return false;
  updatePoses(robot, d, robot_data, Eigen::Isometry3d::Identity());
  for (const auto& [i, j] : robot.checked_shapes) {
    if (shapesCollide(d, i, j)) {
      if (report != nullptr) {
        report->first = linkName(model, i);
        report->second = linkName(model, j);
        report->distance = 0.0;
      }
      return true;
    }
  }
  return false;
}

EnvironmentContact environmentContact(const CollisionModel& model, CollisionData& data,
                                      const robot::RobotData& robot_data,
                                      const Eigen::Isometry3d& X_WB, CollisionReport* report) {
  CollisionData::Impl& d = checkedData(model, data, robot_data, "environmentContact");
  const CollisionModel::Environment& env = model.environment();
  if (env.objects.empty() || env.checked_shapes.empty()) return EnvironmentContact::kNone;
  initPadded(env, d);
  updatePoses(model.robotGeometry(), d, robot_data, X_WB);
  for (int s : env.checked_shapes) {
    const auto su = static_cast<std::size_t>(s);
    for (const EnvironmentGroup& g : env.groups) {
      const int k = g.padded_of_shape[su];
      RobotObject* obj = &d.objects[su];
      const RobotShape* padded = nullptr;
      if (k >= 0) {
        obj = &d.padded[static_cast<std::size_t>(k)];
        padded = &env.padded[static_cast<std::size_t>(k)];
        obj->setPose(d.objects[su].getTransform(), *padded);
        if (padded->planes.empty()) padded = nullptr;
      }
      EnvCollide c{&d, obj, nullptr, padded};
      g.manager->collide(obj, &c, &envCollideCallback);
      if (c.hit == nullptr) continue;
      const double padding = k >= 0 ? env.padded_amount[static_cast<std::size_t>(k)] : 0.0;
      if (report != nullptr) {
        report->first = linkName(model, s);
        report->second = envName(env, c.hit);
        report->distance = 0.0;
        report->padding = padding;
      }
      return k >= 0 ? EnvironmentContact::kPadding : EnvironmentContact::kContact;
    }
  }
  return EnvironmentContact::kNone;
}

bool environmentCollision(const CollisionModel& model, CollisionData& data,
                          const robot::RobotData& robot_data, const Eigen::Isometry3d& X_WB,
                          CollisionReport* report) {
  return environmentContact(model, data, robot_data, X_WB, report) != EnvironmentContact::kNone;
}

bool environmentWithin(const CollisionModel& model, CollisionData& data,
                       const robot::RobotData& robot_data, const Eigen::Isometry3d& X_WB,
                       double clearance, CollisionReport* report) {
  CollisionData::Impl& d = checkedData(model, data, robot_data, "environmentWithin");
  if (!(clearance > 0.0) || !std::isfinite(clearance)) {
    throw InvalidArgument("environmentWithin: expected a finite clearance > 0, got " +
                          std::to_string(clearance));
  }
  const CollisionModel::Environment& env = model.environment();
  if (env.objects.empty() || env.checked_shapes.empty()) return false;
  const CollisionModel::Robot& robot = model.robotGeometry();
  updatePoses(robot, d, robot_data, X_WB);
  bool within = false;
  for (int s : env.checked_shapes) {
    RobotObject& obj = d.objects[static_cast<std::size_t>(s)];
    obj.inflateAabb(clearance);
    EnvWithin c{&d, &obj, clearance, nullptr, 0.0};
    env.manager->collide(&obj, &c, &envWithinCallback);
    obj.setPose(obj.getTransform(), robot.shapes[static_cast<std::size_t>(s)]);  // tight AABB
    if (c.hit != nullptr) {
      if (report != nullptr) {
        report->first = linkName(model, s);
        report->second = envName(env, c.hit);
        report->distance = c.distance;
      }
      within = true;
      break;
    }
  }
  return within;
}

double environmentDistance(const CollisionModel& model, CollisionData& data,
                           const robot::RobotData& robot_data, const Eigen::Isometry3d& X_WB,
                           CollisionReport* report) {
  CollisionData::Impl& d = checkedData(model, data, robot_data, "environmentDistance");
  const CollisionModel::Environment& env = model.environment();
  double best = std::numeric_limits<double>::infinity();
  if (env.objects.empty()) return best;
  updatePoses(model.robotGeometry(), d, robot_data, X_WB);
  for (int s : env.checked_shapes) {
    RobotObject& obj = d.objects[static_cast<std::size_t>(s)];
    EnvDistance c{&d, &obj, nullptr};
    env.manager->distance(&obj, &c, &envDistanceCallback);
    if (c.closest != nullptr && c.min_distance < best) {
      best = c.min_distance;
      if (report != nullptr) {
        report->first = linkName(model, s);
        report->second = envName(env, c.closest);
        report->distance = best;
      }
    }
    if (best <= 0.0) break;
  }
  return best;
}

}  // namespace placecover::collision
