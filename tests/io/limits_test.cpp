// The input-limits policy (docs/limits.md, issue 12): input files, YAML structure, scenario caps,
// the memory estimate and robot config consistency. Each test failed before the policy existed.
#include "placecover/core/limits.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <string>
#include <utility>

#include "../support/parse_errors.hpp"
#include "../support/temp_dir.hpp"
#include "placecover/core/error.hpp"
#include "placecover/io/robot_config.hpp"
#include "placecover/io/scenario.hpp"
#include "placecover/io/yaml_util.hpp"

namespace placecover::io {
namespace {

using placecover::testing::TempDir;
using ::testing::HasSubstr;
using ::testing::Not;

template <typename F>
std::string errorOf(F&& f) {
  return placecover::testing::parseErrorOf(std::forward<F>(f));
}

std::string humanoid() { return placecover::testing::humanoidRobotYaml(); }

// A valid scenario with @p placements (the inside of `placements: {...}`) and @p extra keys.
std::string scenario(const std::string& placements = "poses: [[0, -0.75, 0]]",
                     const std::string& extra = "") {
  return "robot: " + humanoid() +
         "\n"
         "targets: [{rectangle: {size: [1, 1]}, xyz: [0, 0, 0.8]}]\n"
         "placements: {" +
         placements + "}\n" + extra;
}

std::string scenarioError(const TempDir& dir, const std::string& text) {
  const auto p = dir.write("s.yaml", text);
  return errorOf([&] { loadScenario(p); });
}

// Environment variable set for one scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) { ::setenv(name, value, 1); }
  ~ScopedEnv() { ::unsetenv(name_); }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
};

// ---- input files: regular files only, size cap (hangs on /dev/zero, FIFOs; "file is empty")

TEST(InputFileLimits, RefusesDirectoriesDevicesAndFifos) {
  TempDir dir;
  EXPECT_EQ(errorOf([&] { limits::readInputFile(dir.path(), limits::kMaxTextFileBytes); }),
            dir.path().string() + ": not a regular file (a directory)");
  EXPECT_EQ(errorOf([] { limits::readInputFile("/dev/zero", limits::kMaxTextFileBytes); }),
            "/dev/zero: not a regular file (a character device)");
  const auto fifo = dir.path() / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Must return at once (no writer ever opens the FIFO).
  EXPECT_EQ(errorOf([&] { limits::readInputFile(fifo, limits::kMaxTextFileBytes); }),
            fifo.string() + ": not a regular file (a FIFO)");
  EXPECT_THAT(errorOf([&] { limits::readInputFile(dir.path() / "none", 10, "URDF file"); }),
              HasSubstr(": cannot open URDF file (No such file or directory)"));
}

TEST(InputFileLimits, RefusesFilesAboveTheCap) {
  TempDir dir;
  const auto p = dir.write("big.yaml", std::string(2000, 'x'));
  EXPECT_THAT(errorOf([&] { limits::readInputFile(p, 1000); }),
              HasSubstr("big.yaml: file of 2.0 KiB is above the limit of 1000 B"));
  EXPECT_EQ(limits::readInputFile(p, 2000).size(), 2000U);
}

TEST(InputFileLimits, YamlDirectoryIsNotCalledEmpty) {
  TempDir dir;
  EXPECT_EQ(errorOf([&] { YamlNode::loadFile(dir.path()); }),
            dir.path().string() + ": not a regular file (a directory)");
  EXPECT_EQ(errorOf([] { loadRobotConfig("/dev/zero"); }),
            "/dev/zero: not a regular file (a character device)");
}

TEST(InputFileLimits, UrdfAndMapPathsMustBeRegularFiles) {
  TempDir dir;
  const auto cfg = dir.write(
      "robot.yaml", "urdf: /dev/zero\nbase_link: a\ntool: {link: a}\nplanning_joints: [j]\n");
  EXPECT_EQ(errorOf([&] { loadRobotConfig(cfg); }),
            "/dev/zero: not a regular file (a character device)");
  const auto fifo = dir.path() / "map.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THAT(scenarioError(dir, scenario("poses: [[0, -0.75, 0]]",
                                          "reachability: {path: " + fifo.string() + "}\n")),
              HasSubstr("s.yaml: key 'reachability.path': " + fifo.string() +
                        ": not a regular file (a FIFO)"));
  EXPECT_THAT(scenarioError(
                  dir, scenario("poses: [[0, -0.75, 0]]", "reachability: {path: /dev/urandom}\n")),
              HasSubstr("key 'reachability.path': /dev/urandom: not a regular file"));
}

// ---- YAML structure: complex keys (exit 3 before), duplicate keys, extra documents, bytes

TEST(YamlLimits, ComplexKeysAreParseErrorsAnywhere) {
  EXPECT_EQ(errorOf([] { YamlNode::loadText("? [a, b]\n: 1\n", "f.yaml"); }),
            "f.yaml: line 1: a complex key (a list, mapping or null) is not allowed; keys must be "
            "plain names");
  EXPECT_THAT(errorOf([] { YamlNode::loadText("task:\n  ? {a: 1}\n  : 2\n", "f.yaml"); }),
              HasSubstr("f.yaml: key 'task': line 2: a complex key"));
  TempDir dir;
  EXPECT_THAT(scenarioError(dir, scenario("poses: [[0, -0.75, 0]]", "task:\n  ? [a, b]\n  : 1\n")),
              HasSubstr("s.yaml: key 'task': line 5: a complex key"));
  const auto cfg = dir.write("robot.yaml", "urdf: x.urdf\nlocked_joints: {? [a, b] : 1}\n");
  EXPECT_THAT(errorOf([&] { loadRobotConfig(cfg); }),
              HasSubstr("robot.yaml: key 'locked_joints': line 2: a complex key"));
}

TEST(YamlLimits, DuplicateKeysAreRefused) {
  EXPECT_EQ(errorOf([] { YamlNode::loadText("a: 1\nb: 2\na: 3\n", "f.yaml"); }),
            "f.yaml: key 'a' is given twice (lines 1 and 3)");
  EXPECT_EQ(errorOf([] { YamlNode::loadText("task: {x: 1, y: 2, x: 1}\n", "f.yaml"); }),
            "f.yaml: key 'task.x' is given twice (lines 1 and 1)");
  EXPECT_EQ(errorOf([] { YamlNode::loadText("l: [{a: 1}, {b: 1, b: 2}]\n", "f.yaml"); }),
            "f.yaml: key 'l[1].b' is given twice (lines 1 and 1)");
}

TEST(YamlLimits, ExtraDocumentsAreRefused) {
  EXPECT_EQ(errorOf([] { YamlNode::loadText("a: 1\n---\nb: 2\n", "f.yaml"); }),
            "f.yaml: holds 2 YAML documents (a second one starts at line 3); expected one");
  EXPECT_EQ(errorOf([] { YamlNode::loadText("---\na: 1\n", "f.yaml"); }), "(no error)");
  EXPECT_EQ(errorOf([] { YamlNode::loadText("a: 1\n...\n", "f.yaml"); }), "(no error)");
}

// Found by fuzz/scenario_fuzzer: YAML::LoadAll never returned on a stray ',' after a flow
// mapping (one empty document after another, memory without bound).
TEST(YamlLimits, StrayCommaAfterTheDocumentEndsWithAnError) {
  EXPECT_EQ(errorOf([] { YamlNode::loadText("{a: 1},", "f.yaml"); }),
            "f.yaml: malformed YAML: more than 1000 documents (a stray character after the "
            "document?)");
}

TEST(YamlLimits, BinaryBytesAreEscapedInMessages) {
  const std::string msg = errorOf([] { YamlNode::loadText("x: 1\n", "f.yaml").allowOnly({"y"}); });
  EXPECT_EQ(msg, "f.yaml: unknown key 'x'");
  const std::string bin =
      errorOf([] { YamlNode::loadText("\x01\x02\x7f\xc3\xa9: 1\n", "f.yaml").allowOnly({"y"}); });
  EXPECT_EQ(bin, "f.yaml: unknown key '\\x01\\x02\\x7F\xc3\xa9'");  // valid UTF-8 is kept
  // A byte that is not UTF-8 is refused before the parser (docs/limits.md, "Text encoding").
  EXPECT_EQ(errorOf([] { YamlNode::loadText("\x01\x02\xff: 1\n", "f.yaml"); }),
            "f.yaml: not UTF-8 text: byte 0xFF at offset 2 is not valid UTF-8 (save it as UTF-8; "
            "docs/limits.md)");
  EXPECT_EQ(limits::printable("a\tb\nc\x7f"), "a\\x09b\\x0Ac\\x7F");
}

namespace {

// "a0: &a0 [1, 1, ...]" and @p levels - 1 lists of @p width aliases of the list before.
std::string aliasBomb(int levels, int width) {
  std::string text = "a0: &a0 [1";
  for (int k = 1; k < width; ++k) text += ", 1";
  text += "]\n";
  for (int i = 1; i < levels; ++i) {
    const std::string p = "*a" + std::to_string(i - 1);
    text.append("a")
        .append(std::to_string(i))
        .append(": &a")
        .append(std::to_string(i))
        .append(" [");
    for (int k = 0; k < width; ++k) text.append(k == 0 ? "" : ", ").append(p);
    text += "]\n";
  }
  return text;
}

}  // namespace

TEST(YamlLimits, AliasExpansionIsBounded) {
  const std::string text = aliasBomb(10, 8);
  EXPECT_THAT(errorOf([&] { YamlNode::loadText(text, "f.yaml"); }),
              HasSubstr("f.yaml: more than 16777216 YAML nodes"));
}

// Found by fuzz/scenario_fuzzer: an alias inside the collection its anchor names made yaml-cpp
// build a cycle, and the key check walked it with an ever longer key path (23 GB, then the OOM
// killer, for a 104-byte scenario).
TEST(YamlLimits, RecursiveAliasesAreRefused) {
  EXPECT_EQ(errorOf([] { YamlNode::loadText("a: &s {b: *s}\n", "f.yaml"); }),
            "f.yaml: line 1: an alias inside the collection it names (a recursive alias)");
  EXPECT_EQ(errorOf([] { YamlNode::loadText("a: &s [1, [2, *s]]\n", "f.yaml"); }),
            "f.yaml: line 1: an alias inside the collection it names (a recursive alias)");
  EXPECT_EQ(errorOf([] { YamlNode::loadText("a: &s\n  b: 1\n  c:\n    d: *s\n", "f.yaml"); }),
            "f.yaml: line 4: an alias inside the collection it names (a recursive alias)");
  // The fuzzer's input, as the scenario reader gets it.
  EXPECT_THAT(errorOf([] {
                YamlNode::loadText("tale: {sizze: &s  {nam,b :e rec: {size: *s}, x: *s}, x,ts/}\n",
                                   "s.yaml");
              }),
              HasSubstr("recursive alias"));
  // An alias after its anchor's collection has ended is an ordinary one, also when the name is
  // given again later; an anchor names the latest node given it, so in "c: &s [*s]" the alias is
  // the list itself (YAML's rule, and yaml-cpp's).
  EXPECT_EQ(errorOf([] { YamlNode::loadText("a: &s {b: 1}\nc: {d: *s}\n", "f.yaml"); }),
            "(no error)");
  EXPECT_EQ(errorOf([] {
              YamlNode::loadText("a: &s {b: 1}\nc: &t [*s]\nd: &s [1]\ne: [*s, *t]\n", "f.yaml");
            }),
            "(no error)");
  EXPECT_EQ(errorOf([] { YamlNode::loadText("a: &s {b: 1}\nc: &s [*s]\n", "f.yaml"); }),
            "f.yaml: line 2: an alias inside the collection it names (a recursive alias)");
}

// The node count is taken from the parser's events (an alias counts as its anchor's nodes), so a
// bomb far past 2^64 expanded nodes is refused at once and the count does not wrap.
// yaml-cpp takes about 500 bytes a node: the tree's memory is checked from the parser's events
// before it is built (a 256 MiB file of "- 1" lines would have needed 23 GB). An alias shares its
// anchor's node.
TEST(YamlLimits, TreeAboveTheMemoryIsRefusedBeforeItIsBuilt) {
  const ScopedEnv env("PLACECOVER_MAX_MEMORY", "1000000");
  std::string list = "[1";
  for (int i = 1; i < 10000; ++i) list += ", 1";
  list += "]";
  EXPECT_EQ(errorOf([&] { YamlNode::loadText("x: " + list + "\n", "f.yaml"); }),
            "f.yaml: the YAML tree of 10003 nodes needs an estimated 5.2 MiB of memory, more than "
            "the 976.6 KiB this machine has (docs/limits.md)");
  std::string aliases = "a: &a [1";
  for (int i = 1; i < 500; ++i) aliases += ", 1";
  aliases += "]\nb: [*a";
  for (int i = 1; i < 500; ++i) aliases += ", *a";
  aliases += "]\n";
  EXPECT_EQ(errorOf([&] { YamlNode::loadText(aliases, "f.yaml"); }), "(no error)");
}

TEST(YamlLimits, AliasCountSaturates) {
  const std::string text = aliasBomb(40, 10);
  EXPECT_EQ(errorOf([&] { YamlNode::loadText(text, "f.yaml"); }),
            "f.yaml: more than 16777216 YAML nodes (aliases count at every use; docs/limits.md)");
}

// ---- scenario caps (exit 3 / hangs before)

TEST(ScenarioLimits, TargetPointsAndGuardsAreCapped) {
  TempDir dir;
  const auto with = [&](const std::string& algorithm) {
    return scenarioError(dir,
                         scenario("poses: [[0, -0.75, 0]]", "algorithm: {" + algorithm + "}\n"));
  };
  EXPECT_EQ(with("target_points: 2147483647"),
            (dir.path() / "s.yaml").string() +
                ": key 'algorithm.target_points': must be in [1, 1000000] (docs/limits.md), got "
                "2147483647");
  EXPECT_THAT(with("n_guards: 2147483647"),
              HasSubstr("key 'algorithm.n_guards': must be in [1, 1000] (docs/limits.md)"));
  EXPECT_THAT(with("f_max: 2147483647"),
              HasSubstr("key 'algorithm.f_max': must be in [1, 100000] (docs/limits.md)"));
  EXPECT_EQ(with("target_points: 1000000, n_guards: 1000, f_max: 100000"), "(no error)");
}

TEST(ScenarioLimits, HugeGridsAreRefused) {
  TempDir dir;
  EXPECT_THAT(
      scenarioError(dir, scenario("grid: [{min: [0, 0], max: [1, 1], spacing: 1.0e-9}]")),
      HasSubstr("key 'placements.grid[0]': 8e+18 poses (positions x yaw_count): 8e+18 candidate "
                "poses in all are above the limit of 200000 (docs/limits.md)"));
  // Extents of +-1e9 (3.2e+19 poses) are now outside the world range (tests/io/ranges_test.cpp);
  // the widest world grid at the default spacing is 4e+08 positions x 8 yaws.
  EXPECT_THAT(scenarioError(dir, scenario("grid: [{min: [-1.0e4, -1.0e4], max: [1.0e4, 1.0e4]}]")),
              HasSubstr("key 'placements.grid[0]': 3200320008 poses"));
  EXPECT_THAT(
      scenarioError(dir, scenario("grid: [{min: [0, 0], max: [0, 0], yaw_count: 2147483647}]")),
      HasSubstr("key 'placements.grid[0]': 2147483647 poses"));
  // Two regions that fit alone but not together.
  EXPECT_THAT(scenarioError(dir, scenario("grid: [{min: [0, 0], max: [99, 99], yaw_count: 12}, "
                                          "{min: [0, 0], max: [99, 99], yaw_count: 12}]")),
              HasSubstr("key 'placements.grid[1]': 120000 poses (positions x yaw_count): 240000 "
                        "candidate poses in all"));
}

TEST(ScenarioLimits, ExplicitPosesAreCapped) {
  TempDir dir;
  std::string poses = "poses: [";
  for (std::uint64_t i = 0; i <= limits::kMaxCandidatePoses; ++i) poses += "[0, 0, 0],";
  poses.back() = ']';
  EXPECT_THAT(scenarioError(dir, scenario(poses)),
              HasSubstr("key 'placements.poses': 200001 candidate poses in all are above the "
                        "limit of 200000"));
}

TEST(ScenarioLimits, ReachabilitySettingsNameTheirKey) {
  TempDir dir;
  const auto with = [&](const std::string& r) {
    return scenarioError(dir, scenario("poses: [[0, -0.75, 0]]", "reachability: {" + r + "}\n"));
  };
  // Before: "buildMap: expected samples > 0, got 0" (no file, no key) after the transport checks.
  EXPECT_THAT(with("samples: 0"),
              HasSubstr("s.yaml: key 'reachability.samples': must be in [1, 1000000000]"));
  EXPECT_THAT(with("samples: 2147483647"),
              HasSubstr("key 'reachability.samples': must be in [1, 1000000000] (docs/limits.md), "
                        "got 2147483647"));
  EXPECT_THAT(
      with("resolution: 1.0e-7"),
      HasSubstr(
          "key 'reachability.resolution': must be in [0.001, 10] (docs/limits.md), got 1e-07"));
  EXPECT_THAT(
      with("directions: 1000"),
      HasSubstr("key 'reachability.directions': must be in [1, 256] (docs/limits.md), got 1000"));
}

TEST(ScenarioLimits, EdgeCheckStepNamesItsKey) {
  TempDir dir;
  // Before: "segmentSteps: segment of ... needs too many samples" during planning.
  EXPECT_THAT(scenarioError(dir, scenario("poses: [[0, -0.75, 0]]",
                                          "algorithm: {edge_check_step: 1.0e-300}\n")),
              HasSubstr("s.yaml: key 'algorithm.edge_check_step': must be in [0.0001, 1]"));
}

TEST(ScenarioLimits, JobAboveTheMemoryIsRefusedWithTheEstimate) {
  TempDir dir;
  const ScopedEnv env("PLACECOVER_MAX_MEMORY", "1000000");
  EXPECT_EQ(limits::memoryLimitBytes(), 1000000U);
  EXPECT_EQ(scenarioError(
                dir, scenario("poses: [[0, -0.75, 0]]", "algorithm: {target_points: 1000000}\n")),
            (dir.path() / "s.yaml").string() +
                ": a job of 1 candidate poses (placements) x 1000000 target points "
                "(algorithm.target_points) needs an estimated 107.1 MiB of memory, more than the "
                "976.6 KiB this machine has (docs/limits.md)");
  EXPECT_EQ(scenarioError(dir, scenario()), "(no error)");
}

TEST(MemoryLimit, UsesPhysicalMemory) {
  EXPECT_GT(limits::memoryLimitBytes(), 0U);
  EXPECT_NO_THROW(limits::checkMemory(1e6, "f", "a job"));
  EXPECT_THAT(errorOf([] { limits::checkMemory(1e30, "f", "a job"); }),
              HasSubstr("f: a job needs an estimated "));
  EXPECT_GE(limits::maxThreads(), limits::kMinThreadCap);
}

// ---- robot config consistency

TEST(RobotConfigLimits, TwoCouplingsDrivingOneJointAreRefused) {
  TempDir dir;
  dir.write("three.urdf", R"(<?xml version="1.0"?>
<robot name="three">
  <link name="base"/><link name="l1"/><link name="l2"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.5 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)");
  const std::string base =
      "urdf: three.urdf\nbase_link: base\ntool: {link: l2}\nplanning_joints: [j1]\n";
  EXPECT_EQ(errorOf([&] {
              loadRobotConfig(dir.write("one.yaml", base + "couplings: [{joint: j2, terms: {j1: "
                                                           "0.5}}]\n"));
            }),
            "(no error)");
  const auto two = dir.write("two.yaml", base +
                                             "couplings:\n  - {joint: j2, terms: {j1: 0.5}}\n"
                                             "  - {joint: j2, terms: {j1: -1.0}}\n");
  EXPECT_EQ(errorOf([&] { loadRobotConfig(two); }),
            two.string() + ": joint 'j2' has two couplings");
}

}  // namespace
}  // namespace placecover::io
