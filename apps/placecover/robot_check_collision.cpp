#include "robot_check_collision.hpp"

#include <cstdio>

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
  std::printf("self-collision at transport: %s (%zu link pairs checked; ACM %s, %d samples)\n",
              hit ? ("COLLIDING " + report.first + " / " + report.second).c_str() : "free",
              cm.checkedLinkPairs().size(), info.from_cache ? "from cache" : "sampled",
              info.samples);
  if (!model->supportPolygon().empty()) {
    const Eigen::Vector3d com = robot::centerOfMass(*model, data);
    std::printf(
        "stability at transport: COM %.3f m inside the support polygon (margin %.3f m): "
        "%s\n",
        constraints::stabilityMargin(*model, com), model->stabilityMargin(),
        constraints::isStable(*model, com) ? "stable" : "UNSTABLE");
  }
}
}  // namespace placecover::app
