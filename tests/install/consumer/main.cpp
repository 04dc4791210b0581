// Installed-package smoke test: `placecover_consumer ROBOT_YAML` loads a robot config, runs
// tool forward kinematics at the transport configuration and prints the tool pose.
#include <cstdio>
#include <exception>

#include "placecover/io/robot_config.hpp"
#include "placecover/robot/kinematics.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s ROBOT_YAML\n", argv[0]);
    return 2;
  }
  try {
    const auto model = placecover::io::loadRobotConfig(argv[1]);
    placecover::robot::RobotData data(*model);
    placecover::robot::toolForwardKinematics(*model, data, model->transport());
    const Eigen::Vector3d p_BT = data.X_BT.translation();
    std::printf("robot %s: %d dofs, %d planning joints\n", model->name().c_str(), model->numDofs(),
                model->numPlanning());
    std::printf("tool at transport: [%.4f, %.4f, %.4f]\n", p_BT.x(), p_BT.y(), p_BT.z());
    if (model->numPlanning() <= 0 || !p_BT.allFinite()) {
      std::fprintf(stderr, "unexpected model: no planning joints or a non-finite tool pose\n");
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
