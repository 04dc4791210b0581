// planVerified with fake coverage strategies. The verified relation needs real IK, so the scene
// is the planar 2R arm (reach 0.5..1.5 m) on three poses along x, with a map box around the base
// as the reach bound; guards, edges and tours are fakes.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <memory>
#include <sstream>

#include "../coverage/fake_planners.hpp"
#include "placecover/placement/verified_planner.hpp"

namespace placecover::placement {
namespace {

using testing::FakePlanners;

// Points: 0-3 only pose 0 reaches, 4 and 5 (0.08 m apart) poses 0 and 1, 6 poses 1 and 2, 7 and 8
// only pose 2, 9 none.
struct PlanarScene {
  PlanarScene() : validator(testing::planarValidator()) {
    const std::vector<Eigen::Vector3d> p{
        {-1.0, 0.0, 0.0}, {-0.9, 0.4, 0.0}, {0.0, 1.0, 0.0}, {0.0, -1.0, 0.0}, {1.2, 0.0, 0.0},
        {1.2, 0.08, 0.0}, {3.6, 0.0, 0.0},  {5.8, 0.0, 0.0}, {4.8, 1.0, 0.0},  {10.0, 0.0, 0.0}};
    targets = std::make_unique<coverage::TargetPoints>(
        p, std::vector<Eigen::Vector3d>(p.size(), Eigen::Vector3d::UnitZ()));
    for (double x : {0.0, 2.4, 4.8}) {
      Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
      X_WB.translation().x() = x;
      G.push_back(X_WB);
    }
    reachability::GridSpec grid;  // [-2, 2] x [-2, 2] x [-0.25, 0.25] m, all reached
    grid.resolution = 0.25;
    grid.min_key = Eigen::Vector3i(-8, -8, -1);
    grid.dims = Eigen::Vector3i(16, 16, 2);
    map = std::make_unique<reachability::ReachabilityMap>(
        reachability::MapMetadata{}, grid, reachability::DirectionSet(1),
        std::vector<std::uint8_t>(grid.numVoxels(), 255),
        std::vector<std::uint8_t>(grid.numVoxels(), 255));
  }
  CombinedProblem problem() const { return {validator, targets.get(), G, map.get()}; }
  static CombinedSettings settings() {
    CombinedSettings s;
    s.task.coverage_radius = 0.1;
    s.task.normal_tolerance = 2.5;  // the in-plane tool may face the +z normal at 90 degrees
    s.task.standoff = 0.0;
    s.seed = 5;
    return s;
  }
  static VerifiedPlanSettings verified() {
    VerifiedPlanSettings v;
    v.selector = SelectorKind::kLazy;
    v.improve = ImproveKind::kNone;
    v.prune_redundant = false;
    return v;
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

void coverEverything(const FakePlanners& f) {
  for (std::size_t k = 0; k < 3; ++k) f.guards->scriptPerPoint(k, range(0, 10));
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

TEST(PlanVerifiedFake, SceneCoverableSetsAreTheArmsAnnulus) {
  const PlanarScene scene;
  VerifiedRelation rel(scene.validator, *scene.targets, scene.G, *scene.map,
                       PlanarScene::settings().task, VerifySettings{}, 5);
  EXPECT_EQ(rel.verify(0).ids(), range(0, 6));
  EXPECT_EQ(rel.verify(1).ids(), (std::vector<int>{4, 5, 6}));
  EXPECT_EQ(rel.verify(2).ids(), (std::vector<int>{6, 7, 8}));
}

TEST(PlanVerifiedFake, PlansTheGreedyCoverWithAVerifiedConfigurationForEveryTarget) {
  const PlanarScene scene;
  FakePlanners f;
  coverEverything(f);
  const Solution sol =
      planVerified(scene.problem(), PlanarScene::settings(), PlanarScene::verified(), f.planners());
  EXPECT_EQ(requests(f), (std::vector<Request>{{0, range(0, 6)}, {2, {6, 7, 8}}}));
  EXPECT_EQ(poses(sol), (std::vector<int>{0, 2}));
  EXPECT_EQ(sol.covered, range(0, 9));
  EXPECT_DOUBLE_EQ(sol.coverage(), 0.9);
  EXPECT_TRUE(sol.selection.verified);
  EXPECT_EQ(sol.selection.greedy_placements, 2);
  EXPECT_EQ(sol.poses_planned, 2U);
  // Guard sampling is offered the configuration that proved each requested point coverable.
  const auto& model = scene.validator->robot();
  robot::RobotData data(model);
  for (const auto& call : f.guards->calls()) {
    ASSERT_EQ(call.known.size(), call.targets.size());
    for (std::size_t k = 0; k < call.targets.size(); ++k) {
      ASSERT_EQ(call.known[k].size(), 2) << "pose " << call.stream << " point " << call.targets[k];
      robot::toolForwardKinematics(model, data, call.known[k]);
      const Eigen::Vector3d focus = coverage::toolFocus(model, data, scene.G[call.stream], 0.0);
      EXPECT_LT((focus - scene.targets->p_W[static_cast<std::size_t>(call.targets[k])]).norm(),
                0.1);
    }
  }
}

TEST(PlanVerifiedFake, APlacementWhosePlanningCoversNothingIsPatchedByTheOtherPoses) {
  const PlanarScene scene;
  FakePlanners f;
  coverEverything(f);
  f.guards->script(0, {});
  int reported = 0;
  const Solution sol =
      planVerified(scene.problem(), PlanarScene::settings(), PlanarScene::verified(), f.planners(),
                   [&reported](const Solution&) { ++reported; });
  EXPECT_EQ(requests(f), (std::vector<Request>{{0, range(0, 6)}, {2, {6, 7, 8}}, {1, {4, 5}}}));
  EXPECT_EQ(poses(sol), (std::vector<int>{2, 1}));
  EXPECT_EQ(sol.covered, (std::vector<int>{4, 5, 6, 7, 8}));
  EXPECT_EQ(sol.partials.back().covered_total, 5U);
  EXPECT_EQ(sol.poses_planned, 3U);
  EXPECT_EQ(reported, 2);
}

TEST(PlanVerifiedFake, MissedPointsArePickedUpElsewhereAndThenPrunedAsRedundant) {
  const PlanarScene scene;
  for (const bool prune : {false, true}) {
    FakePlanners f;
    coverEverything(f);
    f.guards->scriptPerPoint(0, range(0, 5));  // pose 0 misses point 5
    VerifiedPlanSettings v = PlanarScene::verified();
    v.prune_redundant = prune;
    const Solution sol = planVerified(scene.problem(), PlanarScene::settings(), v, f.planners());
    EXPECT_EQ(requests(f), (std::vector<Request>{{0, range(0, 6)}, {2, {6, 7, 8}}, {1, {5}}}));
    EXPECT_EQ(sol.covered, range(0, 9));
    if (!prune) {
      EXPECT_EQ(poses(sol), (std::vector<int>{0, 2, 1}));
      EXPECT_EQ(sol.selection.pruned_placements, 0);
      continue;
    }
    // Point 5 is 0.08 m from pose 0's guard at point 4: pose 1 is redundant and dropped, and
    // pose 0 takes point 5 over.
    EXPECT_EQ(poses(sol), (std::vector<int>{0, 2}));
    EXPECT_EQ(sol.selection.pruned_placements, 1);
    ASSERT_EQ(sol.partials.size(), 2U);
    EXPECT_EQ(sol.partials[0].plan.covered, range(0, 6));
    EXPECT_EQ(sol.partials[0].covered_total, 6U);
    EXPECT_EQ(sol.partials[1].covered_total, 9U);
  }
}

TEST(PlanVerifiedFake, StopsAtMaxPlacementsAndAtTheCoverageTarget) {
  const PlanarScene scene;
  for (const auto& [max_placements, target, planned] :
       std::vector<std::tuple<int, double, std::size_t>>{
           {1, 1.0, 1}, {0, 0.5, 1}, {0, 0.6, 1}, {0, 0.7, 2}, {0, 1.0, 2}}) {
    FakePlanners f;
    coverEverything(f);
    CombinedSettings s = PlanarScene::settings();
    s.max_placements = max_placements;
    s.coverage_target = target;
    const Solution sol = planVerified(scene.problem(), s, PlanarScene::verified(), f.planners());
    EXPECT_EQ(sol.partials.size(), planned) << max_placements << " " << target;
    EXPECT_EQ(f.guards->calls().size(), planned) << max_placements << " " << target;
  }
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

// A point 4 cm beyond the arm's 1.5 m reach: no configuration puts the tool on it, but one puts
// the focus within coverage_radius (0.1 m) of it, which is all a pair needs. The seed library's
// slack attempt (aimed 0.6 coverage_radius towards the base) finds it; random restarts at the
// point itself never converge.
TEST(PlanVerifiedFake, APointJustBeyondReachIsCoveredThroughTheCoverageRadiusSlack) {
  const PlanarScene scene;
  const std::vector<Eigen::Vector3d> p{{1.54, 0.0, 0.0}};
  const coverage::TargetPoints T(p, {Eigen::Vector3d::UnitZ()});
  const std::vector<Eigen::Isometry3d> G{Eigen::Isometry3d::Identity()};
  const auto task = PlanarScene::settings().task;
  VerifiedRelation slack(scene.validator, T, G, *scene.map, task, VerifySettings{}, 5);
  EXPECT_EQ(slack.verify(0).ids(), std::vector<int>{0});
  const Eigen::VectorXd* q = slack.solution(0, 0);
  ASSERT_NE(q, nullptr);
  robot::RobotData rd(scene.validator->robot());
  robot::toolForwardKinematics(scene.validator->robot(), rd, *q);
  const Eigen::Vector3d focus = coverage::toolFocus(scene.validator->robot(), rd, G[0], 0.0);
  EXPECT_LT((focus - p[0]).norm(), task.coverage_radius);
  EXPECT_GT((focus - p[0]).norm(), 0.03);  // the arm is 4 cm short of the point
  VerifySettings restarts;
  restarts.library_size = 0;
  VerifiedRelation direct(scene.validator, T, G, *scene.map, task, restarts, 5);
  EXPECT_TRUE(direct.verify(0).none());
}

TEST(PlanVerifiedFake, SameSeedSameSolutionAtOneAndTwoThreads) {
  const PlanarScene scene;
  auto run = [&](int threads) {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism,
                          static_cast<std::size_t>(threads));
    FakePlanners f({}, /*jitter=*/true);
    coverEverything(f);
    f.guards->scriptPerPoint(0, range(0, 5));
    VerifiedPlanSettings v = PlanarScene::verified();
    v.prune_redundant = true;
    const Solution sol = planVerified(scene.problem(), PlanarScene::settings(), v, f.planners());
    std::ostringstream known;  // the verified configurations handed to guard sampling
    known.precision(17);
    for (const auto& call : f.guards->calls()) {
      for (const auto& q : call.known) known << q.transpose() << ";";
    }
    return std::make_tuple(fingerprint(sol), f.edges->calls(), known.str());
  };
  const auto one = run(1);
  const auto two = run(2);
  EXPECT_EQ(std::get<0>(one), std::get<0>(two));
  EXPECT_EQ(std::get<1>(one), std::get<1>(two));
  EXPECT_EQ(std::get<2>(one), std::get<2>(two));
  EXPECT_FALSE(std::get<1>(one).empty());
}

}  // namespace
}  // namespace placecover::placement
