// task.clearance pads the robot but not its end effector: a wiping hand may come within the
// standoff of the surface it wipes (issue 21).
#include <gtest/gtest.h>

#include <cstdlib>

#include "../support/temp_dir.hpp"
#include "placecover/core/error.hpp"
#include "placecover/io/bound.hpp"
#include "placecover/io/scenario_run.hpp"

namespace placecover {
namespace {

const std::string kHumanoid =
    (std::filesystem::path(PLACECOVER_SOURCE_DIR) / "robots/humanoid/robot.yaml").string();

// The humanoid wipes a table top. Its hand box reaches 2 cm past the tool frame (tcp_r), the
// standoff is 4 cm and the target lies 1 mm above the table: the hand stays at most 2.1 cm above
// the table, less than the 3 cm clearance (standoff - clearance = 1 cm < 2 cm).
std::string wipingScenario(const std::string& task_extra) {
  return "robot: " + kHumanoid +
         "\nseed: 3\n"
         "environment: [{name: table, box: {size: [0.8, 0.6, 0.8]}, xyz: [0, 0, 0.4]}]\n"
         "targets: [{name: top, rectangle: {size: [0.4, 0.2]}, xyz: [0, -0.1, 0.801]}]\n"
         "placements: {poses: [[0, -0.75, 0], [0.2, -0.75, 0], [-0.2, -0.75, 0]]}\n"
         "task: {coverage_radius: 0.1, normal_tolerance: 0.6, standoff: 0.04, clearance: 0.03" +
         task_extra +
         "}\n"
         "algorithm: {target_points: 40}\n"
         "reachability: {resolution: 0.08, samples: 100000, directions: 32}\n";
}

pipeline::BoundResult bound(const testing::TempDir& dir, const std::string& name,
                            const std::string& text) {
  static const bool cache_set = [] {
    const auto cache = std::filesystem::temp_directory_path() / "placecover-test-cache";
    ::setenv("PLACECOVER_CACHE_DIR", cache.c_str(), 0);
    return true;
  }();
  (void)cache_set;
  const io::PreparedScenario p = io::prepareScenario(io::loadScenario(dir.write(name, text)), 3);
  pipeline::BoundSettings bs;
  bs.use_cache = false;
  return pipeline::computeBound(p, p.config, bs);
}

TEST(Clearance, TheEndEffectorIsExemptSoAWipingHandCoversTheTable) {
  testing::TempDir dir;
  const pipeline::BoundResult exempt = bound(dir, "exempt.yaml", wipingScenario(""));
  EXPECT_EQ(exempt.coverable_points, exempt.target_points);
  EXPECT_EQ(exempt.target_points, 40U);
  // Padding the hand too makes every wiping configuration invalid.
  const pipeline::BoundResult padded =
      bound(dir, "padded.yaml", wipingScenario(", clearance_exempt_links: []"));
  EXPECT_EQ(padded.coverable_points, 0U);
  // So does a tool clearance larger than the hand's 2.1 cm.
  const pipeline::BoundResult tool =
      bound(dir, "tool.yaml", wipingScenario(", tool_clearance: 0.025"));
  EXPECT_EQ(tool.coverable_points, 0U);
  // Exempting the hand by name is the default set minus the wrist sphere: still coverable.
  const pipeline::BoundResult named =
      bound(dir, "named.yaml", wipingScenario(", clearance_exempt_links: [hand_r, tcp_r]"));
  EXPECT_EQ(named.coverable_points, named.target_points);
}

TEST(Clearance, AnEnvironmentItemsOwnClearanceReplacesTheTasks) {
  testing::TempDir dir;
  std::string text = wipingScenario(", clearance_exempt_links: []");
  const std::string table = "xyz: [0, 0, 0.4]}";
  text.replace(text.find(table), table.size(), "xyz: [0, 0, 0.4], clearance: 0.005}");
  const pipeline::BoundResult b = bound(dir, "item.yaml", text);
  EXPECT_EQ(b.coverable_points, b.target_points);
}

TEST(Clearance, BadClearanceSettingsNameTheKey) {
  testing::TempDir dir;
  const auto expectError = [&](const std::string& name, const std::string& text,
                               const std::string& what) {
    const auto f = dir.write(name, text);
    try {
      io::loadScenario(f);
      ADD_FAILURE() << "expected an error for " << name;
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()), f.string() + ": " + what);
    }
  };
  expectError("a.yaml", wipingScenario(", tool_clearance: -1"),
              "key 'task.tool_clearance': must be in [0, 10] (docs/limits.md), got -1.000000");
  expectError("b.yaml", wipingScenario(", clearance_exempt_links: hand_r"),
              "key 'task.clearance_exempt_links': expected a list of strings");
  std::string item = wipingScenario("");
  const std::string table = "xyz: [0, 0, 0.4]}";
  item.replace(item.find(table), table.size(), "xyz: [0, 0, 0.4], clearance: 11}");
  expectError("c.yaml", item,
              "key 'environment[0].clearance': must be in [0, 10] (docs/limits.md), got "
              "11.000000");
  expectError("d.yaml", wipingScenario(", clearance_exempt_links: [tcp_r, no_link]"),
              "key 'task.clearance_exempt_links[1]': robot 'humanoid' has no link 'no_link'");
}

}  // namespace
}  // namespace placecover
