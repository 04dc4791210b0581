// The verified relation, the lazy greedy selector and redundancy pruning (mode best).
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstdlib>

#include "../support/temp_dir.hpp"
#include "placecover/core/error.hpp"
#include "placecover/io/scenario_run.hpp"
#include "placecover/pipeline/registry.hpp"
#include "placecover/placement/lazy_greedy.hpp"
#include "placecover/placement/set_cover.hpp"
#include "placecover/placement/verified_planner.hpp"

namespace placecover::placement {
namespace {

// A table with the humanoid standing on a grid on both long sides (more poses than the bundled
// small scenario, so that the greedy order is not trivial).
const char* kTableRing = R"(
name: table_ring
robot: ROBOT
environment:
  - {name: table, box: {size: [0.8, 0.6, 0.8]}, xyz: [0, 0, 0.4]}
targets:
  - {name: top, rectangle: {size: [0.7, 0.5]}, xyz: [0, 0, 0.801]}
placements:
  grid:
    - {min: [-0.6, -0.9], max: [0.6, -0.7], spacing: 0.2, yaw_count: 4, yaw_offset: 1.5707963}
    - {min: [-0.6, 0.7], max: [0.6, 0.9], spacing: 0.2, yaw_count: 4, yaw_offset: 1.5707963}
task: {coverage_radius: 0.1, normal_tolerance: 0.6, standoff: 0.05}
algorithm: {target_points: 80, n_guards: 6, f_max: 6, edge_time_limit: 10.0}
reachability: {resolution: 0.08, samples: 100000, directions: 32}
)";

class Verified : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto dir = std::filesystem::temp_directory_path() / "placecover-test-cache";
    ::setenv("PLACECOVER_CACHE_DIR", dir.c_str(), 0);
    std::string text = kTableRing;
    const std::string robot = std::string(PLACECOVER_SOURCE_DIR) + "/robots/humanoid/robot.yaml";
    text.replace(text.find("ROBOT"), 5, robot);
    static testing::TempDir tmp;
    prepared_ = new io::PreparedScenario(
        io::prepareScenario(io::loadScenario(tmp.write("s.yaml", text)), 3));
  }
  static void TearDownTestSuite() {
    delete prepared_;
    prepared_ = nullptr;
  }
  static VerifiedRelation relation(VerifySettings vs = {}) {
    const auto& p = *prepared_;
    return {p.validator, *p.targets, p.G, *p.map, p.scenario.config.task, vs, p.seed};
  }
  // rel.solution(g, t) is a valid configuration whose tool focus covers T's point t.
  static void expectWitness(const VerifiedRelation& rel, const coverage::TargetPoints& T,
                            std::size_t g, int t) {
    const auto& p = *prepared_;
    constraints::ValidatorData vd(*p.validator);
    robot::RobotData rd(p.validator->robot());
    const Eigen::VectorXd* q = rel.solution(g, t);
    ASSERT_NE(q, nullptr);
    ASSERT_TRUE(p.validator->isValid(vd, *q, p.G[g]));
    robot::toolForwardKinematics(p.validator->robot(), rd, *q);
    const Eigen::Vector3d focus =
        coverage::toolFocus(p.validator->robot(), rd, p.G[g], p.scenario.config.task.standoff);
    EXPECT_LT((focus - T.p_W[static_cast<std::size_t>(t)]).norm(),
              p.scenario.config.task.coverage_radius);
  }
  static io::PreparedScenario* prepared_;
};
io::PreparedScenario* Verified::prepared_ = nullptr;

// The failed-neighbour shortcut (one attempt far from every witness) may lose a direct pair.
TEST_F(Verified, BoundHoldsEveryPairTheIkCanCoverAndTheRelationAlmostEveryDirectPair) {
  const auto& p = *prepared_;
  VerifiedRelation rel = relation();
  ASSERT_GT(p.G.size(), 20U);
  std::size_t direct = 0;
  std::size_t missed = 0;
  for (std::size_t g = 0; g < rel.size(); ++g) {
    const Bitset& coverable = rel.verify(g);
    for (std::size_t t = 0; t < p.targets->size(); ++t) {
      // Brute force over every pair, also those the bound rules out.
      if (!rel.checkPair(g, static_cast<int>(t), nullptr)) continue;
      ++direct;
      EXPECT_TRUE(rel.bound(g).test(t)) << "pose " << g << " point " << t;
      if (!coverable.test(t)) ++missed;
    }
  }
  EXPECT_GT(direct, 100U);
  EXPECT_LE(100 * missed, direct) << missed << " of " << direct << " direct pairs missed";
}

TEST_F(Verified, BoundSetsEqualTheReachTestOverEveryPair) {
  const auto& p = *prepared_;
  const VerifiedRelation rel = relation();
  const ReachBound reach(*p.map, VerifySettings{}.reach_dilation,
                         p.scenario.config.task.normal_tolerance);
  const ReachBound position(*p.map, VerifySettings{}.reach_dilation);
  const double standoff = p.scenario.config.task.standoff;
  std::size_t n = 0;
  std::size_t n_position = 0;
  for (std::size_t g = 0; g < rel.size(); ++g) {
    Bitset brute(p.targets->size());
    const Eigen::Isometry3d X_BW = p.G[g].inverse();
    for (std::size_t t = 0; t < p.targets->size(); ++t) {
      const Eigen::Vector3d p_B = X_BW * (p.targets->p_W[t] + standoff * p.targets->n_W[t]);
      const Eigen::Vector3d d_B = X_BW.linear() * -p.targets->n_W[t];
      EXPECT_EQ(position.mayReach(p_B), reach.mayReach(p_B));
      if (position.mayReach(p_B, d_B)) ++n_position;
      if (reach.mayReach(p_B, d_B)) {
        brute.set(t);
        EXPECT_TRUE(position.mayReach(p_B));
        EXPECT_LE(p_B.norm(), reach.radius());
      }
    }
    EXPECT_EQ(rel.bound(g), brute) << "pose " << g;
    n += brute.count();
  }
  EXPECT_GT(n, 0U);
  EXPECT_GE(n_position, n);
  EXPECT_FALSE(reach.mayReach(Eigen::Vector3d(reach.radius() + 0.01, 0, 0)));
}

TEST_F(Verified, EveryCoverablePointHasAValidConfigurationWithinTheRadius) {
  const auto& p = *prepared_;
  VerifiedRelation rel = relation();
  std::size_t n = 0;
  for (std::size_t g = 0; g < rel.size(); ++g) {
    for (int t : rel.verify(g).ids()) {
      expectWitness(rel, *p.targets, g, t);
      ++n;
    }
    EXPECT_EQ(rel.solution(g, -1), nullptr);
  }
  EXPECT_EQ(n, rel.stats().pairs_coverable);
}

// Every other point faces into the table (normal flipped): its own IK target lies inside the
// table top, so no valid configuration of its own exists, but a configuration found for a
// neighbouring point covers it when its focus is within the coverage radius.
TEST_F(Verified, PointsWithoutAnIkSolutionOfTheirOwnAreCoveredByWitnesses) {
  const auto& p = *prepared_;
  std::vector<Eigen::Vector3d> n = p.targets->n_W;
  for (std::size_t t = 1; t < n.size(); t += 2) n[t] = -n[t];
  const coverage::TargetPoints T(p.targets->p_W, n);
  VerifySettings vs;
  vs.oriented_bound = false;  // the oriented bound rules the flipped points out
  VerifiedRelation rel(p.validator, T, p.G, *p.map, p.scenario.config.task, vs, p.seed);
  rel.verifyEverything();
  std::size_t witnessed = 0;
  for (std::size_t g = 0; g < rel.size(); ++g) {
    for (int t : rel.coverable(g).ids()) {
      if (t % 2 == 0) continue;
      ASSERT_FALSE(rel.checkPair(g, t, nullptr)) << "pose " << g << " point " << t;
      expectWitness(rel, T, g, t);
      ++witnessed;
    }
  }
  EXPECT_GT(witnessed, 20U);
}

// The exhaustive effort is an upper reference of the default one: the pairs the default effort
// finds (library seeds, the slack attempt towards the base, witnesses) the exhaustive one finds
// too (restarts at the point, the slack ring, witnesses), up to a few that only the default's
// seeds reach (12 of 1 006 here: at most 2 % asserted; docs/results.md).
TEST_F(Verified, ExhaustiveEffortFindsAlmostEveryDefaultPair) {
  VerifiedRelation def = relation();
  def.verifyEverything();
  VerifySettings vs;
  vs.effort = VerifyEffort::kExhaustive;
  VerifiedRelation ex = relation(vs);
  ex.verifyEverything();
  std::size_t n_def = 0;
  std::size_t n_ex = 0;
  std::size_t extra = 0;  // default pairs the exhaustive effort lacks
  for (std::size_t g = 0; g < def.size(); ++g) {
    n_def += def.coverable(g).count();
    n_ex += ex.coverable(g).count();
    extra += def.coverable(g).countAndNot(ex.coverable(g));
    EXPECT_EQ(ex.checked(g), ex.bound(g));
  }
  EXPECT_GT(n_def, 0U);
  EXPECT_LE(50 * extra, n_def) << extra << " of " << n_def << " default pairs";
  EXPECT_GE(n_ex, n_def);
  EXPECT_GE(ex.stats().pairs_checked, def.stats().pairs_checked);
  EXPECT_EQ(ex.stats().pairs_checked, ex.stats().bound_pairs);
  VerifySettings position;  // the reference checks every pair of the position-only bound
  position.oriented_bound = false;
  EXPECT_EQ(ex.stats().bound_pairs, relation(position).stats().bound_pairs);
  EXPECT_GE(ex.stats().bound_pairs, def.stats().bound_pairs);
}

TEST_F(Verified, LazyGreedyPicksTheEagerGreedySequenceAndVerifiesFewerPoses) {
  const auto& p = *prepared_;
  VerifiedRelation eager = relation();
  eager.verifyEverything();
  std::vector<Bitset> sets;
  Bitset coverable(p.targets->size());
  for (std::size_t g = 0; g < eager.size(); ++g) {
    sets.push_back(eager.coverable(g));
    coverable.unite(eager.coverable(g));
  }
  const std::vector<int> expected = greedySetCover(sets, p.targets->size(), coverable.count());
  VerifiedRelation lazy_rel = relation();
  Bitset all(p.targets->size());
  all.setAll();
  const std::vector<int> picks = lazyGreedyCover(lazy_rel, all);
  EXPECT_EQ(picks, expected);
  EXPECT_GE(picks.size(), 2U);
  EXPECT_LT(lazy_rel.stats().poses_touched, eager.stats().poses_touched);
  EXPECT_LT(lazy_rel.stats().pairs_checked, eager.stats().pairs_checked);
}

TEST_F(Verified, RelationDoesNotDependOnTheThreadCountOrTheCallOrder) {
  Bitset a_all;
  Bitset b_all;
  std::vector<Bitset> a;
  std::vector<Bitset> b;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    VerifiedRelation rel = relation();
    for (std::size_t g = 0; g < rel.size(); ++g) a.push_back(rel.verify(g));
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
    VerifiedRelation rel = relation();
    b.resize(rel.size());
    for (std::size_t g = rel.size(); g-- > 0;) b[g] = rel.verify(g);
  }
  EXPECT_EQ(a, b);
}

// The quick reject leaves out attempts that hardly ever succeed: it checks the same pairs, keeps
// almost every coverable one, and stays independent of the thread count.
TEST_F(Verified, QuickRejectKeepsAlmostEveryPairAndTheThreadIndependence) {
  VerifySettings quick;
  quick.quick_reject = true;
  std::size_t full_pairs = 0;
  std::size_t quick_pairs = 0;
  std::size_t kept = 0;
  std::vector<Bitset> one;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    VerifiedRelation full = relation();
    VerifiedRelation fast = relation(quick);
    full.verifyEverything();
    fast.verifyEverything();
    EXPECT_EQ(fast.stats().pairs_checked, full.stats().pairs_checked);
    for (std::size_t g = 0; g < full.size(); ++g) {
      full_pairs += full.coverable(g).count();
      quick_pairs += fast.coverable(g).count();
      Bitset both = full.coverable(g);
      both.intersect(fast.coverable(g));
      kept += both.count();
      one.push_back(fast.coverable(g));
    }
  }
  ASSERT_GT(full_pairs, 0U);
  EXPECT_GE(static_cast<double>(kept), 0.98 * static_cast<double>(full_pairs));
  EXPECT_GE(static_cast<double>(quick_pairs), 0.98 * static_cast<double>(full_pairs));
  tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
  VerifiedRelation fast = relation(quick);
  for (std::size_t g = fast.size(); g-- > 0;) EXPECT_EQ(fast.verify(g), one[g]);
}

// The slack disc (algorithm.verify_slack_disc) adds pairs at the reach border and keeps almost
// every other one; each of its pairs has a valid configuration whose focus covers the point, and
// it does not depend on the thread count.
TEST_F(Verified, SlackDiscAddsPairsWithValidWitnessesAndKeepsTheOthers) {
  VerifySettings point;
  point.quick_reject = true;
  VerifySettings disc = point;
  disc.slack_disc = true;
  std::size_t point_pairs = 0;
  std::size_t disc_pairs = 0;
  std::size_t kept = 0;
  std::vector<Bitset> one;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    VerifiedRelation a = relation(point);
    VerifiedRelation b = relation(disc);
    a.verifyEverything();
    b.verifyEverything();
    for (std::size_t g = 0; g < a.size(); ++g) {
      point_pairs += a.coverable(g).count();
      disc_pairs += b.coverable(g).count();
      kept += a.coverable(g).countAnd(b.coverable(g));
      one.push_back(b.coverable(g));
      for (int t : b.coverable(g).ids()) {
        if (!a.coverable(g).test(static_cast<std::size_t>(t)))
          expectWitness(b, *prepared_->targets, g, t);
      }
    }
  }
  ASSERT_GT(point_pairs, 0U);
  EXPECT_GT(disc_pairs, point_pairs);
  EXPECT_GE(static_cast<double>(kept), 0.98 * static_cast<double>(point_pairs));
  tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
  VerifiedRelation b = relation(disc);
  for (std::size_t g = b.size(); g-- > 0;) EXPECT_EQ(b.verify(g), one[g]);
}

TEST_F(Verified, IlpNeedsNoMorePlacementsThanTheGreedyAndPlansCoverEverything) {
  const auto& p = *prepared_;
  CombinedProblem problem{p.validator, p.targets.get(), p.G, p.map.get()};
  const auto cs = pipeline::combinedSettings(p.config);
  const auto planners = pipeline::makePlanners(p.config);
  VerifiedPlanSettings vs;
  vs.improve = ImproveKind::kNone;
  const Solution greedy = planVerified(problem, cs, vs, planners);
  vs.improve = ImproveKind::kIlp;
  const Solution ilp = planVerified(problem, cs, vs, planners);
  vs.selector = SelectorKind::kIlp;
  const Solution full = planVerified(problem, cs, vs, planners);
  EXPECT_LE(ilp.selection.ilp_placements, ilp.selection.greedy_placements);
  EXPECT_LE(full.selection.ilp_lower_bound, full.selection.ilp_placements);
  EXPECT_LE(full.selection.ilp_placements, ilp.selection.ilp_placements);
  EXPECT_LE(ilp.partials.size(), greedy.partials.size());
  // Planning loses nothing here: every coverable point gets covered in every variant.
  VerifiedRelation rel = relation();
  rel.verifyEverything();
  Bitset coverable(p.targets->size());
  for (std::size_t g = 0; g < rel.size(); ++g) coverable.unite(rel.coverable(g));
  for (const Solution* s : {&greedy, &ilp, &full}) {
    EXPECT_EQ(s->covered.size(), coverable.count());
  }
}

TEST_F(Verified, SameSeedSameSolutionAtOneAndTwoThreadsInBothModes) {
  for (const std::string mode : {"paper", "best"}) {
    io::PreparedScenario p = *prepared_;
    pipeline::applyMode(p.scenario.config, mode, p.scenario.given);
    p.config = p.scenario.config;
    p.config.seed = p.seed;
    auto run = [&](int threads) {
      tbb::global_control c(tbb::global_control::max_allowed_parallelism, threads);
      const Solution s = pipeline::plan(p, p.config);
      std::vector<std::vector<int>> out;
      for (const auto& part : s.partials) {
        out.push_back(part.plan.covered);
        out.back().push_back(part.pose_index);
        out.back().push_back(static_cast<int>(part.plan.trajectory.size()));
      }
      return out;
    };
    EXPECT_EQ(run(1), run(2)) << mode;
  }
}

// Three placements side by side; the middle one's points lie within the radius of the outer ones'
// guards, so it is dropped and its points move to them.
TEST(PruneRedundant, DropsCoveredPartialSolutionsAndKeepsEveryPoint) {
  std::vector<Eigen::Vector3d> p;
  std::vector<Eigen::Vector3d> n;
  for (int i = 0; i < 5; ++i) {
    p.emplace_back(0.1 * i, 0, 0);
    n.emplace_back(0, 0, 1);
  }
  const coverage::TargetPoints T(p, n);
  auto part = [](std::vector<Eigen::Vector3d> guards, std::vector<std::vector<int>> covered) {
    PartialSolution s;
    for (std::size_t k = 0; k < guards.size(); ++k) {
      coverage::Guard g;
      g.p_W = guards[k];
      g.covered = covered[k];
      s.plan.guards.push_back(g);
      s.plan.covered.insert(s.plan.covered.end(), covered[k].begin(), covered[k].end());
    }
    std::sort(s.plan.covered.begin(), s.plan.covered.end());
    return s;
  };
  Solution sol;
  sol.target_count = 5;
  sol.partials.push_back(part({{0.05, 0, 0}}, {{0, 1}}));
  sol.partials.push_back(part({{0.2, 0, 0}}, {{2}}));
  sol.partials.push_back(part({{0.35, 0, 0}}, {{3, 4}}));
  const double radius = 0.16;
  EXPECT_EQ(pruneRedundantPartials(sol, T, radius), 1);
  ASSERT_EQ(sol.partials.size(), 2U);
  std::vector<int> all;
  for (const auto& s : sol.partials) {
    for (const auto& g : s.plan.guards) {
      for (int t : g.covered) {
        EXPECT_LT((T.p_W[static_cast<std::size_t>(t)] - g.p_W).norm(), radius);
        all.push_back(t);
      }
    }
  }
  std::sort(all.begin(), all.end());
  EXPECT_EQ(all, (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(sol.partials.back().covered_total, 5U);
  // Nothing else is redundant now.
  EXPECT_EQ(pruneRedundantPartials(sol, T, radius), 0);
}

TEST(ScenarioStrategy, ClearanceDefaultsToOneCentimetreInModeBestOnly) {
  testing::TempDir dir;
  const std::string robot = std::string(PLACECOVER_SOURCE_DIR) + "/robots/humanoid/robot.yaml";
  const std::string base = "robot: " + robot +
                           "\nplacements: {poses: [[0, -0.75, 0]]}\n"
                           "targets: [{rectangle: {size: [1, 1]}}]\n";
  io::Scenario best = io::loadScenario(dir.write("a.yaml", base));
  EXPECT_EQ(best.config.task.clearance, io::kBestModeClearance);
  pipeline::applyMode(best.config, "paper", best.given);
  EXPECT_EQ(best.config.task.clearance, 0.0);
  pipeline::applyMode(best.config, "best", best.given);
  EXPECT_EQ(best.config.task.clearance, io::kBestModeClearance);
  EXPECT_EQ(io::loadScenario(dir.write("b.yaml", base + "algorithm: {mode: paper}\n"))
                .config.task.clearance,
            0.0);
  io::Scenario given = io::loadScenario(dir.write("c.yaml", base + "task: {clearance: 0.002}\n"));
  EXPECT_EQ(given.config.task.clearance, 0.002);
  pipeline::applyMode(given.config, "paper", given.given);
  EXPECT_EQ(given.config.task.clearance, 0.002);
}

TEST(ScenarioStrategy, UnknownOrContradictoryNamesAreOneLineErrors) {
  testing::TempDir dir;
  const std::string robot = std::string(PLACECOVER_SOURCE_DIR) + "/robots/humanoid/robot.yaml";
  const std::string base = "robot: " + robot +
                           "\nplacements: {poses: [[0, -0.75, 0]]}\n"
                           "targets: [{rectangle: {size: [1, 1]}}]\n";
  auto err = [&](const std::string& name, const std::string& algorithm) {
    const auto f = dir.write(name, base + "algorithm: " + algorithm + "\n");
    try {
      const io::Scenario s = io::loadScenario(f);
      return "(no error) " + s.config.algorithm.mode + " " + s.config.algorithm.selector + " " +
             s.config.algorithm.relation + " " + s.config.algorithm.improve;
    } catch (const Error& e) {
      return std::string(e.what()).substr(f.string().size());
    }
  };
  EXPECT_EQ(err("a.yaml", "{mode: fast}"),
            ": key 'algorithm.mode': unknown name 'fast' (expected paper | best)");
  EXPECT_EQ(err("b.yaml", "{selector: best}"),
            ": key 'algorithm.selector': unknown name 'best' (expected greedy | lazy | ilp)");
  EXPECT_EQ(err("c.yaml", "{relation: exact}"),
            ": key 'algorithm.relation': unknown name 'exact' (expected map | map_oriented | "
            "verified)");
  EXPECT_EQ(err("d.yaml", "{selector: lazy, relation: map}"),
            ": key 'algorithm.selector': lazy needs relation verified, got map");
  EXPECT_EQ(err("e.yaml", "{mode: paper, selector: ilp}"),
            ": key 'algorithm.mode': paper uses selector greedy with relation map or map_oriented");
  EXPECT_EQ(err("f.yaml", "{mode: paper}"), "(no error) paper greedy map none");
  EXPECT_EQ(err("g.yaml", "{mode: paper, orientation_aware: true}"),
            "(no error) paper greedy map_oriented none");
  EXPECT_EQ(err("h.yaml", "{target_points: 10}"), "(no error) best lazy verified ilp");
  EXPECT_EQ(err("i.yaml", "{improve: always}"),
            ": key 'algorithm.improve': unknown name 'always' (expected none | ilp)");
}

}  // namespace
}  // namespace placecover::placement
