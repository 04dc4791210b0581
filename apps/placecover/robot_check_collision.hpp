#pragma once
#include <memory>

#include "placecover/robot/kinematics.hpp"

namespace placecover::app {
/// Prints the self-collision status of the robot at the configuration in @p data (FK done).
void printTransportCollision(const std::shared_ptr<const robot::RobotModel>& model,
                             const robot::RobotData& data);
}  // namespace placecover::app
