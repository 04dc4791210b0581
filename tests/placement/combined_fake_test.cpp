// planCombined (Algorithm 1) with fake coverage strategies and a scripted reachability map.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <memory>
#include <sstream>

#include "../coverage/fake_planners.hpp"
#include "placecover/placement/combined_planner.hpp"

namespace placecover::placement {
namespace {

using testing::FakePlanners;

// Point i sits at (i + 0.5, 0.5, 0.5), pose k at (0, -k, 0): in the base frame of pose k point i
// falls into voxel (i, k, 0) of a 1 m map, so the map's codes are the relation R itself.
struct MembershipScene {
  MembershipScene(int n_points, const std::vector<std::vector<int>>& reach)
      : validator(testing::planarValidator()) {
    std::vector<Eigen::Vector3d> p;
    std::vector<Eigen::Vector3d> n;
    for (int i = 0; i < n_points; ++i) {
      p.emplace_back(i + 0.5, 0.5, 0.5);
      n.emplace_back(0.0, 0.0, 1.0);
    }
    targets = std::make_unique<coverage::TargetPoints>(p, n);
    reachability::GridSpec grid;
    grid.resolution = 1.0;
    grid.dims = Eigen::Vector3i(n_points, static_cast<int>(reach.size()), 1);
    std::vector<std::uint8_t> codes(grid.numVoxels(), 0);
    for (std::size_t k = 0; k < reach.size(); ++k) {
      Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
      X_WB.translation() = Eigen::Vector3d(0.0, -static_cast<double>(k), 0.0);
      G.push_back(X_WB);
      for (int i : reach[k]) codes[k * static_cast<std::size_t>(n_points) + i] = 255;
    }
    const auto filled = static_cast<std::size_t>(std::count(codes.begin(), codes.end(), 255));
    map = std::make_unique<reachability::ReachabilityMap>(reachability::MapMetadata{}, grid,
                                                          reachability::DirectionSet(1), codes,
                                                          std::vector<std::uint8_t>(filled, 255));
  }
  CombinedProblem problem() const { return {validator, targets.get(), G, map.get()}; }
  static CombinedSettings settings() {
    CombinedSettings s;
    s.task.standoff = 0.0;
    s.relation.use_orientation = false;
    s.seed = 7;
    return s;
  }
  std::shared_ptr<const constraints::StateValidator> validator;
  std::unique_ptr<coverage::TargetPoints> targets;
  std::vector<Eigen::Isometry3d> G;
  std::unique_ptr<reachability::ReachabilityMap> map;
};

std::vector<int> range(int lo, int hi) {
  std::vector<int> v;
  for (int i = lo; i < hi; ++i) v.push_back(i);
  return v;
}

// Scripts every pose to cover every one of its requested points (one guard per point).
void coverEverything(const FakePlanners& f, std::size_t poses, int points) {
  for (std::size_t k = 0; k < poses; ++k) f.guards->scriptPerPoint(k, range(0, points));
}

using Request = std::pair<std::uint64_t, std::vector<int>>;
std::vector<Request> requests(const FakePlanners& f) {
  std::vector<Request> out;
  for (const auto& c : f.guards->calls()) out.emplace_back(c.stream, c.targets);
  return out;
}

std::vector<int> poses(const Solution& sol) {
  std::vector<int> out;
  for (const auto& p : sol.partials) out.push_back(p.pose_index);
  return out;
}

// The greedy rule, recording R (pose -> remaining ids) at every choice.
class RecordingSelector : public PlacementSelector {
 public:
  std::size_t select(const ReachabilityRelation& R) const override {
    std::vector<std::pair<int, std::vector<int>>> snap;
    for (std::size_t i = 0; i < R.sets.size(); ++i) snap.emplace_back(R.pose[i], R.sets[i].ids());
    seen.push_back(std::move(snap));
    return GreedyPlacementSelector().select(R);
  }
  mutable std::vector<std::vector<std::pair<int, std::vector<int>>>> seen;
};

TEST(PlanCombinedFake, PicksTheMostReachablePoseAndRemovesItsPointsFromTheOthers) {
  const MembershipScene scene(10, {{0, 1, 2}, range(0, 6), {5, 6, 7, 8}});
  FakePlanners f;
  coverEverything(f, 3, 10);
  const Solution sol = planCombined(scene.problem(), MembershipScene::settings(), f.planners());
  EXPECT_EQ(sol.initial_counts, (std::vector<int>{3, 6, 4}));
  EXPECT_EQ(requests(f), (std::vector<Request>{{1, range(0, 6)}, {2, {6, 7, 8}}}));
  EXPECT_EQ(poses(sol), (std::vector<int>{1, 2}));
  ASSERT_EQ(sol.partials.size(), 2U);
  EXPECT_EQ(sol.partials[0].reachable_points, 6);
  EXPECT_EQ(sol.partials[1].reachable_points, 3);
  EXPECT_EQ(sol.partials[0].covered_total, 6U);
  EXPECT_EQ(sol.partials[1].covered_total, 9U);
  EXPECT_EQ(sol.covered, range(0, 9));  // point 9 is reachable from no pose
  EXPECT_DOUBLE_EQ(sol.coverage(), 0.9);
  EXPECT_EQ(sol.poses_considered, 2U);
  EXPECT_EQ(sol.guardCount(), 9U);
  EXPECT_NEAR(sol.pathLength(),
              sol.partials[0].plan.path_length_m + sol.partials[1].plan.path_length_m, 1e-12);
}

TEST(PlanCombinedFake, TiesGoToTheLowestPoseIndex) {
  const MembershipScene scene(7, {{3, 4, 5}, {6}, {0, 1, 2}});
  FakePlanners f;
  coverEverything(f, 3, 7);
  const Solution sol = planCombined(scene.problem(), MembershipScene::settings(), f.planners());
  EXPECT_EQ(poses(sol), (std::vector<int>{0, 2, 1}));
  EXPECT_EQ(sol.covered, range(0, 7));
}

TEST(PlanCombinedFake, OnlyActuallyCoveredPointsAreRemovedFromTheOtherPoses) {
  const MembershipScene scene(7, {{0, 1, 4}, range(0, 6), {4, 5, 6}});
  FakePlanners f;
  coverEverything(f, 3, 7);
  f.guards->scriptPerPoint(1, {0, 1, 2, 3});  // pose 1 reaches 0..5 but covers only 0..3
  RecordingSelector selector;
  const Solution sol =
      planCombined(scene.problem(), MembershipScene::settings(), f.planners(), selector);
  using Snapshot = std::vector<std::pair<int, std::vector<int>>>;
  ASSERT_EQ(selector.seen.size(), 2U);
  EXPECT_EQ(selector.seen[0], (Snapshot{{0, {0, 1, 4}}, {1, range(0, 6)}, {2, {4, 5, 6}}}));
  EXPECT_EQ(selector.seen[1], (Snapshot{{0, {4}}, {2, {4, 5, 6}}}));
  // Pose 0's last point is covered by pose 2, so pose 0 is never planned.
  EXPECT_EQ(requests(f), (std::vector<Request>{{1, range(0, 6)}, {2, {4, 5, 6}}}));
  EXPECT_EQ(sol.covered, range(0, 7));
}

TEST(PlanCombinedFake, APlacementThatCoversNothingIsSkippedAndTheLoopEnds) {
  const MembershipScene scene(9, {{0, 1, 2}, range(0, 7), {6, 7, 8}});
  {
    FakePlanners f;
    coverEverything(f, 3, 9);
    f.guards->script(1, {});  // no guard at the best pose
    int reported = 0;
    const Solution sol =
        planCombined(scene.problem(), MembershipScene::settings(), f.planners(),
                     GreedyPlacementSelector(), [&reported](const Solution&) { ++reported; });
    EXPECT_EQ(requests(f),
              (std::vector<Request>{{1, range(0, 7)}, {0, {0, 1, 2}}, {2, {6, 7, 8}}}));
    EXPECT_EQ(poses(sol), (std::vector<int>{0, 2}));
    EXPECT_EQ(sol.covered, (std::vector<int>{0, 1, 2, 6, 7, 8}));
    EXPECT_EQ(sol.partials.back().covered_total, 6U);
    EXPECT_EQ(sol.poses_considered, 3U);
    EXPECT_EQ(sol.poses_planned, 3U);
    EXPECT_EQ(reported, 2);
  }
  {
    // Guards found everywhere, but no edge can be planned at pose 1.
    FakePlanners f;
    coverEverything(f, 3, 9);
    f.edges->blockStream(1);
    const Solution sol = planCombined(scene.problem(), MembershipScene::settings(), f.planners());
    EXPECT_EQ(poses(sol), (std::vector<int>{0, 2}));
    EXPECT_EQ(sol.guards_found, 7U + 3U + 3U);
    EXPECT_EQ(sol.covered, (std::vector<int>{0, 1, 2, 6, 7, 8}));
  }
  {
    // Nothing can be planned anywhere: every pose is tried once, then the loop ends.
    FakePlanners f;
    const Solution sol = planCombined(scene.problem(), MembershipScene::settings(), f.planners());
    EXPECT_TRUE(sol.partials.empty());
    EXPECT_TRUE(sol.covered.empty());
    EXPECT_EQ(sol.poses_planned, 3U);
    EXPECT_EQ(f.guards->calls().size(), 3U);
  }
}

TEST(PlanCombinedFake, MaxPlacementsCountsRecordedPartialSolutionsOnly) {
  const MembershipScene scene(9, {{0, 1, 2}, range(0, 7), {6, 7, 8}});
  FakePlanners f;
  coverEverything(f, 3, 9);
  f.guards->script(1, {});
  CombinedSettings s = MembershipScene::settings();
  s.max_placements = 1;
  const Solution sol = planCombined(scene.problem(), s, f.planners());
  EXPECT_EQ(poses(sol), (std::vector<int>{0}));
  EXPECT_EQ(f.guards->calls().size(), 2U);
}

TEST(PlanCombinedFake, StopsOnceTheCoverageTargetIsReached) {
  const MembershipScene scene(10, {range(0, 5), range(5, 8), {8, 9}});
  for (const auto& [target, planned] : std::vector<std::pair<double, std::size_t>>{
           {0.5, 1}, {0.6, 2}, {0.8, 2}, {0.81, 3}, {1.0, 3}}) {
    FakePlanners f;
    coverEverything(f, 3, 10);
    CombinedSettings s = MembershipScene::settings();
    s.coverage_target = target;
    const Solution sol = planCombined(scene.problem(), s, f.planners());
    EXPECT_EQ(sol.partials.size(), planned) << "coverage_target " << target;
    EXPECT_EQ(f.guards->calls().size(), planned) << "coverage_target " << target;
  }
}

TEST(PlanCombinedFake, ProgressIsReportedOncePerPartialSolutionWithTheSolutionSoFar) {
  const MembershipScene scene(12, {range(0, 4), range(4, 9), {9, 10}, {11}});
  FakePlanners f;
  coverEverything(f, 4, 12);
  f.guards->script(2, {});
  std::vector<std::pair<std::size_t, std::size_t>> seen;  // (partials, covered)
  const Solution sol = planCombined(scene.problem(), MembershipScene::settings(), f.planners(),
                                    GreedyPlacementSelector(), [&seen](const Solution& s) {
                                      seen.emplace_back(s.partials.size(), s.covered.size());
                                      EXPECT_EQ(s.covered.size(), s.partials.back().covered_total);
                                    });
  EXPECT_EQ(poses(sol), (std::vector<int>{1, 0, 3}));
  EXPECT_EQ(seen, (std::vector<std::pair<std::size_t, std::size_t>>{{1, 5}, {2, 9}, {3, 10}}));
}

std::string fingerprint(const Solution& sol) {
  std::ostringstream out;
  out.precision(17);
  for (const auto& p : sol.partials) {
    out << p.pose_index << ":";
    for (const auto& g : p.plan.guards) out << testing::labelOf(g.q) << ",";
    out << "|" << p.plan.path_length_m << "|" << p.plan.trajectory.size() << "|";
    for (int t : p.plan.covered) out << t << ",";
    out << ";";
  }
  return out.str();
}

TEST(PlanCombinedFake, SameSeedSameSolutionAtOneAndTwoThreads) {
  const MembershipScene scene(14, {range(0, 6), range(4, 10), range(8, 14), {1, 5, 9, 13}});
  auto run = [&](int threads) {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism,
                          static_cast<std::size_t>(threads));
    FakePlanners f({}, /*jitter=*/true);
    coverEverything(f, 4, 14);
    const Solution sol = planCombined(scene.problem(), MembershipScene::settings(), f.planners());
    return std::make_pair(fingerprint(sol), f.edges->calls());
  };
  const auto one = run(1);
  const auto two = run(2);
  EXPECT_EQ(one.first, two.first);
  EXPECT_EQ(one.second, two.second);
  EXPECT_FALSE(one.second.empty());
}

}  // namespace
}  // namespace placecover::placement
