// Robot config `joint_limits` (MoveIt's joint_limits.yaml format, inline or a file), the scale
// factors, their errors, and motion::limitsOf: URDF velocities, the lower joint_limits velocity,
// the coupling rule, every bundled robot and a model of the shared models folder.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "../support/parse_errors.hpp"
#include "../support/temp_dir.hpp"
#include "../support/test_robots.hpp"
#include "placecover/core/error.hpp"
#include "placecover/io/robot_config.hpp"
#include "placecover/io/scenario.hpp"
#include "placecover/io/scenario_run.hpp"
#include "placecover/motion/time_parameterization.hpp"

namespace placecover::io {
namespace {

using placecover::testing::parseErrorOf;
using placecover::testing::TempDir;

// Two revolute joints (URDF velocities 1 and 2 rad/s), a prismatic joint without a velocity and
// a joint mimicking j1 twice as fast (velocity 3 rad/s).
const char* kUrdf = R"(<?xml version="1.0"?>
<robot name="three">
  <link name="base"/><link name="l1"/><link name="l2"/><link name="l3"/><link name="l4"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><axis xyz="0 1 0"/>
    <origin xyz="0.5 0 0"/><limit lower="-1" upper="1" effort="1" velocity="2"/></joint>
  <joint name="p3" type="prismatic"><parent link="l2"/><child link="l3"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.5" effort="1" velocity="0"/></joint>
  <joint name="m4" type="revolute"><parent link="l3"/><child link="l4"/><axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="1" velocity="3"/><mimic joint="j1" multiplier="2"/></joint>
</robot>)";

const char* kHead = R"(urdf: three.urdf
base_link: base
tool: {link: l4}
planning_joints: [j1, j2, p3]
)";

const char* kInline = R"(joint_limits:
  j1: {has_velocity_limits: true, max_velocity: 0.5, has_acceleration_limits: true,
       max_acceleration: 4.0, has_jerk_limits: true, max_jerk: 100}
  j2: {has_velocity_limits: true, max_velocity: 5.0, has_acceleration_limits: true,
       max_acceleration: 3.0, has_position_limits: false, min_position: 0, max_position: 0,
       has_effort_limits: true, max_effort: 10}
  p3: {max_velocity: 0.25, max_acceleration: 1.0}
)";

std::shared_ptr<const robot::RobotModel> load(TempDir& dir, const std::string& config) {
  dir.write("three.urdf", kUrdf);
  return loadRobotConfig(dir.write("robot.yaml", config));
}

std::string errorOf(TempDir& dir, const std::string& config) {
  dir.write("three.urdf", kUrdf);
  const auto path = dir.write("robot.yaml", config);
  return parseErrorOf([&] { loadRobotConfig(path); });
}

std::string limitsErrorOf(const robot::RobotModel& m) {
  try {
    motion::limitsOf(m);
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(JointLimits, InlineMoveItFormat) {
  TempDir dir;
  const auto m = load(dir, std::string(kHead) + kInline);
  const auto& j1 = m->joints()[static_cast<std::size_t>(m->jointIndex("j1"))];
  EXPECT_DOUBLE_EQ(j1.max_velocity, 0.5);  // below the URDF's 1: replaces it
  EXPECT_DOUBLE_EQ(j1.max_acceleration, 4.0);
  EXPECT_DOUBLE_EQ(j1.max_jerk, 100.0);
  const auto& j2 = m->joints()[static_cast<std::size_t>(m->jointIndex("j2"))];
  EXPECT_DOUBLE_EQ(j2.max_velocity, 2.0);  // above the URDF's 2: the URDF's stays
  EXPECT_DOUBLE_EQ(j2.max_jerk, 0.0);
  const motion::TimingLimits l = motion::limitsOf(*m);
  ASSERT_EQ(l.max_velocity.size(), 3);
  // m4 = 2 j1 (velocity 3, no acceleration): j1 <= 3 / 2, more than its own 0.5.
  EXPECT_DOUBLE_EQ(l.max_velocity[0], 0.5);
  EXPECT_DOUBLE_EQ(l.max_velocity[1], 2.0);
  EXPECT_DOUBLE_EQ(l.max_velocity[2], 0.25);  // URDF 0 (none): joint_limits without has_ flag
  EXPECT_DOUBLE_EQ(l.max_acceleration[0], 4.0);
  EXPECT_DOUBLE_EQ(l.max_acceleration[1], 3.0);
  EXPECT_DOUBLE_EQ(l.max_acceleration[2], 1.0);
  EXPECT_EQ(l.continuous, std::vector<bool>(3, false));
}

TEST(JointLimits, FileInMoveItFormatWithItsScalingFactors) {
  TempDir dir;
  dir.write("config/joint_limits.yaml", std::string("default_velocity_scaling_factor: 0.5\n"
                                                    "default_acceleration_scaling_factor: 0.25\n") +
                                            kInline);
  const auto m = load(dir, std::string(kHead) +
                               "joint_limits: config/joint_limits.yaml\nvelocity_scale: 0.5\n"
                               "acceleration_scale: 0.5\n");
  EXPECT_DOUBLE_EQ(m->velocityScale(), 0.25);
  EXPECT_DOUBLE_EQ(m->accelerationScale(), 0.125);
  const motion::TimingLimits l = motion::limitsOf(*m);
  EXPECT_DOUBLE_EQ(l.max_velocity[0], 0.5 * 0.25);
  EXPECT_DOUBLE_EQ(l.max_velocity[1], 2.0 * 0.25);
  EXPECT_DOUBLE_EQ(l.max_acceleration[0], 4.0 * 0.125);
  EXPECT_DOUBLE_EQ(l.max_acceleration[2], 1.0 * 0.125);
}

TEST(JointLimits, InlineScalingFactorsMultiply) {
  TempDir dir;
  const auto m = load(dir, std::string(kHead) + kInline +
                               "default_velocity_scaling_factor: 0.8\nvelocity_scale: 0.5\n");
  EXPECT_DOUBLE_EQ(m->velocityScale(), 0.4);
  EXPECT_DOUBLE_EQ(m->accelerationScale(), 1.0);
  EXPECT_DOUBLE_EQ(motion::limitsOf(*m).max_velocity[1], 0.8);
}

TEST(JointLimits, DecelerationLowersTheAcceleration) {
  TempDir dir;
  const auto m = load(dir, std::string(kHead) + kInline +
                               "  m4: {has_deceleration_limits: true, max_deceleration: 2,\n"
                               "       max_acceleration: 3}\n");
  const auto& m4 = m->joints()[static_cast<std::size_t>(m->jointIndex("m4"))];
  EXPECT_DOUBLE_EQ(m4.max_acceleration, 2.0);
  // The mimic m4 = 2 j1 holds its acceleration 2 through the factor: j1 <= 2 / 2 = 1.
  EXPECT_DOUBLE_EQ(motion::limitsOf(*m).max_acceleration[0], 1.0);
}

TEST(JointLimits, ErrorsNameTheFileAndTheKey) {
  TempDir dir;
  const std::string head = kHead;
  const std::string f = (dir.path() / "robot.yaml").string();
  EXPECT_EQ(errorOf(dir, head + "joint_limits: {jx: {max_velocity: 1}}\n"),
            f + ": key 'joint_limits.jx': unknown joint 'jx' (not in the URDF)");
  EXPECT_EQ(errorOf(dir, head + "joint_limits: {j1: {max_velocity: 0}}\n"),
            f + ": key 'joint_limits.j1.max_velocity': must be in (0, 10000] (rad/s or m/s; "
                "docs/limits.md), got 0");
  EXPECT_EQ(errorOf(dir, head + "joint_limits: {j1: {has_acceleration_limits: true, "
                                "max_acceleration: -2}}\n"),
            f + ": key 'joint_limits.j1.max_acceleration': must be in (0, 1e+06] (rad/s^2 or "
                "m/s^2; docs/limits.md), got -2");
  EXPECT_NE(errorOf(dir, head + "joint_limits: {j1: {max_velocity: .nan}}\n")
                .find("key 'joint_limits.j1.max_velocity'"),
            std::string::npos);
  EXPECT_NE(errorOf(dir, head + "joint_limits: {j1: {max_jerk: .inf}}\n")
                .find("key 'joint_limits.j1.max_jerk'"),
            std::string::npos);
  EXPECT_EQ(errorOf(dir, head + "joint_limits: {j1: {has_velocity_limits: true}}\n"),
            f + ": key 'joint_limits.j1': 'has_velocity_limits' is true but 'max_velocity' is "
                "missing");
  EXPECT_EQ(errorOf(dir, head + "joint_limits: {j1: {max_speed: 1}}\n"),
            f + ": unknown key 'joint_limits.j1.max_speed'");
  EXPECT_EQ(errorOf(dir, head + "joint_limits: [j1]\n"),
            f + ": key 'joint_limits': expected a mapping of joint name to its limits");
  EXPECT_EQ(errorOf(dir, head + "velocity_scale: 0\n"),
            f + ": key 'velocity_scale': must be in (0, 1] (docs/limits.md), got 0");
  EXPECT_EQ(errorOf(dir, head + "acceleration_scale: 1.5\n"),
            f + ": key 'acceleration_scale': must be in (0, 1] (docs/limits.md), got 1.5");
  EXPECT_EQ(errorOf(dir, head + "default_velocity_scaling_factor: -1\n"),
            f + ": key 'default_velocity_scaling_factor': must be in (0, 1] (docs/limits.md), "
                "got -1");
  // A file: errors name it; a missing or malformed one too.
  const std::string jl = (dir.path() / "jl.yaml").string();
  dir.write("jl.yaml",
            "joint_limits: {j2: {has_acceleration_limits: true, max_acceleration: 0}}\n");
  EXPECT_EQ(errorOf(dir, head + "joint_limits: jl.yaml\n"),
            jl + ": key 'joint_limits.j2.max_acceleration': must be in (0, 1e+06] (rad/s^2 or "
                 "m/s^2; docs/limits.md), got 0");
  dir.write("jl.yaml", "joint_limits: {j2: {max_velocity: 1}}\ncartesian_limits: {}\n");
  EXPECT_EQ(errorOf(dir, head + "joint_limits: jl.yaml\n"),
            jl + ": unknown key 'cartesian_limits'");
  dir.write("jl.yaml", "joint_limits: {j2: [1, 2\n");
  EXPECT_EQ(errorOf(dir, head + "joint_limits: jl.yaml\n").rfind(jl + ": ", 0), 0U);
  EXPECT_EQ(errorOf(dir, head + "joint_limits: nope.yaml\n")
                .rfind((dir.path() / "nope.yaml").string() + ": cannot open file", 0),
            0U);
  dir.write("jl.yaml", "default_velocity_scaling_factor: 0.5\n");
  EXPECT_EQ(errorOf(dir, head + "joint_limits: jl.yaml\n"),
            jl + ": missing required key 'joint_limits'");
  EXPECT_EQ(errorOf(dir, head + "joint_limits: jl.yaml\ndefault_velocity_scaling_factor: 0.5\n"),
            f +
                ": key 'default_velocity_scaling_factor': given here while joint_limits names a "
                "file: set it in " +
                jl + " (or use velocity_scale / acceleration_scale)");
}

TEST(JointLimits, APlanningJointWithoutAUsableLimitIsNamed) {
  TempDir dir;
  // No joint_limits: no acceleration at all.
  EXPECT_EQ(limitsErrorOf(*load(dir, kHead)),
            "planning joint 'j1' has no acceleration limit (set joint_limits.j1.max_acceleration "
            "in the robot config; docs/robot-config.md)");
  // p3 has no URDF velocity and joint_limits gives it none (has_velocity_limits: false).
  const auto m = load(dir, std::string(kHead) +
                               "joint_limits:\n  j1: {max_acceleration: 1}\n"
                               "  j2: {max_acceleration: 1}\n"
                               "  p3: {has_velocity_limits: false, max_velocity: 0, "
                               "max_acceleration: 1}\n");
  EXPECT_EQ(limitsErrorOf(*m),
            "planning joint 'p3' has no usable velocity limit (URDF <limit velocity=\"0\">; set "
            "joint_limits.p3.max_velocity in (0, 10000] in the robot config; "
            "docs/robot-config.md)");
}

TEST(JointLimits, PlanFailsFastNamingTheRobotFileAndTheJoint) {
  TempDir dir;
  dir.write("three.urdf", kUrdf);
  const auto robot = dir.write("robot.yaml", kHead);
  const auto scenario = dir.write("scenario.yaml",
                                  "name: t\nrobot: robot.yaml\n"
                                  "targets: [{name: t, rectangle: {size: [0.2, 0.2]}, xyz: [0.5, "
                                  "0, 0.3]}]\nplacements: {poses: [[0, 0, 0]]}\n");
  EXPECT_EQ(parseErrorOf([&] { prepareScenario(loadScenario(scenario), 1); }),
            robot.string() +
                ": planning joint 'j1' has no acceleration limit (set "
                "joint_limits.j1.max_acceleration in the robot config; docs/robot-config.md)");
}

// The coupling rule on the bundled manlift: basket_level = -(boom_luff + jib_luff) with the
// levelling cylinder's 0.1 rad/s^2 limits both luffs to 0.1 / 2.
TEST(JointLimits, CoupledJointsHoldTheirLimitsThroughTheCoupling) {
  const auto m =
      loadRobotConfig(std::filesystem::path(PLACECOVER_SOURCE_DIR) / "robots/manlift/robot.yaml");
  const motion::TimingLimits l = motion::limitsOf(*m);
  const auto names = m->planningJointNames();
  ASSERT_EQ(names, (std::vector<std::string>{"turret_yaw", "boom_luff", "telescope", "jib_luff",
                                             "basket_yaw"}));
  EXPECT_DOUBLE_EQ(l.max_acceleration[3], 0.05);  // jib_luff: 0.075 in joint_limits
  EXPECT_DOUBLE_EQ(l.max_acceleration[1], 0.05);  // boom_luff: its own 0.05
  EXPECT_DOUBLE_EQ(l.max_velocity[3], 0.15);      // basket_level 0.3 / 2 = jib's own 0.15
  EXPECT_DOUBLE_EQ(l.max_velocity[1], 0.1);
  // Every driven joint's rate stays within its limit at the planning joints' limits.
  for (int dof = 0; dof < m->numDofs(); ++dof) {
    const auto& j = m->joints()[static_cast<std::size_t>(m->dofJoint(dof))];
    double v = 0.0;
    double a = 0.0;
    for (const auto& [k, c] : m->dofTerms()[static_cast<std::size_t>(dof)]) {
      v += std::abs(c) * l.max_velocity[k];
      a += std::abs(c) * l.max_acceleration[k];
    }
    if (j.max_velocity > 0) {
      EXPECT_LE(v, j.max_velocity + 1e-12) << j.name;
    }
    if (j.max_acceleration > 0) {
      EXPECT_LE(a, j.max_acceleration + 1e-12) << j.name;
    }
  }
  // A tighter velocity of the levelling joint (inline, in a copy of the config) binds both luffs.
  TempDir dir;
  std::ifstream in(std::filesystem::path(PLACECOVER_SOURCE_DIR) / "robots/manlift/robot.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string src = std::string(PLACECOVER_SOURCE_DIR) + "/robots/manlift/";
  text.replace(text.find("urdf: manlift.urdf"), 18, "urdf: " + src + "manlift.urdf");
  text.replace(text.find("srdf: manlift.srdf"), 18, "srdf: " + src + "manlift.srdf");
  text.replace(text.find("basket_level: {"), 15,
               "basket_level: {has_velocity_limits: true, max_velocity: 0.12, ");
  const motion::TimingLimits t = motion::limitsOf(*loadRobotConfig(dir.write("m.yaml", text)));
  EXPECT_DOUBLE_EQ(t.max_velocity[1], 0.06);
  EXPECT_DOUBLE_EQ(t.max_velocity[3], 0.06);
  EXPECT_DOUBLE_EQ(t.max_velocity[0], 0.3);
}

TEST(JointLimits, EveryBundledRobotHasUsableLimits) {
  for (const char* name : {"humanoid", "manlift", "fetch", "tiago"}) {
    const auto path = std::filesystem::path(PLACECOVER_SOURCE_DIR) / "robots" / name / "robot.yaml";
    if ((std::string(name) == "fetch" || std::string(name) == "tiago") &&
        testing::modelsDir().empty()) {
      continue;  // the model lives in the shared models folder
    }
    const auto m = loadRobotConfig(path);
    const motion::TimingLimits l = motion::limitsOf(*m);
    ASSERT_EQ(l.max_velocity.size(), m->numPlanning()) << name;
    ASSERT_EQ(l.max_acceleration.size(), m->numPlanning()) << name;
    EXPECT_TRUE((l.max_velocity.array() > 0).all() && l.max_velocity.allFinite()) << name;
    EXPECT_TRUE((l.max_acceleration.array() > 0).all() && l.max_acceleration.allFinite()) << name;
  }
}

TEST(JointLimits, FetchTakesTheLowerMoveItVelocitiesAndFlagsContinuousJoints) {
  if (testing::modelsDir().empty()) GTEST_SKIP() << "no shared models folder";
  const auto m =
      loadRobotConfig(std::filesystem::path(PLACECOVER_SOURCE_DIR) / "robots/fetch/robot.yaml");
  const motion::TimingLimits l = motion::limitsOf(*m);
  // torso, pan, lift, upperarm roll, elbow, forearm roll, wrist flex, wrist roll
  const std::vector<double> v{0.1, 1.256, 1.0, 1.57, 1.5, 1.57, 2.26, 2.26};
  const std::vector<double> a{0.5, 1.5, 1.0, 1.5, 1.5, 1.5, 2.5, 2.5};
  for (int i = 0; i < 8; ++i) {
    EXPECT_DOUBLE_EQ(l.max_velocity[i], v[static_cast<std::size_t>(i)]) << i;
    EXPECT_DOUBLE_EQ(l.max_acceleration[i], a[static_cast<std::size_t>(i)]) << i;
  }
  EXPECT_EQ(l.continuous, (std::vector<bool>{false, false, false, true, false, true, false, true}));
}

// A robot of the shared models folder, by path: the UR5 with inline limits.
TEST(JointLimits, SharedModelByPath) {
  if (testing::modelsDir().empty()) GTEST_SKIP() << "no shared models folder";
  TempDir dir;
  const auto urdf = (testing::modelsDir() / "ur5" / "ur5.urdf").string();
  std::string text = "urdf: " + urdf +
                     "\nbase_link: base_link\ntool: {link: tool0}\n"
                     "planning_joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, "
                     "wrist_1_joint, wrist_2_joint, wrist_3_joint]\n"
                     "acceleration_scale: 0.5\njoint_limits:\n";
  for (const char* j : {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint",
                        "wrist_2_joint", "wrist_3_joint"}) {
    text += std::string("  ") + j + ": {has_acceleration_limits: true, max_acceleration: 3.0}\n";
  }
  const auto m = loadRobotConfig(dir.write("ur5.yaml", text));
  const motion::TimingLimits l = motion::limitsOf(*m);
  for (int i = 0; i < 6; ++i) {
    const auto& j = m->joints()[static_cast<std::size_t>(m->planningJoints()[i])];
    EXPECT_GT(j.max_velocity, 3.0);  // the URDF's (3.15 or 3.2 rad/s)
    EXPECT_DOUBLE_EQ(l.max_velocity[i], j.max_velocity);
    EXPECT_DOUBLE_EQ(l.max_acceleration[i], 1.5);
  }
}

}  // namespace
}  // namespace placecover::io
