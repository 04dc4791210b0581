#include "robot_support.hpp"

#include <cmath>

#include "fuzz_support.hpp"
#include "placecover/robot/kinematics.hpp"

namespace placecover::fuzz {

void exerciseModel(const char* harness, const robot::RobotModel& model) {
  if (!std::isfinite(model.totalMass())) contractViolated(harness, "total mass is not finite");
  if (!model.lowerLimits().allFinite() || !model.upperLimits().allFinite()) {
    contractViolated(harness, "joint limits are not finite");
  }
  robot::RobotData data(model);
  robot::forwardKinematics(model, data, model.transport());
  robot::toolJacobian(model, data, model.transport());
  (void)robot::centerOfMass(model, data);
}

std::string boxStl() {
  const auto box = geometry::makeBox(Eigen::Vector3d(0.1, 0.1, 0.1));
  std::string out = "solid box\n";
  for (const auto& t : box.triangles) {
    out += "facet normal 0 0 0\nouter loop\n";
    for (int k = 0; k < 3; ++k) {
      const auto& v = box.vertices[static_cast<std::size_t>(t[k])];
      out += "vertex " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " +
             std::to_string(v.z()) + "\n";
    }
    out += "endloop\nendfacet\n";
  }
  return out + "endsolid box\n";
}

}  // namespace placecover::fuzz
