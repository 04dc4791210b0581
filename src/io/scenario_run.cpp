#include "placecover/io/scenario_run.hpp"

#include "placecover/core/error.hpp"
#include "placecover/core/timer.hpp"
#include "placecover/coverage/birrt_edge_solver.hpp"
#include "placecover/coverage/guard_graph.hpp"
#include "placecover/geometry/surface_sampling.hpp"
#include "placecover/reachability/map_cache.hpp"
#include "placecover/reachability/map_file.hpp"

namespace placecover::io {

namespace {
constexpr std::uint64_t kTargetStream = 0x7a46;

std::shared_ptr<const coverage::TargetPoints> sampleTargets(const Scenario& s, std::uint64_t seed) {
  geometry::TriangleMesh all;
  for (const auto& t : s.targets) all.append(t.mesh);
  Rng rng(deriveSeed(seed, {kTargetStream}));
  const auto samples =
      geometry::sampleSurface(all, static_cast<std::size_t>(s.algorithm.target_points), rng);
  return std::make_shared<const coverage::TargetPoints>(samples.points, samples.normals);
}
}  // namespace

PreparedScenario prepareScenario(Scenario scenario, std::uint64_t seed,
                                 const StatusCallback& status) {
  Stopwatch total;
  PreparedScenario p;
  p.seed = seed;
  p.scenario = std::move(scenario);
  const Scenario& s = p.scenario;
  p.collision = std::make_shared<const collision::CollisionModel>(s.robot, s.environment);
  constraints::ValidatorSettings vs;
  p.validator = std::make_shared<const constraints::StateValidator>(s.robot, p.collision, vs);

  std::vector<Eigen::Isometry3d> poses = s.explicit_poses;
  const auto grid = placement::gridPoses(s.regions);
  poses.insert(poses.end(), grid.begin(), grid.end());
  p.candidates_total = poses.size();
  p.G = placement::filterByTransport(*p.validator, poses);
  if (p.G.empty()) {
    throw ParseError(s.file.string(), "none of the " + std::to_string(poses.size()) +
                                          " placements is valid with the robot in its transport "
                                          "configuration (collision or instability)");
  }
  p.targets = sampleTargets(s, seed);

  Stopwatch map_time;
  if (!s.reachability.path.empty()) {
    if (status) status("loading reachability map " + s.reachability.path.string());
    auto map = std::make_shared<const reachability::ReachabilityMap>(
        reachability::loadMap(s.reachability.path));
    if (map->metadata().robot_hash != s.robot->hash()) {
      throw ParseError(s.reachability.path.string(),
                       "reachability map was built for robot '" + map->metadata().robot_name +
                           "' with other kinematics or geometry than '" + s.robot->name() + "'");
    }
    p.map = std::move(map);
    p.map_file = s.reachability.path.string();
    p.map_from_cache = true;
  } else {
    reachability::BuildSettings bs;
    bs.resolution = s.reachability.resolution;
    bs.samples = s.reachability.samples;
    bs.num_directions = s.reachability.directions;
    bs.seed = s.reachability.seed;
    const auto file = reachability::cacheFile(*p.collision, bs);
    if (status) status("reachability map: " + file.string());
    auto cached = reachability::loadOrBuildMap(*p.collision, bs);
    p.map = cached.map;
    p.map_from_cache = cached.from_cache;
    p.map_file = cached.file.string();
  }
  p.map_seconds = map_time.seconds();
  p.prepare_seconds = total.seconds();
  return p;
}

PreparedScenario reseedScenario(const PreparedScenario& prepared, std::uint64_t seed) {
  PreparedScenario p = prepared;
  p.seed = seed;
  p.targets = sampleTargets(p.scenario, seed);
  return p;
}

coverage::CoveragePlanners paperPlanners(const Scenario& s) {
  coverage::CoveragePlanners planners;
  coverage::RandomGuardSettings gs;
  gs.n_guards = s.algorithm.n_guards;
  gs.f_max = s.algorithm.f_max;
  planners.guards = std::make_shared<const coverage::RandomGuardSampler>(gs);
  coverage::BiRrtEdgeSettings es;
  es.time_limit = s.algorithm.edge_time_limit;
  es.simplification_steps = s.algorithm.simplification_steps;
  es.max_samples = s.algorithm.edge_max_samples;
  es.revalidation_step = s.algorithm.edge_check_step;
  es.shortcut_tool_cost = s.algorithm.shortcut_cost == "tool";
  planners.edges = std::make_shared<const coverage::BiRrtEdgeSolver>(es);
  if (s.algorithm.tour == "exact_2opt") {
    planners.tour = std::make_shared<const coverage::ExactLocalTourSolver>();
  } else {
    planners.tour = std::make_shared<const coverage::MstTourSolver>();
  }
  if (s.algorithm.edges == "birrt_lazy") {
    planners.strategy = std::make_shared<const coverage::LazyEdgeStrategy>();
  } else {
    planners.strategy = std::make_shared<const coverage::EagerEdgeStrategy>();
  }
  planners.prune_guards = s.algorithm.prune_guards;
  return planners;
}

placement::CombinedSettings combinedSettings(const Scenario& s, std::uint64_t seed) {
  placement::CombinedSettings cs;
  cs.task = s.task;
  cs.relation.lambda = s.algorithm.lambda;
  cs.relation.use_orientation = s.algorithm.relation == "map_oriented";
  cs.seed = seed;
  cs.max_placements = s.algorithm.max_placements;
  return cs;
}

placement::Solution runPlanner(const PreparedScenario& p,
                               const coverage::CoveragePlanners& planners,
                               const placement::CombinedProgress& progress) {
  placement::CombinedProblem problem;
  problem.validator = p.validator;
  problem.targets = p.targets.get();
  problem.G = p.G;
  problem.map = p.map.get();
  const AlgorithmSettings& al = p.scenario.algorithm;
  const placement::CombinedSettings cs = combinedSettings(p.scenario, p.seed);
  if (al.relation != "verified") {
    placement::Solution sol = placement::planCombined(
        problem, cs, planners, placement::GreedyPlacementSelector(), progress);
    sol.selection.relation = al.relation;
    return sol;
  }
  return placement::planVerified(problem, cs, verifiedSettings(p.scenario), planners, progress);
}

placement::VerifiedPlanSettings verifiedSettings(const Scenario& s) {
  const AlgorithmSettings& al = s.algorithm;
  placement::VerifiedPlanSettings vs;
  vs.selector = al.selector == "ilp"      ? placement::SelectorKind::kIlp
                : al.selector == "greedy" ? placement::SelectorKind::kGreedy
                                          : placement::SelectorKind::kLazy;
  vs.improve = al.improve == "ilp" ? placement::ImproveKind::kIlp : placement::ImproveKind::kNone;
  vs.verify.reach_dilation = al.reach_dilation;
  vs.verify.ik.max_attempts = al.verify_ik_attempts;
  vs.prune_redundant = al.prune_redundant;
  vs.ilp_time_limit_s = al.ilp_time_limit;
  return vs;
}

void applyMode(Scenario& s, const std::string& mode) {
  AlgorithmSettings& al = s.algorithm;
  if (mode != "paper" && mode != "best") {
    throw InvalidArgument("--mode: expected paper or best, got '" + mode + "'");
  }
  al.mode = mode;
  const bool paper = mode == "paper";
  al.selector = paper ? "greedy" : "lazy";
  al.relation = paper ? (al.orientation_aware ? "map_oriented" : "map") : "verified";
  al.prune_redundant = !paper;
  al.improve = paper ? "none" : "ilp";
  al.edges = paper ? "birrt_eager" : "birrt_lazy";
  al.tour = paper ? "mst" : "exact_2opt";
  al.shortcut_cost = paper ? "joint" : "tool";
  al.prune_guards = !paper;
}

}  // namespace placecover::io
