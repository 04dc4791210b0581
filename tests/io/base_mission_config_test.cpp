// The robot config's `base:` and the scenario's `mission:` sections (issue 24): values and the
// one-line errors naming the file and the key.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "../support/parse_errors.hpp"
#include "../support/temp_dir.hpp"
#include "placecover/io/robot_config.hpp"
#include "placecover/io/scenario.hpp"

namespace placecover::io {
namespace {

using placecover::testing::parseErrorOf;
using placecover::testing::TempDir;

const char* kUrdf = R"(<?xml version="1.0"?>
<robot name="one">
  <link name="base"><collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link>
  <link name="l1"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)";

const char* kConfig = R"(urdf: one.urdf
base_link: base
tool: {link: l1}
planning_joints: [j1]
)";

std::shared_ptr<const robot::RobotModel> loadWithBase(TempDir& dir, const std::string& base) {
  dir.write("one.urdf", kUrdf);
  return loadRobotConfig(dir.write("robot.yaml", std::string(kConfig) + base));
}

TEST(BaseConfig, ReadsEachMotionModel) {
  TempDir dir;
  EXPECT_FALSE(loadWithBase(dir, "")->base().given());
  const auto car = loadWithBase(dir,
                                "base: {motion: car, turning_radius: 4, reverse: false, max_speed: "
                                "2, max_yaw_rate: 0.5, max_acceleration: 0.4, setup_time: 60}\n");
  const robot::BaseModel& b = car->base();
  EXPECT_EQ(b.motion, robot::BaseMotion::kCar);
  EXPECT_DOUBLE_EQ(b.turning_radius, 4.0);
  EXPECT_FALSE(b.reverse);
  EXPECT_DOUBLE_EQ(b.max_speed, 2.0);
  EXPECT_DOUBLE_EQ(b.max_yaw_rate, 0.5);
  EXPECT_DOUBLE_EQ(b.max_acceleration, 0.4);
  EXPECT_DOUBLE_EQ(b.setup_time, 60.0);
  const auto dd =
      loadWithBase(dir, "base: {motion: diff_drive, max_speed: 1, max_yaw_rate: 1}\n")->base();
  EXPECT_EQ(dd.motion, robot::BaseMotion::kDiffDrive);
  EXPECT_DOUBLE_EQ(dd.max_acceleration, 0.0);
  EXPECT_DOUBLE_EQ(dd.setup_time, 0.0);
}

TEST(BaseConfig, BundledRobotsHaveTheirBase) {
  const std::string root = PLACECOVER_SOURCE_DIR;
  EXPECT_EQ(loadRobotConfig(root + "/robots/humanoid/robot.yaml")->base().motion,
            robot::BaseMotion::kHolonomic);
  const auto lift = loadRobotConfig(root + "/robots/manlift/robot.yaml")->base();
  EXPECT_EQ(lift.motion, robot::BaseMotion::kCar);
  EXPECT_TRUE(lift.reverse);
  EXPECT_GT(lift.setup_time, 0.0);
}

TEST(BaseConfig, BadValuesNameFileAndKey) {
  TempDir dir;
  const auto err = [&](const std::string& base) {
    return parseErrorOf([&] { loadWithBase(dir, base); });
  };
  EXPECT_NE(err("base: {motion: hover, max_speed: 1, max_yaw_rate: 1}\n").find("base.motion"),
            std::string::npos);
  EXPECT_NE(err("base: {motion: hover, max_speed: 1, max_yaw_rate: 1}\n").find("robot.yaml"),
            std::string::npos);
  EXPECT_NE(err("base: {motion: car, max_speed: 1, max_yaw_rate: 1}\n").find("turning_radius"),
            std::string::npos);
  EXPECT_NE(err("base: {motion: holonomic, turning_radius: 2, max_speed: 1, max_yaw_rate: 1}\n")
                .find("base.turning_radius"),
            std::string::npos);
  EXPECT_NE(err("base: {motion: holonomic, max_yaw_rate: 1}\n").find("max_speed"),
            std::string::npos);
  EXPECT_NE(err("base: {motion: holonomic, max_speed: 0, max_yaw_rate: 1}\n").find("max_speed"),
            std::string::npos);
  EXPECT_NE(err("base: {motion: holonomic, max_speed: 1, max_yaw_rate: 1, setup_time: -1}\n")
                .find("setup_time"),
            std::string::npos);
  EXPECT_NE(
      err("base: {motion: holonomic, max_speed: 1, max_yaw_rate: 1, wheels: 3}\n").find("wheels"),
      std::string::npos);
  for (const std::string& e :
       {err("base: [1, 2]\n"), err("base: {motion: car, turning_radius: 2, max_speed: 1}\n")}) {
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    EXPECT_NE(e, "(no error)");
  }
}

TEST(BaseConfig, ReadsTheFootprint) {
  TempDir dir;
  const std::string base = "base: {motion: holonomic, max_speed: 1, max_yaw_rate: 1, footprint: ";
  EXPECT_FALSE(loadWithBase(dir, "base: {motion: holonomic, max_speed: 1, max_yaw_rate: 1}\n")
                   ->base()
                   .footprint.given());
  // Clockwise in the file: stored counter-clockwise.
  const auto poly =
      loadWithBase(dir, base + "{polygon: [[-1, 1], [1, 1], [1, -1], [-1, -1]], height: 2}}\n")
          ->base()
          .footprint;
  ASSERT_EQ(poly.polygon.size(), 4U);
  EXPECT_EQ(poly.polygon.front(), Eigen::Vector2d(-1, -1));
  EXPECT_DOUBLE_EQ(poly.height, 2.0);
  EXPECT_DOUBLE_EQ(poly.bottom, 0.0);
  const auto disc =
      loadWithBase(dir, base + "{circle: 0.5, height: 1.2, bottom: 0.05}}\n")->base().footprint;
  ASSERT_EQ(disc.polygon.size(), 16U);
  EXPECT_DOUBLE_EQ(disc.bottom, 0.05);
  for (std::size_t i = 0; i < 16; ++i) {  // circumscribed: every edge 0.5 m from the axis
    const Eigen::Vector2d m = 0.5 * (disc.polygon[i] + disc.polygon[(i + 1) % 16]);
    EXPECT_NEAR(m.norm(), 0.5, 1e-12);
  }
  const auto err = [&](const std::string& fp) {
    return parseErrorOf([&] { loadWithBase(dir, base + fp + "}\n"); });
  };
  for (const auto& [fp, key] : std::vector<std::pair<std::string, std::string>>{
           {"{polygon: [[0, 0], [1, 0], [1, 1], [0.9, 0.2]], height: 1}", "not convex"},
           {"{polygon: [[0, 0], [1, 0]], height: 1}", "base.footprint.polygon"},
           {"{polygon: [[0, 0], [1, 0], [2, 0]], height: 1}", "no area"},
           {"{circle: 0.5}", "height"},
           {"{circle: 0.5, height: 0}", "base.footprint.height"},
           {"{circle: -1, height: 1}", "base.footprint.circle"},
           {"{circle: 0.5, polygon: [[0, 0], [1, 0], [1, 1]], height: 1}", "exactly one"},
           {"{height: 1}", "exactly one"},
           {"{circle: 0.5, height: 1, top: 2}", "top"},
           {"[1, 2]", "base.footprint"}}) {
    const std::string e = err(fp);
    EXPECT_NE(e.find(key), std::string::npos) << fp << ": " << e;
    EXPECT_NE(e.find("robot.yaml"), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

std::string scenarioText(const std::string& mission) {
  return "robot: " + placecover::testing::humanoidRobotYaml() + R"(
environment:
  - {name: table, box: {size: [1, 1, 0.7]}, xyz: [0, 0, 0.35]}
targets:
  - {name: top, rectangle: {size: [0.5, 0.5]}, xyz: [0, 0, 0.701]}
placements:
  poses: [[1.0, 0.0, 3.14159]]
)" + mission;
}

TEST(MissionConfig, ReadsTheSection) {
  const Scenario none = loadScenarioText(scenarioText(""), "/tmp/m/scenario.yaml");
  EXPECT_FALSE(none.mission.given);
  const Scenario s = loadScenarioText(
      scenarioText("mission: {start: [1, 2, 0.5], return: true, leg_max_samples: 500}\n"),
      "/tmp/m/scenario.yaml");
  EXPECT_TRUE(s.mission.given);
  EXPECT_TRUE(s.mission.has_start);
  EXPECT_TRUE(s.mission.return_to_start);
  EXPECT_EQ(s.mission.start, Eigen::Vector3d(1, 2, 0.5));
  EXPECT_EQ(s.mission.leg_max_samples, 500U);
  EXPECT_EQ(s.mission.objective, "placements");
  const Scenario t =
      loadScenarioText(scenarioText("mission: {objective: time}\n"), "/tmp/m/scenario.yaml");
  EXPECT_EQ(t.mission.objective, "time");
}

TEST(MissionConfig, BadValuesNameFileAndKey) {
  const auto err = [](const std::string& mission) {
    return parseErrorOf([&] { loadScenarioText(scenarioText(mission), "/tmp/m/scenario.yaml"); });
  };
  const std::string no_start = err("mission: {return: true}\n");
  EXPECT_NE(no_start.find("mission.return"), std::string::npos) << no_start;
  EXPECT_NE(no_start.find("scenario.yaml"), std::string::npos) << no_start;
  EXPECT_NE(err("mission: {start: [1, 2]}\n").find("mission.start"), std::string::npos);
  EXPECT_NE(err("mission: {objective: fast}\n").find("mission.objective"), std::string::npos);
  EXPECT_NE(err("mission: {leg_time_limit: 0}\n").find("leg_time_limit"), std::string::npos);
  EXPECT_NE(err("mission: {speed: 1}\n").find("speed"), std::string::npos);
  EXPECT_EQ(err("mission: {start: [1, 2]}\n").find('\n'), std::string::npos);
}

}  // namespace
}  // namespace placecover::io
