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

// Changes the value @p s refers to (any type).
void perturb(const Setting& s) {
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
      s.ref);
}

TEST(RelationKey, ChangesWithEveryRowTheRelationDependsOnAndNoOther) {
  PlannerConfig base;
  const std::uint64_t key = relationSettingsKey(settingsOf(base));
  int affecting = 0;
  const std::size_t rows = settingsOf(base).size();
  for (std::size_t i = 0; i < rows; ++i) {
    PlannerConfig c;
    const std::vector<Setting> settings = settingsOf(c);
    perturb(settings[i]);
    const bool affects = affectsRelation(*settings[i].info);
    affecting += affects ? 1 : 0;
    if (affects) {
      EXPECT_NE(relationSettingsKey(settings), key) << settings[i].path();
    } else {
      EXPECT_EQ(relationSettingsKey(settings), key) << settings[i].path();
    }
  }
  // The seed, the task, the map settings and the verification's own rows at least.
  EXPECT_GE(affecting, 1 + 6 + 4 + 2);
  PlannerConfig c;
  for (const Setting& s : settingsOf(c)) {
    if (s.path() == "algorithm.verify_ik_attempts" || s.path() == "algorithm.reach_dilation" ||
        s.path() == "task.clearance" || s.path() == "seed") {
      EXPECT_TRUE(affectsRelation(*s.info)) << s.path();
    }
    if (s.path() == "algorithm.edge_time_limit" || s.path() == "algorithm.tour") {
      EXPECT_FALSE(affectsRelation(*s.info)) << s.path();
    }
  }
}

// A new row marked `verification` changes the key with no other edit.
TEST(RelationKey, ANewVerificationRowChangesTheKeyByItself) {
  SettingInfo fresh{};
  fresh.section = "algorithm";
  fresh.key = "verify_new_setting";
  fresh.verification = true;
  SettingInfo other = fresh;
  other.key = "plan_new_setting";
  other.verification = false;
  int value = 3;
  double unrelated = 1.0;
  const std::vector<Setting> settings = {{&fresh, &value}, {&other, &unrelated}};
  const std::uint64_t before = relationSettingsKey(settings);
  value = 4;
  EXPECT_NE(relationSettingsKey(settings), before);
  value = 3;
  unrelated = 2.0;
  EXPECT_EQ(relationSettingsKey(settings), before);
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
