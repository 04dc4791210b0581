// pipeline/bound: the relation cache key follows the settings rows, and computeBound's optimum
// covers what the verified relation can cover, from the cache the second time.
#include "placecover/pipeline/bound.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "placecover/core/error.hpp"
#include "placecover/io/scenario_run.hpp"

namespace placecover::pipeline {
namespace {

// Changes the value @p ref refers to (any type).
void perturb(const SettingRef& ref) {
  std::visit(
      [](auto* v) {
        using T = std::remove_pointer_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::string>) {
          *v += "x";
        } else if constexpr (std::is_same_v<T, bool>) {
          *v = !*v;
        } else if constexpr (std::is_same_v<T, NameList>) {
          *v = *v ? NameList{} : NameList{std::vector<std::string>{"tool_link"}};
        } else if constexpr (std::is_same_v<T, double>) {
          *v = *v * 1.5 + 0.01;
        } else {
          *v += 1;
        }
      },
      ref);
}

TEST(RelationKey, ChangesWithEveryRowTheRelationDependsOnAndNoOther) {
  const PlannerConfig base;
  const std::uint64_t key = relationSettingsKey(base);
  int affecting = 0;
  for (const SettingRow* row : allSettings()) {
    PlannerConfig c;
    perturb(row->ref(c));
    const bool affects = affectsRelation(*row);
    affecting += affects ? 1 : 0;
    if (affects) {
      EXPECT_NE(relationSettingsKey(c), key) << row->path;
    } else {
      EXPECT_EQ(relationSettingsKey(c), key) << row->path;
    }
  }
  // The seed, the task, the map settings and the verification's own rows at least.
  EXPECT_GE(affecting, 1 + 6 + 4 + 2);
  for (const char* path :
       {"algorithm.verify_ik_attempts", "algorithm.reach_dilation", "task.clearance", "seed"}) {
    ASSERT_NE(findSetting(path), nullptr) << path;
    EXPECT_TRUE(affectsRelation(*findSetting(path))) << path;
  }
  for (const char* path : {"algorithm.edge_time_limit", "algorithm.tour"}) {
    ASSERT_NE(findSetting(path), nullptr) << path;
    EXPECT_FALSE(affectsRelation(*findSetting(path))) << path;
  }
}

// A new row marked `verification` (SettingRow::verifies) changes the key with no other edit.
TEST(RelationKey, ANewVerificationRowChangesTheKeyByItself) {
  static constexpr SettingRow kFresh[] = {
      number("algorithm.verify_new_setting", "", PLACECOVER_FIELD(algorithm.n_guards), 10,
             closed(1, 100), "a new verification setting")
          .verifies(),
      number("algorithm.plan_new_setting", "", PLACECOVER_FIELD(algorithm.edge_time_limit), 1.0,
             closed(0, 100), "a new planning setting"),
  };
  const std::vector<const SettingRow*> table = {&kFresh[0], &kFresh[1]};
  PlannerConfig c;
  const std::uint64_t before = relationSettingsKey(c, table);
  c.algorithm.n_guards += 1;
  EXPECT_NE(relationSettingsKey(c, table), before);
  c.algorithm.n_guards -= 1;
  c.algorithm.edge_time_limit *= 2;
  EXPECT_EQ(relationSettingsKey(c, table), before);
}

class Bound : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto cache = std::filesystem::temp_directory_path() / "placecover-test-cache";
    ::setenv("PLACECOVER_CACHE_DIR", cache.c_str(), 0);
    prepared_ = new io::PreparedScenario(
        io::prepareScenario(io::loadScenario(std::filesystem::path(PLACECOVER_SOURCE_DIR) /
                                             "scenarios/small_humanoid/scenario.yaml"),
                            1));
  }
  static void TearDownTestSuite() {
    delete prepared_;
    prepared_ = nullptr;
  }
  static io::PreparedScenario* prepared_;
};
io::PreparedScenario* Bound::prepared_ = nullptr;

TEST_F(Bound, OptimumCoversEveryCoverablePointAndComesFromTheCacheTheSecondTime) {
  const io::PreparedScenario& p = *prepared_;
  BoundSettings bs;
  bs.coverage = 0.5;
  bs.use_cache = false;
  const BoundResult uncached = computeBound(p, p.config, bs);
  EXPECT_FALSE(uncached.from_cache);
  std::filesystem::remove(uncached.cache_file);  // left by an earlier test run
  bs.use_cache = true;
  const BoundResult first = computeBound(p, p.config, bs);
  EXPECT_EQ(first.full.cover.chosen, uncached.full.cover.chosen);
  EXPECT_FALSE(first.from_cache);
  EXPECT_GT(first.pairs_checked, 0U);
  EXPECT_EQ(first.target_points, p.targets->size());
  EXPECT_EQ(first.candidate_poses, p.G.size());
  EXPECT_GT(first.coverable_points, 0U);
  EXPECT_LE(first.coverable_points, first.target_points);
  EXPECT_EQ(first.full.cover.covered, first.coverable_points);
  EXPECT_LE(first.full.cover.lower_bound, static_cast<int>(first.full.cover.chosen.size()));
  ASSERT_TRUE(first.partial.has_value());
  EXPECT_LE(first.partial->cover.chosen.size(), first.full.cover.chosen.size());
  EXPECT_TRUE(std::filesystem::exists(first.cache_file));

  const BoundResult second = computeBound(p, p.config, bs);
  EXPECT_TRUE(second.from_cache);
  EXPECT_EQ(second.cache_file, first.cache_file);
  EXPECT_EQ(second.coverable_points, first.coverable_points);
  EXPECT_EQ(second.pairs_coverable, first.pairs_coverable);
  EXPECT_EQ(second.full.cover.chosen, first.full.cover.chosen);

  // A relation-affecting setting is another cache file; a planning setting is not.
  PlannerConfig dilated = p.config;
  dilated.algorithm.reach_dilation += 1;
  EXPECT_NE(relationKey(p, dilated, bs.effort), relationKey(p, p.config, bs.effort));
  PlannerConfig slower = p.config;
  slower.algorithm.edge_time_limit *= 2;
  EXPECT_EQ(relationKey(p, slower, bs.effort), relationKey(p, p.config, bs.effort));
  EXPECT_NE(relationKey(p, p.config, placement::VerifyEffort::kExhaustive),
            relationKey(p, p.config, bs.effort));
}

TEST_F(Bound, BadSettingsFailBeforeAnyWork) {
  BoundSettings bs;
  bs.coverage = 1.5;
  EXPECT_THROW(computeBound(*prepared_, prepared_->config, bs), InvalidArgument);
  bs.coverage.reset();
  bs.time_limit_s = 0.0;
  EXPECT_THROW(checkBoundSettings(bs), InvalidArgument);
  EXPECT_THROW(computeBound(PreparedProblem{}, PlannerConfig{}, {}), InvalidArgument);
}

}  // namespace
}  // namespace placecover::pipeline
