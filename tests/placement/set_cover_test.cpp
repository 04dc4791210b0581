#include "placecover/placement/set_cover.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "placecover/core/error.hpp"
#include "placecover/core/rng.hpp"

namespace placecover::placement {
namespace {

std::vector<Bitset> randomSets(Rng& rng, std::size_t num_sets, std::size_t universe, double p) {
  std::vector<Bitset> sets(num_sets, Bitset(universe));
  for (auto& s : sets) {
    for (std::size_t e = 0; e < universe; ++e) {
      if (rng.uniform() < p) s.set(e);
    }
  }
  return sets;
}

Bitset unionOf(const std::vector<Bitset>& sets, const std::vector<int>& chosen,
               std::size_t universe) {
  Bitset u(universe);
  for (int s : chosen) {
    for (int e : sets[static_cast<std::size_t>(s)].ids()) u.set(static_cast<std::size_t>(e));
  }
  return u;
}

std::size_t requiredFor(double coverage, std::size_t coverable) {
  return static_cast<std::size_t>(std::ceil(coverage * static_cast<double>(coverable) - 1e-9));
}

/// Fewest sets whose union holds at least @p required elements.
int bruteForce(const std::vector<Bitset>& sets, std::size_t universe, std::size_t required) {
  int best = std::numeric_limits<int>::max();
  const std::uint32_t n = static_cast<std::uint32_t>(sets.size());
  for (std::uint32_t mask = 0; mask < (1U << n); ++mask) {
    const int k = std::popcount(mask);
    if (k >= best) continue;
    std::vector<int> chosen;
    for (std::uint32_t i = 0; i < n; ++i) {
      if ((mask >> i) & 1U) chosen.push_back(static_cast<int>(i));
    }
    if (unionOf(sets, chosen, universe).count() >= required) best = k;
  }
  return best;
}

void expectValid(const std::vector<Bitset>& sets, std::size_t universe, const SetCoverResult& r) {
  EXPECT_TRUE(std::is_sorted(r.chosen.begin(), r.chosen.end()));
  EXPECT_EQ(std::adjacent_find(r.chosen.begin(), r.chosen.end()), r.chosen.end());
  for (int s : r.chosen) {
    ASSERT_GE(s, 0);
    ASSERT_LT(static_cast<std::size_t>(s), sets.size());
  }
  EXPECT_EQ(r.covered, unionOf(sets, r.chosen, universe).count());
  EXPECT_GE(r.covered, r.required);
  EXPECT_LE(r.lower_bound, static_cast<int>(r.chosen.size()));
  EXPECT_GE(r.lower_bound, 0);
  EXPECT_LE(static_cast<int>(r.chosen.size()), r.greedy_count);
  if (r.status == SetCoverStatus::kOptimal) {
    EXPECT_EQ(r.lower_bound, static_cast<int>(r.chosen.size()));
  }
}

TEST(SetCover, MatchesBruteForceOnSmallRandomInstances) {
  Rng rng(11);
  for (int trial = 0; trial < 40; ++trial) {
    const std::size_t num_sets = 1 + rng.below(12);
    const std::size_t universe = 1 + rng.below(30);
    const double p = rng.uniform(0.05, 0.5);
    std::vector<Bitset> sets = randomSets(rng, num_sets, universe, p);
    Bitset all(universe);
    for (const auto& s : sets) {
      for (int e : s.ids()) all.set(static_cast<std::size_t>(e));
    }
    const std::size_t coverable = all.count();
    for (double coverage : {1.0, 0.8}) {
      SCOPED_TRACE("trial " + std::to_string(trial) + ", coverage " + std::to_string(coverage));
      const SetCoverResult r = solveSetCover(sets, universe, {.coverage = coverage});
      EXPECT_EQ(r.coverable, coverable);
      if (coverable == 0) {
        EXPECT_EQ(r.status, SetCoverStatus::kEmpty);
        continue;
      }
      const std::size_t required = requiredFor(coverage, coverable);
      EXPECT_EQ(r.required, required);
      ASSERT_EQ(r.status, SetCoverStatus::kOptimal);
      EXPECT_EQ(static_cast<int>(r.chosen.size()), bruteForce(sets, universe, required));
      expectValid(sets, universe, r);
      const auto greedy = greedySetCover(sets, universe, required);
      EXPECT_EQ(r.greedy_count, static_cast<int>(greedy.size()));
      EXPECT_GE(unionOf(sets, greedy, universe).count(), required);
    }
  }
}

/// A = 0..6 and B = 7..13 cover everything; greedy takes C (8 elements), then D, then E.
std::vector<Bitset> greedyTrap() {
  std::vector<Bitset> sets(5, Bitset(14));
  for (int e = 0; e <= 6; ++e) sets[0].set(static_cast<std::size_t>(e));
  for (int e = 7; e <= 13; ++e) sets[1].set(static_cast<std::size_t>(e));
  for (int e : {0, 1, 2, 3, 7, 8, 9, 10}) sets[2].set(static_cast<std::size_t>(e));
  for (int e : {4, 5, 11, 12}) sets[3].set(static_cast<std::size_t>(e));
  for (int e : {6, 13}) sets[4].set(static_cast<std::size_t>(e));
  return sets;
}

TEST(SetCover, BeatsGreedyOnTheClassicTrap) {
  const auto sets = greedyTrap();
  EXPECT_EQ(greedySetCover(sets, 14, 14), (std::vector<int>{2, 3, 4}));
  const SetCoverResult r = solveSetCover(sets, 14);
  EXPECT_EQ(r.status, SetCoverStatus::kOptimal);
  EXPECT_EQ(r.chosen, (std::vector<int>{0, 1}));
  EXPECT_EQ(r.greedy_count, 3);
  EXPECT_EQ(r.lower_bound, 2);
  EXPECT_EQ(r.coverable, 14U);
  EXPECT_EQ(r.required, 14U);
  EXPECT_EQ(r.covered, 14U);
  EXPECT_GE(r.runtime_s, 0.0);
}

TEST(SetCover, GreedyPicksMostNewElementsFirstAndStopsAtRequired) {
  const auto sets = greedyTrap();
  EXPECT_EQ(greedySetCover(sets, 14, 8), (std::vector<int>{2}));
  EXPECT_EQ(greedySetCover(sets, 14, 9), (std::vector<int>{2, 3}));
  EXPECT_TRUE(greedySetCover(sets, 14, 0).empty());
  // Ties go to the lowest index.
  std::vector<Bitset> ties(3, Bitset(4));
  ties[0].set(0);
  ties[1].set(1);
  ties[1].set(2);
  ties[2].set(2);
  ties[2].set(3);
  EXPECT_EQ(greedySetCover(ties, 4, 4), (std::vector<int>{1, 0, 2}));
}

TEST(SetCover, DropsEmptySetsButReportsInputIndices) {
  auto sets = greedyTrap();
  sets.insert(sets.begin(), Bitset(14));
  sets.insert(sets.begin() + 2, Bitset(14));
  const SetCoverResult r = solveSetCover(sets, 14);
  EXPECT_EQ(r.status, SetCoverStatus::kOptimal);
  EXPECT_EQ(r.chosen, (std::vector<int>{1, 3}));
  expectValid(sets, 14, r);
}

TEST(SetCover, PartialCoverageNeedsOnlyTheRequiredFraction) {
  const auto sets = greedyTrap();
  const SetCoverResult r = solveSetCover(sets, 14, {.coverage = 0.5});
  EXPECT_EQ(r.status, SetCoverStatus::kOptimal);
  EXPECT_EQ(r.required, 7U);
  EXPECT_EQ(r.chosen.size(), 1U);
  EXPECT_EQ(r.greedy_count, 1);
  expectValid(sets, 14, r);
}

TEST(SetCover, EmptyInputsGiveEmptyStatus) {
  for (const auto& sets : {std::vector<Bitset>{}, std::vector<Bitset>(3, Bitset(10))}) {
    const SetCoverResult r = solveSetCover(sets, 10);
    EXPECT_EQ(r.status, SetCoverStatus::kEmpty);
    EXPECT_TRUE(r.chosen.empty());
    EXPECT_EQ(r.lower_bound, 0);
    EXPECT_EQ(r.coverable, 0U);
    EXPECT_EQ(r.required, 0U);
    EXPECT_EQ(r.covered, 0U);
  }
  const SetCoverResult r = solveSetCover({}, 0);
  EXPECT_EQ(r.status, SetCoverStatus::kEmpty);
}

TEST(SetCover, RejectsBadArguments) {
  const auto sets = greedyTrap();
  EXPECT_THROW(solveSetCover(sets, 15), InvalidArgument);
  EXPECT_THROW(greedySetCover(sets, 13, 1), InvalidArgument);
  for (double c : {0.0, -0.5, 1.0000001, std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_THROW(solveSetCover(sets, 14, {.coverage = c}), InvalidArgument) << c;
  }
  for (double t : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_THROW(solveSetCover(sets, 14, {.time_limit_s = t}), InvalidArgument) << t;
  }
  try {
    solveSetCover(sets, 14, {.coverage = 2.0});
    ADD_FAILURE() << "no throw";
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("solveSetCover: expected coverage in (0, 1], got", 0), 0U)
        << e.what();
  }
}

TEST(SetCover, TinyTimeLimitOnAHardInstanceStillGivesAValidCover) {
  Rng rng(23);
  const std::size_t universe = 1500;
  const auto sets = randomSets(rng, 400, universe, 0.01);
  for (double coverage : {1.0, 0.9}) {
    SCOPED_TRACE("coverage " + std::to_string(coverage));
    SetCoverResult r;
    ASSERT_NO_THROW(
        r = solveSetCover(sets, universe, {.time_limit_s = 0.05, .coverage = coverage}));
    EXPECT_TRUE(r.status == SetCoverStatus::kTimeLimit || r.status == SetCoverStatus::kOptimal)
        << toString(r.status);
    EXPECT_EQ(r.required, requiredFor(coverage, r.coverable));
    EXPECT_GT(r.lower_bound, 0);
    expectValid(sets, universe, r);
  }
}

TEST(SetCover, SameInputGivesTheSameResult) {
  Rng rng(5);
  const std::size_t universe = 200;
  const auto sets = randomSets(rng, 60, universe, 0.06);
  for (double coverage : {1.0, 0.85}) {
    const SetCoverResult a = solveSetCover(sets, universe, {.coverage = coverage});
    const SetCoverResult b = solveSetCover(sets, universe, {.coverage = coverage});
    EXPECT_EQ(a.status, SetCoverStatus::kOptimal);
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.chosen, b.chosen);
    EXPECT_EQ(a.lower_bound, b.lower_bound);
    EXPECT_EQ(a.covered, b.covered);
    EXPECT_EQ(a.greedy_count, b.greedy_count);
    expectValid(sets, universe, a);
  }
}

TEST(SetCover, PrintsNothing) {
  Rng rng(9);
  const auto sets = randomSets(rng, 40, 120, 0.08);
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  (void)solveSetCover(sets, 120);
  (void)solveSetCover(sets, 120, {.coverage = 0.7});
  const std::string out = testing::internal::GetCapturedStdout();
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(out, "");
  EXPECT_EQ(err, "");
}

TEST(SetCover, StatusNames) {
  EXPECT_STREQ(toString(SetCoverStatus::kOptimal), "optimal");
  EXPECT_STREQ(toString(SetCoverStatus::kTimeLimit), "time limit");
  EXPECT_STREQ(toString(SetCoverStatus::kEmpty), "empty");
}

}  // namespace
}  // namespace placecover::placement
