// Stopping the planners through CombinedProgress::should_stop (what SIGINT/SIGTERM do in the CLI).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>

#include "placecover/io/scenario.hpp"
#include "placecover/io/scenario_run.hpp"
#include "placecover/io/solution_json.hpp"
#include "placecover/pipeline/registry.hpp"

namespace placecover::io {
namespace {

const std::filesystem::path kSmall =
    std::filesystem::path(PLACECOVER_SOURCE_DIR) / "scenarios/small_humanoid/scenario.yaml";

PreparedScenario prepared(const std::string& mode) {
  static const bool cache_set = [] {
    const auto dir = std::filesystem::temp_directory_path() / "placecover-test-cache";
    ::setenv("PLACECOVER_CACHE_DIR", dir.c_str(), 0);
    return true;
  }();
  (void)cache_set;
  Scenario scenario = loadScenario(kSmall);
  pipeline::applyMode(scenario.config, mode, scenario.given);
  return prepareScenario(std::move(scenario), 3);
}

// The solution without its timings.
nlohmann::json withoutTimes(const PreparedScenario& p, const placement::Solution& sol) {
  nlohmann::json doc = solutionToJson(p, sol);
  nlohmann::json flat = doc.flatten();
  for (auto it = flat.begin(); it != flat.end();) {
    const std::string& key = it.key();
    const bool timing = key.find("runtime") != std::string::npos ||
                        key.find("elapsed") != std::string::npos ||
                        key.find("seconds") != std::string::npos ||
                        key.find("_s") == key.size() - 2 || key.find("time") != std::string::npos;
    it = timing ? flat.erase(it) : std::next(it);
  }
  return flat.unflatten();
}

class Interrupt : public ::testing::TestWithParam<std::string> {};

TEST_P(Interrupt, AStopCheckThatNeverFiresChangesNothing) {
  const PreparedScenario p = prepared(GetParam());
  const auto planners = pipeline::makePlanners(p.config);
  const placement::Solution plain = pipeline::plan(p, p.config, planners);
  std::atomic<int> polls{0};
  placement::CombinedProgress progress;
  progress.should_stop = [&polls] {
    ++polls;
    return false;
  };
  const placement::Solution checked = pipeline::plan(p, p.config, planners, progress);
  EXPECT_GT(polls.load(), 0);
  EXPECT_FALSE(plain.interrupted);
  EXPECT_FALSE(checked.interrupted);
  EXPECT_EQ(withoutTimes(p, plain), withoutTimes(p, checked));
}

TEST_P(Interrupt, AStopBeforePlanningKeepsNoPartialSolution) {
  const PreparedScenario p = prepared(GetParam());
  placement::CombinedProgress progress;
  progress.should_stop = [] { return true; };
  const placement::Solution sol =
      pipeline::plan(p, p.config, pipeline::makePlanners(p.config), progress);
  EXPECT_TRUE(sol.interrupted);
  EXPECT_TRUE(sol.partials.empty());
  EXPECT_TRUE(sol.covered.empty());
  EXPECT_EQ(solutionToJson(p, sol)["interrupted"], true);
}

TEST_P(Interrupt, AStopAfterTheFirstPartialSolutionKeepsIt) {
  const PreparedScenario p = prepared(GetParam());
  const auto planners = pipeline::makePlanners(p.config);
  const placement::Solution full = pipeline::plan(p, p.config, planners);
  ASSERT_GE(full.partials.size(), 2U) << "the scenario needs two placements for this test";
  std::atomic<bool> stop{false};
  placement::CombinedProgress progress = [&stop](const placement::Solution&) { stop = true; };
  progress.should_stop = [&stop] { return stop.load(); };
  const placement::Solution sol = pipeline::plan(p, p.config, planners, progress);
  EXPECT_TRUE(sol.interrupted);
  ASSERT_EQ(sol.partials.size(), 1U);
  EXPECT_EQ(sol.partials[0].pose_index, full.partials[0].pose_index);
  EXPECT_EQ(sol.partials[0].plan.covered, full.partials[0].plan.covered);
  EXPECT_EQ(sol.covered, sol.partials[0].plan.covered);
}

INSTANTIATE_TEST_SUITE_P(Modes, Interrupt, ::testing::Values("paper", "best"));

}  // namespace
}  // namespace placecover::io
