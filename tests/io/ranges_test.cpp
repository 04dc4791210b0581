// Ranges of the geometry and robot numbers and the text encoding of input files (docs/limits.md,
// "Geometry and robot numbers" and "Text encoding"; issue 22). Each refusal below was accepted
// before (a 1e300 box aborted in FCL's GJK later; a UTF-16 scenario was exit 3 after planning).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "../support/parse_errors.hpp"
#include "../support/temp_dir.hpp"
#include "placecover/core/error.hpp"
#include "placecover/core/limits.hpp"
#include "placecover/io/robot_config.hpp"
#include "placecover/io/scenario.hpp"
#include "placecover/io/yaml_util.hpp"

namespace placecover::io {
namespace {

using placecover::testing::TempDir;
using ::testing::HasSubstr;

template <typename F>
std::string errorOf(F&& f) {
  return placecover::testing::parseErrorOf(std::forward<F>(f));
}

std::string humanoid() { return placecover::testing::humanoidRobotYaml(); }

// A valid scenario with @p environment (a YAML list), @p targets and @p placements.
std::string scenario(const std::string& environment,
                     const std::string& targets =
                         "[{rectangle: {size: [1, 1]}, "
                         "xyz: [0, 0, 0.8]}]",
                     const std::string& placements = "{poses: [[0, -0.75, 0]]}") {
  return "robot: " + humanoid() + "\nenvironment: " + environment + "\ntargets: " + targets +
         "\nplacements: " + placements + "\n";
}

// The error of loading @p text as DIR/s.yaml ("(no error)" when it loads), without the file name.
std::string scenarioError(const TempDir& dir, const std::string& text) {
  const auto p = dir.write("s.yaml", text);
  const std::string e = errorOf([&] { loadScenario(p); });
  return e.rfind(p.string() + ": ", 0) == 0 ? e.substr(p.string().size() + 2) : e;
}

constexpr const char* kNoEnv = "[]";

TEST(GeometryRanges, HugeEnvironmentBoxIsRefusedAtParseTime) {
  TempDir dir;
  // Fuzz finding of issue 22: aborted in FCL's GJK (gjk_libccd-inl.h:335) in mode best.
  EXPECT_EQ(scenarioError(dir, scenario("[{box: {size: [1.0e300, 1.0e300, 1.0e300]}}]")),
            "key 'environment[0].box.size[0]': must be in (0, 10000] (m; docs/limits.md), got "
            "1e+300");
  EXPECT_EQ(scenarioError(dir, scenario("[{box: {size: [1, 1, -1]}}]")),
            "key 'environment[0].box.size[2]': must be in (0, 10000] (m; docs/limits.md), got -1");
}

TEST(GeometryRanges, HugeTargetsAreRefused) {
  TempDir dir;
  EXPECT_EQ(scenarioError(dir, scenario(kNoEnv, "[{rectangle: {size: [1.0e30, 1]}}]")),
            "key 'targets[0].rectangle.size[0]': must be in (0, 10000] (m; docs/limits.md), got "
            "1e+30");
  EXPECT_EQ(scenarioError(dir, scenario(kNoEnv, "[{box: {size: [1, 1.0e30, 1]}}]")),
            "key 'targets[0].box.size[1]': must be in (0, 10000] (m; docs/limits.md), got 1e+30");
  EXPECT_EQ(scenarioError(dir, scenario(kNoEnv, "[{rectangle: {size: [0, 1]}}]")),
            "key 'targets[0].rectangle.size[0]': must be in (0, 10000] (m; docs/limits.md), got 0");
}

TEST(GeometryRanges, PosesMustLieInTheWorld) {
  TempDir dir;
  EXPECT_EQ(scenarioError(dir, scenario("[{box: {size: [1, 1, 1]}, xyz: [0, 1.0e300, 0]}]")),
            "key 'environment[0].xyz[1]': must be in [-10000, 10000] (m; docs/limits.md), got "
            "1e+300");
  EXPECT_EQ(scenarioError(dir, scenario("[{box: {size: [1, 1, 1]}, rpy: [0, 0, 1.0e30]}]")),
            "key 'environment[0].rpy[2]': must be in [-10000, 10000] (rad; docs/limits.md), got "
            "1e+30");
  EXPECT_EQ(scenarioError(dir, scenario(kNoEnv,
                                        "[{rectangle: {size: [1, 1]}, xyz: [2.0e4, 0, "
                                        "0]}]")),
            "key 'targets[0].xyz[0]': must be in [-10000, 10000] (m; docs/limits.md), got 20000");
  const std::string rect = "[{rectangle: {size: [1, 1]}}]";
  EXPECT_EQ(scenarioError(dir, scenario(kNoEnv, rect, "{poses: [[0, 0, 0], [1.0e30, 0, 0]]}")),
            "key 'placements.poses[1][0]': must be in [-10000, 10000] (m; docs/limits.md), got "
            "1e+30");
  EXPECT_EQ(scenarioError(dir, scenario(kNoEnv, rect, "{poses: [[0, 0, 1.0e30]]}")),
            "key 'placements.poses[0][2]': must be in [-10000, 10000] (rad; docs/limits.md), got "
            "1e+30");
  EXPECT_EQ(scenarioError(dir, scenario(kNoEnv, rect, "{poses: [[0, 0]]}")),
            "key 'placements.poses[0]': expected a list of 3 numbers");
}

TEST(GeometryRanges, GridExtentsAndStepsAreRanged) {
  TempDir dir;
  const std::string rect = "[{rectangle: {size: [1, 1]}}]";
  EXPECT_EQ(scenarioError(dir, scenario(kNoEnv, rect, "{grid: [{min: [-1.0e9, 0], max: [0, 0]}]}")),
            "key 'placements.grid[0].min[0]': must be in [-10000, 10000] (m; docs/limits.md), got "
            "-1e+09");
  EXPECT_EQ(scenarioError(dir, scenario(kNoEnv, rect,
                                        "{grid: [{min: [0, 0], max: [1, 1], spacing: 1.0e30}]}")),
            "key 'placements.grid[0].spacing': must be in (0, 10000] (m; docs/limits.md), got "
            "1e+30");
  EXPECT_EQ(scenarioError(
                dir, scenario(kNoEnv, rect, "{grid: [{min: [0, 0], max: [1, 1], spacing: -1}]}")),
            "key 'placements.grid[0].spacing': must be in (0, 10000] (m; docs/limits.md), got -1");
  EXPECT_EQ(
      scenarioError(
          dir, scenario(kNoEnv, rect, "{grid: [{min: [0, 0], max: [1, 1], yaw_offset: -1.0e30}]}")),
      "key 'placements.grid[0].yaw_offset': must be in [-10000, 10000] (rad; docs/limits.md), got "
      "-1e+30");
}

TEST(GeometryRanges, MeshScaleAndReachAreRanged) {
  TempDir dir;
  dir.write("tri.stl",
            "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 2 0 0\nvertex 0 2 0\n"
            "endloop\nendfacet\nendsolid t\n");
  EXPECT_EQ(scenarioError(dir, scenario("[{mesh: tri.stl, scale: [1.0e30, 1, 1]}]")),
            "key 'environment[0].scale[0]': must be in [-10000, 10000] (docs/limits.md), got "
            "1e+30");
  EXPECT_EQ(scenarioError(dir, scenario("[{mesh: tri.stl, scale: [1, 0, 1]}]")),
            "key 'environment[0].scale[1]': must not be 0");
  // Each factor is in range, but the 2 m triangle scaled by 10^4 reaches 20 km.
  EXPECT_EQ(scenarioError(dir, scenario("[{mesh: tri.stl, scale: [10000, 1, 1]}]")),
            "key 'environment[0].mesh': the scaled mesh reaches 20000 m from its frame, above the "
            "limit of 10000 m (docs/limits.md)");
  EXPECT_EQ(scenarioError(dir, scenario("[{mesh: tri.stl, scale: [-5000, 1, 1]}]")), "(no error)");
}

TEST(GeometryRanges, TheExtremesInsideTheRangesAreAccepted) {
  TempDir dir;
  EXPECT_EQ(scenarioError(dir, scenario("[{box: {size: [10000, 10000, 10000]}, xyz: [0, 10000, "
                                        "-10000], rpy: [0, 0, 10000], clearance: 10}]",
                                        "[{rectangle: {size: [10000, 1.0e-3]}, xyz: [-10000, "
                                        "-10000, 10000]}]",
                                        "{poses: [[-10000, 10000, -10000]], grid: [{min: [-10000, "
                                        "-10000], max: [-10000, -10000], spacing: 10000, "
                                        "yaw_offset: 10000}]}")),
            "(no error)");
}

// ---- text encoding

TEST(TextEncoding, Utf8IsCheckedExactly) {
  EXPECT_EQ(limits::firstInvalidUtf8("plain \xc3\xa9t\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80"),
            std::string::npos);
  EXPECT_EQ(limits::firstInvalidUtf8("\xef\xbb\xbfx: 1"), std::string::npos);  // UTF-8 BOM
  EXPECT_EQ(limits::firstInvalidUtf8("a\xc2\x85"), std::string::npos);         // C1 control: valid
  EXPECT_EQ(limits::firstInvalidUtf8("ab\xc0\xaf"), 2U);                       // overlong '/'
  EXPECT_EQ(limits::firstInvalidUtf8("\xed\xa0\x80"), 0U);                     // a surrogate
  EXPECT_EQ(limits::firstInvalidUtf8("x\xf4\x90\x80\x80"), 1U);                // above U+10FFFF
  EXPECT_EQ(limits::firstInvalidUtf8("x\xc3"), 1U);                            // cut short
  EXPECT_EQ(errorOf([] { limits::checkUtf8(std::string("a\0b", 3), "f"); }),
            "f: not UTF-8 text: a NUL byte at offset 1 (UTF-16 or binary?) (save it as UTF-8; "
            "docs/limits.md)");
}

// @p text as UTF-16 little endian with a byte order mark (ASCII only).
std::string utf16(const std::string& text) {
  std::string out = "\xff\xfe";
  for (char c : text) {
    out += c;
    out += '\0';
  }
  return out;
}

TEST(TextEncoding, Utf16ScenarioIsAParseError) {
  TempDir dir;
  // Fuzz finding of issue 22: planned, then exit 3 writing solution.json (invalid UTF-8 byte).
  const auto p = dir.write("u16.yaml", utf16(scenario(kNoEnv)));
  EXPECT_EQ(
      errorOf([&] { loadScenario(p); }),
      p.string() + ": not UTF-8 text: a UTF-16 byte order mark (save it as UTF-8; docs/limits.md)");
  const auto latin1 = dir.write("l1.yaml", "name: caf\xe9\n" + scenario(kNoEnv));
  EXPECT_EQ(errorOf([&] { loadScenario(latin1); }),
            latin1.string() +
                ": not UTF-8 text: byte 0xE9 at offset 9 is not valid UTF-8 (save "
                "it as UTF-8; docs/limits.md)");
  EXPECT_EQ(errorOf([&] {
              loadScenario(dir.write("ok.yaml", "name: caf\xc3\xa9\n" + scenario(kNoEnv)));
            }),
            "(no error)");
}

// ---- robot.yaml and URDF numbers

constexpr const char* kTwoUrdf = R"(<?xml version="1.0"?>
<robot name="two">
  <link name="base"><inertial><mass value="MASS"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <collision><origin xyz="ORIGIN"/><geometry><box size="BOX"/></geometry></collision></link>
  <link name="l1"/><link name="l2"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.5 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

// The error of a robot config of the two-link URDF (MASS, ORIGIN, BOX given) plus @p extra.
std::string robotError(const TempDir& dir, const std::string& extra, const std::string& mass = "1",
                       const std::string& origin = "0 0 0",
                       const std::string& box = "0.2 0.2 0.2") {
  dir.write("two.urdf",
            replaced(replaced(replaced(kTwoUrdf, "MASS", mass), "ORIGIN", origin), "BOX", box));
  const auto p = dir.write("robot.yaml",
                           "urdf: two.urdf\nbase_link: base\nplanning_joints: [j1, j2]\n" + extra);
  const std::string e = errorOf([&] { loadRobotConfig(p); });
  return e.rfind(p.string() + ": ", 0) == 0 ? e.substr(p.string().size() + 2) : e;
}

TEST(RobotRanges, RobotConfigNumbersAreRanged) {
  TempDir dir;
  const std::string tool = "tool: {link: l2}\n";
  EXPECT_EQ(robotError(dir, tool), "(no error)");
  EXPECT_EQ(robotError(dir, "tool: {link: l2, xyz: [0, 0, 1.0e30]}\n"),
            "key 'tool.xyz[2]': must be in [-10000, 10000] (m; docs/limits.md), got 1e+30");
  EXPECT_EQ(robotError(dir, "tool: {link: l2, rpy: [1.0e30, 0, 0]}\n"),
            "key 'tool.rpy[0]': must be in [-10000, 10000] (rad; docs/limits.md), got 1e+30");
  EXPECT_EQ(robotError(dir, "tool: {link: l2, geometry: {sphere: {radius: 1.0e30}}}\n"),
            "key 'tool.geometry.sphere.radius': must be in (0, 10000] (m; docs/limits.md), got "
            "1e+30");
  EXPECT_EQ(robotError(dir, "tool: {link: l2, geometry: {box: {size: [1, 0, 1]}}}\n"),
            "key 'tool.geometry.box.size[1]': must be in (0, 10000] (m; docs/limits.md), got 0");
  EXPECT_EQ(robotError(dir, tool + "payload: {mass: 1.0e30}\n"),
            "key 'payload.mass': must be in [0, 1e+06] (kg; docs/limits.md), got 1e+30");
  EXPECT_EQ(robotError(dir, tool + "payload: {mass: 1, xyz: [1.0e30, 0, 0]}\n"),
            "key 'payload.xyz[0]': must be in [-10000, 10000] (m; docs/limits.md), got 1e+30");
  EXPECT_EQ(robotError(dir, tool + "stability_margin: 1.0e30\n"),
            "key 'stability_margin': must be in [0, 10000] (m; docs/limits.md), got 1e+30");
  EXPECT_EQ(robotError(dir, tool + "support_polygon: [[0, 0], [1, 0], [0, 1.0e30]]\n"),
            "key 'support_polygon[2][1]': must be in [-10000, 10000] (m; docs/limits.md), got "
            "1e+30");
  EXPECT_EQ(robotError(dir, tool + "transport: {j1: 1.0e30}\n"),
            "key 'transport.j1': must be in [-10000, 10000] (docs/limits.md), got 1e+30");
  EXPECT_EQ(robotError(dir, tool + "couplings: [{joint: j2, terms: {j1: 1}, offset: 1.0e30}]\n"),
            "key 'couplings[0].offset': must be in [-10000, 10000] (docs/limits.md), got 1e+30");
}

TEST(RobotRanges, UrdfSizesOriginsAndMassesAreRanged) {
  TempDir dir;
  const std::string tool = "tool: {link: l2}\n";
  const std::string urdf = (dir.path() / "two.urdf").string();
  EXPECT_EQ(robotError(dir, tool, "1", "0 0 0", "1e30 1 1"),
            urdf +
                ": link 'base' <collision> <geometry> <box size=\"1e30 1 1\">: must be within "
                "+-10000 (m; docs/limits.md)");
  EXPECT_EQ(robotError(dir, tool, "1", "0 2e4 0"),
            urdf +
                ": link 'base' <collision> <origin xyz=\"0 2e4 0\">: must be within +-10000 "
                "(m; docs/limits.md)");
  EXPECT_EQ(robotError(dir, tool, "1e30"),
            urdf +
                ": link 'base' <inertial> <mass value=\"1e30\">: must be within +-1e+06 (kg; "
                "docs/limits.md)");
  EXPECT_EQ(robotError(dir, tool, "1", "0 0 0", "10000 10000 10000"), "(no error)");
}

TEST(RobotRanges, NonUtf8RobotFilesAreParseErrors) {
  TempDir dir;
  const auto p = dir.write("u16.yaml", utf16("urdf: two.urdf\n"));
  EXPECT_EQ(
      errorOf([&] { loadRobotConfig(p); }),
      p.string() + ": not UTF-8 text: a UTF-16 byte order mark (save it as UTF-8; docs/limits.md)");
  dir.write("bad.urdf", replaced(kTwoUrdf, "name=\"l1\"", "name=\"l\xe9\""));
  const auto y = dir.write("bad.yaml",
                           "urdf: bad.urdf\nbase_link: base\ntool: {link: l2}\n"
                           "planning_joints: [j1]\n");
  EXPECT_THAT(errorOf([&] { loadRobotConfig(y); }),
              HasSubstr("bad.urdf: not UTF-8 text: byte 0xE9 at offset "));
}

}  // namespace
}  // namespace placecover::io
