#pragma once
/// @file
/// URDF -> RobotDescription (urdfdom), with mesh paths resolved.

#include <filesystem>
#include <string>
#include <vector>

#include "placecover/robot/robot_model.hpp"

namespace placecover::robot {

/// Options of URDF loading.
struct UrdfOptions {
  /// Folders searched for "package://NAME/rest": ROOT/NAME/rest, then ROOT/rest.
  std::vector<std::filesystem::path> package_roots;
  /// When true, a referenced mesh file that does not exist is an error (default).
  bool require_meshes = true;
};

/// Parses a URDF file into a description with links, joints, limits, mimic, inertials, visual and
/// collision shapes. Mesh paths are made absolute (relative paths against the URDF's folder).
/// Planning data (base, tool, planning joints) is left empty for the robot config to fill; by
/// default base = root link, tool = last link of the longest chain, planning = all movable
/// non-mimic joints. @throws ParseError naming the file for malformed XML, floating or planar
/// joints, lower > upper limits, missing meshes.
RobotDescription loadUrdf(const std::filesystem::path& path, const UrdfOptions& options = {});

/// Same from a string; @p source names it in errors, @p base_dir resolves relative mesh paths.
RobotDescription parseUrdf(const std::string& xml, const std::string& source,
                           const std::filesystem::path& base_dir, const UrdfOptions& options = {});

/// Reads SRDF <disable_collisions link1= link2=/> pairs. @throws ParseError naming the file.
std::vector<std::pair<std::string, std::string>> loadSrdfDisabledCollisions(
    const std::filesystem::path& path);

}  // namespace placecover::robot
