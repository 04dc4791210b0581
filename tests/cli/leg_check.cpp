// An independent check of a solution's mission legs (issue 24), run by tests/cli/export_test.sh
// on the small copies of the bundled scenarios:
//   leg_check SCENARIO.yaml SOLUTION.json
// Every found leg of solution.json `mission.legs` is re-checked from the stored path alone (not
// the planner's curves): its poses and four more between each two (x, y and yaw linear) with the
// scenario's real robot in its transport configuration against the scenario's environment,
// padded by the task's clearance as `plan` builds the world (collision::environmentContact: no
// contact, no padding touched; with the robot config's base.footprint that prism instead,
// collision::FootprintModel) and free of self-collision; the path runs from the base pose of
// its `from` to that of its `to`; a car's curvature stays within 1 / turning_radius and a
// Dubins car (reverse: false) never backs up; a diff drive only drives along its heading; the
// path times never decrease, the base never faster than max_speed between two poses. Prints
// one line per violation and a summary; exit 1 on a violation, 2 on bad input.
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "placecover/collision/collision.hpp"
#include "placecover/collision/footprint.hpp"
#include "placecover/io/scenario.hpp"
#include "placecover/io/scenario_run.hpp"
#include "placecover/pipeline/problem.hpp"
#include "placecover/robot/kinematics.hpp"

namespace {

using nlohmann::json;
using placecover::robot::BaseMotion;

struct Checker {
  std::vector<std::string> problems;
  void fail(const std::string& where, const std::string& what) {
    problems.push_back(where + ": " + what);
  }
};

Eigen::Isometry3d baseAt(double x, double y, double yaw, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

Eigen::Vector3d planarOf(const json& pose) {
  const auto& q = pose["quaternion_wxyz"];
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return {pose["x"].get<double>(), pose["y"].get<double>(),
          std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))};
}

int run(const std::string& scenario_file, const std::string& solution_file) {
  const placecover::io::Scenario scenario = placecover::io::loadScenario(scenario_file);
  std::ifstream in(solution_file);
  const json sol = json::parse(in);
  if (!sol.contains("mission") || sol["mission"].is_null()) {
    std::printf("no mission: nothing to check\n");
    return 0;
  }
  const auto& robot = scenario.robot;
  const placecover::pipeline::Problem problem = placecover::io::problemOf(scenario);
  const placecover::pipeline::PreparedWorld world =
      placecover::pipeline::prepareWorld(robot, problem.environment, scenario.config.task);
  const placecover::collision::CollisionModel& model = *world.collision;
  placecover::collision::CollisionData data(model);
  placecover::robot::RobotData rd(*robot);
  placecover::robot::forwardKinematics(*robot, rd, robot->transport());
  Checker c;
  if (placecover::collision::selfCollision(model, data, rd)) {
    c.fail("transport", "self collision");
  }
  const placecover::robot::BaseModel& base = robot->base();
  // With base.footprint the legs are planned with the footprint prism: check that instead.
  std::unique_ptr<placecover::collision::FootprintModel> footprint;
  if (base.footprint.given()) {
    const auto& fp = base.footprint;
    footprint = std::make_unique<placecover::collision::FootprintModel>(
        world.collision, fp.polygon, fp.bottom, fp.bottom + fp.height);
  }
  const json& partials = sol["partial_solutions"];
  const json& mission = sol["mission"];
  std::size_t poses = 0, legs = 0;
  for (std::size_t i = 0; i < mission["legs"].size(); ++i) {
    const json& leg = mission["legs"][i];
    const std::string where = solution_file + ": mission.legs[" + std::to_string(i) + "]";
    if (leg["time_s"].is_null()) continue;  // not found: nothing to drive
    ++legs;
    const json& path = leg["path"];
    const auto end = [&](int k) {
      if (k >= 0) return planarOf(partials[static_cast<std::size_t>(k)]["base_pose"]);
      const json& s = mission["start"];
      return Eigen::Vector3d(s[0], s[1], s[2]);
    };
    const int to = leg["to"], from = leg["from"];
    const double z =
        partials[static_cast<std::size_t>(to >= 0 ? to : from)]["base_pose"]["z"].get<double>();
    const auto pose = [&](std::size_t k) {
      return Eigen::Vector3d(path[k][0], path[k][1], path[k][2]);
    };
    for (const auto& [k, p] : {std::pair{from, pose(0)}, std::pair{to, pose(path.size() - 1)}}) {
      const Eigen::Vector3d e = end(k);
      if ((e.head<2>() - p.head<2>()).norm() > 1e-6 ||
          std::abs(std::remainder(e.z() - p.z(), 2 * M_PI)) > 1e-6) {
        c.fail(where, "does not end at the base pose of " + std::to_string(k));
      }
    }
    const std::vector<double> times = leg["path_time_s"];
    for (std::size_t k = 0; k < path.size(); ++k) {
      const Eigen::Vector3d b = pose(k);
      const Eigen::Vector3d a = k > 0 ? pose(k - 1) : b;
      const int n = k > 0 ? 5 : 1;
      for (int s = k > 0 ? 1 : 0; s < n; ++s) {
        const double f = k > 0 ? static_cast<double>(s) / (n - 1) : 0.0;
        const double yaw = a.z() + f * std::remainder(b.z() - a.z(), 2 * M_PI);
        const Eigen::Isometry3d X =
            baseAt(a.x() + f * (b.x() - a.x()), a.y() + f * (b.y() - a.y()), yaw, z);
        placecover::collision::CollisionReport report;
        if (footprint ? footprint->collides(X, &report)
                      : placecover::collision::environmentContact(model, data, rd, X, &report) !=
                            placecover::collision::EnvironmentContact::kNone) {
          c.fail(where, "pose " + std::to_string(k) + (s > 0 ? "+" + std::to_string(s) : "") +
                            ": " + report.first + " touches " + report.second + " (padding " +
                            std::to_string(report.padding) + " m)");
        }
        ++poses;
      }
      if (k == 0) continue;
      const Eigen::Vector2d d = b.head<2>() - a.head<2>();
      const double turn = std::abs(std::remainder(b.z() - a.z(), 2 * M_PI));
      const double dt = times[k] - times[k - 1];
      if (dt < 0) c.fail(where, "path time decreases at pose " + std::to_string(k));
      if (d.norm() > base.max_speed * dt * (1 + 1e-6) + 1e-9) {
        c.fail(where, "faster than max_speed before pose " + std::to_string(k));
      }
      if (base.motion == BaseMotion::kCar) {
        if (turn > d.norm() / base.turning_radius * 1.01 + 1e-9) {
          c.fail(where, "curvature above 1 / turning_radius before pose " + std::to_string(k));
        }
        const Eigen::Vector2d heading(std::cos(a.z()), std::sin(a.z()));
        if (!base.reverse && d.dot(heading) < -1e-9) {
          c.fail(where, "a Dubins car backs up before pose " + std::to_string(k));
        }
      }
      if (base.motion == BaseMotion::kDiffDrive && d.norm() > 1e-9) {
        const Eigen::Vector2d heading(std::cos(a.z()), std::sin(a.z()));
        const double side = std::abs(heading.x() * d.y() - heading.y() * d.x());
        if (side > 1e-6 * d.norm() + 1e-9) {
          c.fail(where, "a diff drive moves sideways before pose " + std::to_string(k));
        }
      }
    }
  }
  for (const auto& p : c.problems) std::printf("%s\n", p.c_str());
  std::printf("%zu legs, %zu poses checked, %zu violations\n", legs, poses, c.problems.size());
  return c.problems.empty() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: leg_check SCENARIO.yaml SOLUTION.json\n");
    return 2;
  }
  try {
    return run(argv[1], argv[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "leg_check: error: %s\n", e.what());
    return 2;
  }
}
