// The project's robots (robots/humanoid, robots/manlift): their maps cover what their arms reach
// and nothing beyond the maximal reach.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "placecover/collision/collision.hpp"
#include "placecover/core/rng.hpp"
#include "placecover/io/robot_config.hpp"
#include "placecover/reachability/map_build.hpp"
#include "placecover/robot/ik.hpp"

namespace placecover::reachability {
namespace {

std::filesystem::path robotFile(const std::string& name) {
  return std::filesystem::path(PLACECOVER_SOURCE_DIR) / "robots" / name / "robot.yaml";
}

// Origin of the first moving joint of the tool chain (fixed in the base frame) and an upper bound
// of the tool's distance from it: the summed joint offsets, prismatic travel and tool offset.
std::pair<Eigen::Vector3d, double> reachBound(const robot::RobotModel& model) {
  robot::RobotData data(model);
  robot::toolJacobian(model, data, model.transport());
  const auto& chain = model.toolChain();
  std::size_t first = 0;
  while (first < chain.size() && model.joints()[static_cast<std::size_t>(chain[first])].dof < 0) {
    ++first;
  }
  double bound = model.tool().X_LT.translation().norm();
  for (std::size_t k = first + 1; k < chain.size(); ++k) {
    const auto& jt = model.joints()[static_cast<std::size_t>(chain[k])];
    bound += jt.X_PJ.translation().norm();
  }
  for (std::size_t k = first; k < chain.size(); ++k) {
    const auto& jt = model.joints()[static_cast<std::size_t>(chain[k])];
    if (jt.type == robot::JointType::kPrismatic) {
      bound += std::max(std::abs(jt.lower), std::abs(jt.upper));
    }
  }
  return {data.X_BJ[first].translation(), bound};
}

// The build's rule: coupled and locked joints must stay inside their URDF limits.
bool withinDofLimits(const robot::RobotModel& model, const Eigen::VectorXd& q_full) {
  for (int k = 0; k < model.numDofs(); ++k) {
    const auto& jt = model.joints()[static_cast<std::size_t>(model.dofJoint(k))];
    if (jt.type == robot::JointType::kContinuous || model.dofLower()[k] >= model.dofUpper()[k]) {
      continue;
    }
    if (q_full[k] < model.dofLower()[k] - 1e-9 || q_full[k] > model.dofUpper()[k] + 1e-9) {
      return false;
    }
  }
  return true;
}

void checkCoverage(const std::string& name, double resolution, std::uint64_t samples) {
  const auto path = robotFile(name);
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not there yet";
  const auto model = io::loadRobotConfig(path);
  collision::CollisionSettings cs;
  cs.use_cache = false;
  const collision::CollisionModel cm(model, {}, cs);
  BuildSettings s;
  s.resolution = resolution;
  s.samples = samples;
  s.threads = 2;
  BuildReport report;
  const ReachabilityMap map = buildMap(cm, s, {}, &report);
  ASSERT_GT(map.numFilled(), 100U);
  EXPECT_GT(report.valid_samples, samples / 10)
      << name << ": " << report.self_colliding << " self-colliding, " << report.limit_violating
      << " beyond coupled limits";

  robot::RobotData data(*model);
  collision::CollisionData cd(cm);
  Rng rng(12345);
  Eigen::VectorXd q;
  int free = 0, reached = 0, facing = 0;
  for (int i = 0; i < 3000; ++i) {
    robot::randomConfiguration(*model, rng, q);
    robot::forwardKinematics(*model, data, q);
    if (!withinDofLimits(*model, data.q_full) || collision::selfCollision(cm, cd, data)) continue;
    ++free;
    const Eigen::Vector3d p = data.X_BT.translation();
    reached += map.reached(p) ? 1 : 0;
    facing += map.quality(p, data.X_BT.linear() * model->tool().axis_T) > 0.0F ? 1 : 0;
  }
  ASSERT_GT(free, 300);
  EXPECT_GE(reached, free * 97 / 100) << name << ": " << reached << " of " << free;
  EXPECT_GE(facing, free * 70 / 100) << name << ": " << facing << " of " << free;

  const auto [centre, bound] = reachBound(*model);
  const double r = bound + resolution * std::sqrt(3.0) + 1e-6;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d d =
        Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized();
    const Eigen::Vector3d p = centre + r * rng.uniform(1.0, 1.5) * d;
    ASSERT_FALSE(map.reached(p)) << name << ": beyond the reach bound " << bound << " m at "
                                 << p.transpose();
  }
}

TEST(RobotMaps, HumanoidArmCoverage) { checkCoverage("humanoid", 0.05, 150000); }

TEST(RobotMaps, ManliftCoverage) { checkCoverage("manlift", 1.0, 200000); }

}  // namespace
}  // namespace placecover::reachability
