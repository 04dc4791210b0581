#pragma once
/// @file
/// What the two robot harnesses (fuzz_urdf, fuzz_robot) share.

#include <string>

#include "placecover/robot/robot_model.hpp"

namespace placecover::fuzz {

/// Kinematics, tool Jacobian and centre of mass of @p model at its transport configuration, after
/// checking that its total mass and joint limits are finite (docs/limits.md: finite values
/// everywhere, URDF included). A violation aborts (contractViolated).
void exerciseModel(const char* harness, const robot::RobotModel& model);

/// A 0.1 m box as ASCII STL: the mesh file every robot seed names ("mesh.stl").
std::string boxStl();

}  // namespace placecover::fuzz
