#include "robot_check_collision.hpp"

#include <cstdio>

namespace placecover::app {
void printTransportCollision(const std::shared_ptr<const robot::RobotModel>& /*model*/,
                             const robot::RobotData& /*data*/) {
  std::printf("self-collision at transport: (collision layer pending)\n");
}
}  // namespace placecover::app
