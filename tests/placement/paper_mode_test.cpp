// Mode paper reproduces the published method and must not drift when mode best changes: the
// small scenario's mode paper solutions, recorded with the planner of 85a5f67 (before issue 21).
// Path lengths are compared to 1e-9 relative rather than bit for bit (glibc picks its sin/cos
// by CPU); counts and poses exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "placecover/io/scenario_run.hpp"

namespace placecover {
namespace {

struct Recorded {
  int guards;
  std::size_t covered;
  double path_length_m;
  double x;
  double y;
  double yaw;
};

TEST(PaperMode, SmallScenarioSolutionsAreTheRecordedOnes) {
  const auto cache = std::filesystem::temp_directory_path() / "placecover-test-cache";
  ::setenv("PLACECOVER_CACHE_DIR", cache.c_str(), 0);
  const std::vector<std::vector<Recorded>> recorded = {
      {{5, 25, 1.4411047100745233, -0.2, -0.75, 0.0},
       {3, 10, 0.9605005629578911, 0.0, 0.75, 3.14159265},
       {1, 1, 0.5970720727932632, 0.0, -0.75, 0.0}},
      {{4, 13, 1.3916905344635961, -0.2, -0.75, 0.0},
       {2, 10, 1.5830493387294855, 0.0, 0.75, 3.14159265},
       {1, 6, 0.5976027236471746, 0.0, -0.75, 0.0}}};
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    io::Scenario s = io::loadScenario(std::filesystem::path(PLACECOVER_SOURCE_DIR) /
                                      "scenarios/small_humanoid/scenario.yaml");
    pipeline::applyMode(s.config, "paper", s.given);
    const io::PreparedScenario p = io::prepareScenario(std::move(s), seed);
    const placement::Solution sol = pipeline::plan(p, p.config);
    const auto& want = recorded[seed - 1];
    ASSERT_EQ(sol.partials.size(), want.size()) << "seed " << seed;
    for (std::size_t k = 0; k < want.size(); ++k) {
      const auto& got = sol.partials[k];
      EXPECT_EQ(static_cast<int>(got.plan.guards.size()), want[k].guards) << seed << "/" << k;
      EXPECT_EQ(got.plan.covered.size(), want[k].covered) << seed << "/" << k;
      EXPECT_NEAR(got.plan.path_length_m, want[k].path_length_m, 1e-9 * want[k].path_length_m)
          << seed << "/" << k;
      EXPECT_NEAR(got.X_WB.translation().x(), want[k].x, 1e-12);
      EXPECT_NEAR(got.X_WB.translation().y(), want[k].y, 1e-12);
      EXPECT_NEAR(std::atan2(got.X_WB.linear()(1, 0), got.X_WB.linear()(0, 0)), want[k].yaw, 1e-9);
    }
  }
}

}  // namespace
}  // namespace placecover
