#pragma once
// Shared helpers of the reachability tests: the planar 2R arm as a collision model, quick builds.

#include <memory>

#include "../support/test_robots.hpp"
#include "placecover/collision/collision_model.hpp"
#include "placecover/reachability/map_build.hpp"

namespace placecover::testing {

inline constexpr double kL1 = 0.6;
inline constexpr double kL2 = 0.4;

/// A collision model without ACM sampling or cache (the test arms have no shapes).
inline std::shared_ptr<const collision::CollisionModel> collisionOf(robot::RobotDescription d) {
  collision::CollisionSettings cs;
  cs.acm_samples = 0;
  cs.use_cache = false;
  return std::make_shared<const collision::CollisionModel>(
      std::make_shared<const robot::RobotModel>(std::move(d)),
      std::vector<collision::EnvironmentMesh>{}, cs);
}

/// The 2R arm with l1 = 0.6 m, l2 = 0.4 m: its workspace is the annulus 0.2 <= r <= 1.0.
inline std::shared_ptr<const collision::CollisionModel> planarArm() {
  return collisionOf(planar2R(kL1, kL2));
}

/// Settings of a small, fast build.
inline reachability::BuildSettings quickSettings(std::uint64_t samples, int threads = 2) {
  reachability::BuildSettings s;
  s.resolution = 0.05;
  s.samples = samples;
  s.seed = 7;
  s.threads = threads;
  return s;
}

}  // namespace placecover::testing
