// Every numeric setting has a finite range (issue 22, part 4): values a fuzz run found accepted
// (and planned) before are refused by the scenario reader with the file and the key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "../support/temp_dir.hpp"
#include "placecover/core/error.hpp"
#include "placecover/io/scenario.hpp"

namespace placecover::io {
namespace {

using placecover::testing::TempDir;

std::string withSection(const std::string& section, const std::string& key,
                        const std::string& value) {
  return "robot: " + std::string(PLACECOVER_SOURCE_DIR) +
         "/robots/humanoid/robot.yaml\n"
         "targets: [{rectangle: {size: [1, 1]}, xyz: [0, 0, 0.8]}]\n"
         "placements: {poses: [[0, -0.75, 0]]}\n" +
         section + ": {" + key + ": " + value + "}\n";
}

std::string errorOf(const TempDir& dir, const std::string& text) {
  const auto path = dir.write("s.yaml", text);
  try {
    loadScenario(path);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SettingLimits, FuzzFoundValuesAreRefusedNamingFileAndKey) {
  TempDir dir;
  const std::string file = (dir.path() / "s.yaml").string();
  EXPECT_EQ(errorOf(dir, withSection("task", "coverage_radius", "1.0e30")),
            file + ": key 'task.coverage_radius': must be in (0, 10] (docs/limits.md), got 1e+30");
  EXPECT_EQ(errorOf(dir, withSection("task", "standoff", "1.0e30")),
            file + ": key 'task.standoff': must be in [0, 10] (docs/limits.md), got 1e+30");
  EXPECT_EQ(errorOf(dir, withSection("reachability", "resolution", "1.0e30")),
            file +
                ": key 'reachability.resolution': must be in [0.001, 10] (docs/limits.md), got "
                "1e+30");
  EXPECT_EQ(errorOf(dir, withSection("algorithm", "edge_time_limit", "1.0e30")),
            file +
                ": key 'algorithm.edge_time_limit': must be in (0, 3600] (docs/limits.md), got "
                "1e+30");
  EXPECT_EQ(errorOf(dir, withSection("algorithm", "simplification_steps", "2147483647")),
            file +
                ": key 'algorithm.simplification_steps': must be in [0, 1000000] "
                "(docs/limits.md), got 2147483647");
}

TEST(SettingLimits, TheOtherNewCapsAndTheirEdges) {
  TempDir dir;
  EXPECT_THAT(errorOf(dir, withSection("algorithm", "ilp_time_limit", "1.0e9")),
              ::testing::HasSubstr("key 'algorithm.ilp_time_limit': must be in (0, 86400]"));
  EXPECT_THAT(errorOf(dir, withSection("algorithm", "edge_max_samples", "100000000")),
              ::testing::HasSubstr("key 'algorithm.edge_max_samples': must be in [0, 10000000]"));
  EXPECT_THAT(errorOf(dir, withSection("algorithm", "max_placements", "2147483647")),
              ::testing::HasSubstr("key 'algorithm.max_placements': must be in [0, 200000]"));
  EXPECT_THAT(errorOf(dir, withSection("algorithm", "edge_check_step", "2")),
              ::testing::HasSubstr("key 'algorithm.edge_check_step': must be in [0.0001, 1]"));
  // The largest allowed values load.
  EXPECT_EQ(errorOf(dir, withSection("task", "coverage_radius", "10")), "(no error)");
  EXPECT_EQ(errorOf(dir, withSection("algorithm", "edge_time_limit", "3600")), "(no error)");
  EXPECT_EQ(errorOf(dir, withSection("algorithm", "simplification_steps", "1000000")),
            "(no error)");
}

}  // namespace
}  // namespace placecover::io
