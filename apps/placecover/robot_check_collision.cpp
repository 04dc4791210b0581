#include "robot_check_collision.hpp"

#include <cstdio>
#include <string>

#include "placecover/collision/collision.hpp"
#include "placecover/constraints/stability.hpp"

namespace placecover::app {
void printTransportCollision(const std::shared_ptr<const robot::RobotModel>& model,
                             const robot::RobotData& data) {
  const collision::CollisionModel cm(model);
  collision::CollisionData cd(cm);
  collision::CollisionReport report;
  const bool hit = collision::selfCollision(cm, cd, data, &report);
  const auto& info = cm.acmInfo();
  const std::string acm = model->acmMode() == robot::AcmMode::kConservative
                              ? std::string("conservative, not sampled")
                              : std::string(info.from_cache ? "from cache" : "sampled") + ", " +
                                    std::to_string(info.samples) + " samples";
  std::printf("self-collision at transport: %s (%zu link pairs checked; ACM %s)\n",
              hit ? ("COLLIDING " + report.first + " / " + report.second).c_str() : "free",
              cm.checkedLinkPairs().size(), acm.c_str());
  if (!model->supportPolygon().empty() && model->totalMass() <= 0.0) {
    std::printf(
        "stability at transport: not checked (the robot has no mass: no <inertial> in the "
        "URDF)\n");
  } else if (!model->supportPolygon().empty()) {
    const Eigen::Vector3d com = robot::centerOfMass(*model, data);
    std::printf(
        "stability at transport: COM %.3f m inside the support polygon (margin %.3f m): "
        "%s\n",
        constraints::stabilityMargin(*model, com), model->stabilityMargin(),
        constraints::isStable(*model, com) ? "stable" : "UNSTABLE");
  }
}
}  // namespace placecover::app
