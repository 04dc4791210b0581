#include "placecover/pipeline/problem.hpp"

#include "placecover/core/error.hpp"
#include "placecover/core/rng.hpp"
#include "placecover/geometry/surface_sampling.hpp"
#include "placecover/pipeline/registry.hpp"
#include "placecover/placement/candidates.hpp"
#include "placecover/placement/verified_planner.hpp"

namespace placecover::pipeline {

namespace {
constexpr std::uint64_t kTargetStream = 0x7a46;
}  // namespace

placement::CombinedSettings combinedSettings(const PlannerConfig& c) {
  placement::CombinedSettings cs;
  cs.task = c.task;
  cs.relation.lambda = c.algorithm.lambda;
  cs.relation.use_orientation = c.algorithm.relation == "map_oriented";
  cs.seed = c.seed;
  cs.max_placements = c.algorithm.max_placements;
  cs.coverage_target = c.algorithm.coverage_target;
  return cs;
}

placement::VerifiedPlanSettings verifiedSettings(const AlgorithmConfig& al) {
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

collision::PaddingSettings paddingOf(const coverage::TaskSettings& task) {
  collision::PaddingSettings pad;
  pad.links = task.clearance;
  pad.tool = task.tool_clearance;
  pad.tool_links = task.clearance_exempt_links;
  return pad;
}

bool sameWorldTask(const coverage::TaskSettings& a, const coverage::TaskSettings& b) {
  return a.clearance == b.clearance && a.tool_clearance == b.tool_clearance &&
         a.clearance_exempt_links == b.clearance_exempt_links;
}

PreparedProblem prepareWorld(std::shared_ptr<const robot::RobotModel> robot,
                             std::vector<collision::EnvironmentMesh> environment,
                             const std::vector<Eigen::Isometry3d>& poses,
                             const coverage::TaskSettings& task) {
  if (!robot) throw InvalidArgument("prepareWorld: expected a robot, got none");
  PreparedProblem p;
  p.robot = std::move(robot);
  collision::CollisionSettings cs;
  cs.padding = paddingOf(task);
  p.collision = std::make_shared<const collision::CollisionModel>(p.robot, std::move(environment),
                                                                  std::move(cs));
  p.validator = std::make_shared<const constraints::StateValidator>(p.robot, p.collision);
  p.candidates_total = poses.size();
  p.G = placement::filterByTransport(*p.validator, poses);
  return p;
}

PreparedProblem prepare(const Problem& problem, const coverage::TaskSettings& task) {
  if (!problem.targets || problem.targets->size() == 0) {
    throw InvalidArgument("prepare: expected target points, got none");
  }
  if (!problem.map) throw InvalidArgument("prepare: expected a reachability map, got none");
  PreparedProblem p = prepareWorld(problem.robot, problem.environment, problem.poses, task);
  p.targets = problem.targets;
  p.map = problem.map;
  return p;
}

std::shared_ptr<const coverage::TargetPoints> sampleTargets(const geometry::TriangleMesh& surface,
                                                            int count, std::uint64_t seed) {
  if (count < 1) {
    throw InvalidArgument("sampleTargets: expected count >= 1, got " + std::to_string(count));
  }
  Rng rng(deriveSeed(seed, {kTargetStream}));
  const auto samples = geometry::sampleSurface(surface, static_cast<std::size_t>(count), rng);
  return std::make_shared<const coverage::TargetPoints>(samples.points, samples.normals);
}

std::shared_ptr<const reachability::ReachabilityMap> buildMap(
    const collision::CollisionModel& collision, const MapConfig& map,
    const reachability::BuildProgress& progress) {
  reachability::BuildSettings bs;
  bs.resolution = map.resolution;
  bs.samples = map.samples;
  bs.num_directions = map.directions;
  bs.seed = map.seed;
  return std::make_shared<const reachability::ReachabilityMap>(
      reachability::buildMap(collision, bs, progress));
}

placement::Solution plan(const PreparedProblem& p, const PlannerConfig& config,
                         const placement::CombinedProgress& progress) {
  validateConfig(config);
  return plan(p, config, makePlanners(config), progress);
}

placement::Solution plan(const PreparedProblem& p, const PlannerConfig& config,
                         const coverage::CoveragePlanners& planners,
                         const placement::CombinedProgress& progress) {
  validateConfig(config);
  if (!p.validator || !p.targets || !p.map) {
    throw InvalidArgument("plan: expected a prepared problem with targets and a map");
  }
  if (p.G.empty()) {
    throw InvalidArgument("plan: none of the " + std::to_string(p.candidates_total) +
                          " candidate poses is valid with the robot in its transport "
                          "configuration");
  }
  placement::CombinedProblem problem;
  problem.validator = p.validator;
  problem.targets = p.targets.get();
  problem.G = p.G;
  problem.map = p.map.get();
  const placement::CombinedSettings cs = combinedSettings(config);
  const AlgorithmConfig& al = config.algorithm;
  if (al.relation != "verified") {
    placement::Solution sol = placement::planCombined(
        problem, cs, planners, placement::GreedyPlacementSelector(), progress);
    sol.selection.relation = al.relation;
    return sol;
  }
  return placement::planVerified(problem, cs, verifiedSettings(al), planners, progress);
}

}  // namespace placecover::pipeline
