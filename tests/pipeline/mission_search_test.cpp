// Objective time (issue 24): the local search over the cover never raises the total mission time
// against objective placements, keeps every covered point, and is deterministic at any thread
// count.
#include "placecover/pipeline/mission_search.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "placecover/io/scenario_run.hpp"
#include "placecover/pipeline/problem.hpp"

namespace placecover::pipeline {
namespace {

std::filesystem::path smallScenario() {
  return std::filesystem::path(PLACECOVER_SOURCE_DIR) / "scenarios/small_humanoid/scenario.yaml";
}

placement::Solution planWith(const std::string& objective, int threads) {
  const auto cache = std::filesystem::temp_directory_path() / "placecover-test-cache";
  ::setenv("PLACECOVER_CACHE_DIR", cache.c_str(), 0);
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                            static_cast<std::size_t>(threads));
  io::Scenario scenario = io::loadScenario(smallScenario());
  applyMode(scenario.config, "best", scenario.given);
  scenario.mission.given = true;
  scenario.mission.objective = objective;
  const io::PreparedScenario prepared = io::prepareScenario(scenario, 3);
  return plan(prepared, prepared.config);
}

TEST(MissionSearch, NeverSlowerKeepsCoverageAndIsDeterministic) {
  const placement::Solution placements = planWith("placements", 1);
  const placement::Solution time = planWith("time", 1);
  ASSERT_TRUE(placements.mission.planned);
  ASSERT_TRUE(time.mission.planned);
  EXPECT_EQ(time.mission.objective, "time");
  EXPECT_LE(time.mission.total_time_s, placements.mission.total_time_s + 1e-9);
  EXPECT_EQ(time.covered, placements.covered);
  // The partials cover what the solution says, each point once at least.
  std::vector<int> union_of;
  for (const auto& part : time.partials) {
    union_of.insert(union_of.end(), part.plan.covered.begin(), part.plan.covered.end());
  }
  std::sort(union_of.begin(), union_of.end());
  union_of.erase(std::unique(union_of.begin(), union_of.end()), union_of.end());
  EXPECT_EQ(union_of, time.covered);
  // The mission is that of the partials: every partial once in the order, arm time theirs.
  EXPECT_EQ(time.mission.order.size(), time.partials.size());
  EXPECT_NEAR(time.mission.arm_time_s, time.executionTime(), 1e-9);
  ASSERT_FALSE(time.mission.pareto.empty());
  EXPECT_NEAR(time.mission.pareto.back().second, time.mission.total_time_s, 1e-9);
  for (std::size_t k = 1; k < time.mission.pareto.size(); ++k) {
    EXPECT_GT(time.mission.pareto[k].first, time.mission.pareto[k - 1].first);
    EXPECT_LT(time.mission.pareto[k].second, time.mission.pareto[k - 1].second);
  }

  const placement::Solution two = planWith("time", 2);
  ASSERT_EQ(two.partials.size(), time.partials.size());
  for (std::size_t k = 0; k < two.partials.size(); ++k) {
    EXPECT_EQ(two.partials[k].pose_index, time.partials[k].pose_index);
    EXPECT_EQ(two.partials[k].plan.covered, time.partials[k].plan.covered);
  }
  EXPECT_EQ(two.mission.order, time.mission.order);
  EXPECT_DOUBLE_EQ(two.mission.total_time_s, time.mission.total_time_s);
  EXPECT_EQ(two.mission.search_moves, time.mission.search_moves);
}

}  // namespace
}  // namespace placecover::pipeline
