#pragma once
/// @file
/// Robot config YAML (docs/robot-config.md) -> RobotModel.

#include <filesystem>
#include <memory>

#include "placecover/robot/robot_model.hpp"

namespace placecover::io {

/// Loads a robot config YAML and the URDF (and SRDF) it names into a validated RobotModel.
/// @throws ParseError naming the YAML (or URDF) file and the bad key or element.
std::shared_ptr<const robot::RobotModel> loadRobotConfig(const std::filesystem::path& path);

}  // namespace placecover::io
