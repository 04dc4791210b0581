// `placecover robot check ROBOT.yaml`: load a robot and print what the planner will see.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <vector>

#include "commands.hpp"
#include "placecover/core/rng.hpp"
#include "placecover/core/timer.hpp"
#include "placecover/geometry/se3.hpp"
#include "placecover/io/robot_config.hpp"
#include "placecover/robot/ik.hpp"
#include "placecover/robot/kinematics.hpp"
#include "robot_check_collision.hpp"

namespace placecover::app {

namespace {
const char* typeName(robot::JointType t) {
  switch (t) {
    case robot::JointType::kFixed:
      return "fixed";
    case robot::JointType::kRevolute:
      return "revolute";
    case robot::JointType::kContinuous:
      return "continuous";
    case robot::JointType::kPrismatic:
      return "prismatic";
  }
  return "?";
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

void printTimings(const robot::RobotModel& model) {
  robot::RobotData data(model);
  Rng rng(1);
  Eigen::VectorXd q(model.numPlanning());
  constexpr int kFk = 20000;
  std::vector<Eigen::VectorXd> qs(64);
  for (auto& qi : qs) robot::randomConfiguration(model, rng, qi);
  Stopwatch sw;
  double sink = 0;
  for (int i = 0; i < kFk; ++i) {
    robot::toolJacobian(model, data, qs[static_cast<std::size_t>(i) % qs.size()]);
    sink += data.X_BT.translation().x();
  }
  const double t_fkj = sw.seconds() / kFk;
  robot::IkSolver ik(model);
  std::vector<double> times;
  int ok = 0;
  constexpr int kIk = 200;
  for (int i = 0; i < kIk; ++i) {
    robot::randomConfiguration(model, rng, q);
    robot::toolForwardKinematics(model, data, q);
    robot::IkTarget t;
    t.kind = robot::IkTaskKind::kPositionAxis;
    t.p_BT = data.X_BT.translation();
    t.direction_B = data.X_BT.linear() * model.tool().axis_T;
    t.axis_tolerance = 0.1;
    Stopwatch s2;
    const auto r = ik.solve(data, t, model.transport(), rng);
    times.push_back(s2.seconds());
    ok += r.ok() ? 1 : 0;
  }
  std::printf("timings: FK+Jacobian %.2f us; IK position+axis %d/%d solved, median %.1f us%s\n",
              t_fkj * 1e6, ok, kIk, median(times) * 1e6, sink == 1e300 ? " " : "");
}
}  // namespace

void addRobotCommands(CLI::App& app, int& exit_code) {
  auto* robot_cmd = app.add_subcommand("robot", "inspect robot models");
  robot_cmd->require_subcommand(1);
  auto* check = robot_cmd->add_subcommand("check", "load a robot config and print a summary");
  static std::string path;
  check->add_option("ROBOT", path, "robot config YAML")->required();
  check->callback([&exit_code] {
    const auto model = io::loadRobotConfig(path);
    std::printf("robot %s (%s)\n", model->name().c_str(), path.c_str());
    std::printf("links %zu, joints %zu, dofs %d, planning joints %d, mass %.1f kg\n",
                model->links().size(), model->joints().size(), model->numDofs(),
                model->numPlanning(), model->totalMass());
    std::printf("%-24s %-10s %12s %12s %s\n", "joint", "type", "lower", "upper", "role");
    const auto& planning = model->planningJoints();
    for (std::size_t j = 0; j < model->joints().size(); ++j) {
      const auto& jt = model->joints()[j];
      if (jt.type == robot::JointType::kFixed) continue;
      const bool is_planning =
          std::find(planning.begin(), planning.end(), static_cast<int>(j)) != planning.end();
      std::printf("%-24s %-10s %12.4f %12.4f %s\n", jt.name.c_str(), typeName(jt.type), jt.lower,
                  jt.upper, is_planning ? "planning" : "locked/coupled");
    }
    const auto& tool = model->tool();
    std::printf("base link %s; tool link %s, axis (%.3f %.3f %.3f)\n",
                model->links()[static_cast<std::size_t>(model->baseLink())].name.c_str(),
                model->links()[static_cast<std::size_t>(tool.link)].name.c_str(), tool.axis_T.x(),
                tool.axis_T.y(), tool.axis_T.z());
    robot::RobotData data(*model);
    robot::forwardKinematics(*model, data, model->transport());
    const Eigen::Vector3d p = data.X_BT.translation();
    const Eigen::Vector3d rpy = geometry::rpyFromRotation(data.X_BT.linear());
    std::printf("tool pose at transport: xyz (%.4f %.4f %.4f) m, rpy (%.4f %.4f %.4f) rad\n", p.x(),
                p.y(), p.z(), rpy.x(), rpy.y(), rpy.z());
    const Eigen::Vector3d com = robot::centerOfMass(*model, data);
    std::printf("centre of mass at transport: (%.3f %.3f %.3f) m\n", com.x(), com.y(), com.z());
    printTransportCollision(model, data);
    printTimings(*model);
    exit_code = kExitOk;
  });
}

}  // namespace placecover::app
