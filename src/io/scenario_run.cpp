#include "placecover/io/scenario_run.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "placecover/core/error.hpp"
#include "placecover/core/timer.hpp"
#include "placecover/pipeline/registry.hpp"
#include "placecover/reachability/map_build.hpp"
#include "placecover/reachability/map_cache.hpp"
#include "placecover/reachability/map_file.hpp"

namespace placecover::io {

namespace {
std::shared_ptr<const coverage::TargetPoints> sampleTargets(const Scenario& s, std::uint64_t seed) {
  geometry::TriangleMesh all;
  for (const auto& t : s.targets) all.append(t.mesh);
  return pipeline::sampleTargets(all, s.config.algorithm.target_points, seed);
}

std::string fmtNum(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// A user-given map (reachability.path) must have been built for this robot, with its
// allowed-collision pairs, and with every reachability setting the scenario states explicitly.
void checkGivenMap(const Scenario& s, const collision::CollisionModel& collision,
                   const reachability::ReachabilityMap& map) {
  const std::string file = s.map_path.string();
  const reachability::MapMetadata& meta = map.metadata();
  if (meta.robot_hash != s.robot->hash()) {
    throw ParseError(file, "reachability map was built for robot '" + meta.robot_name +
                               "' with other kinematics or geometry than '" + s.robot->name() +
                               "'");
  }
  const pipeline::MapConfig& r = s.config.map;
  const auto differs = [&](const std::string& key, const std::string& built,
                           const std::string& wanted) {
    throw ParseError(file, "reachability map was built with " + key + " " + built + ", but " +
                               s.file.string() + " sets reachability." + key + ": " + wanted +
                               " (rebuild the map or drop the key)");
  };
  const double res = map.grid().resolution;
  if (s.isGiven("reachability.resolution") &&
      std::abs(res - r.resolution) > 1e-9 * std::max(1.0, r.resolution)) {
    differs("resolution", fmtNum(res), fmtNum(r.resolution));
  }
  if (s.isGiven("reachability.directions") && map.directions().size() != r.directions) {
    differs("directions", std::to_string(map.directions().size()), std::to_string(r.directions));
  }
  if (s.isGiven("reachability.samples") && meta.samples != r.samples) {
    differs("samples", std::to_string(meta.samples), std::to_string(r.samples));
  }
  if (s.isGiven("reachability.seed") && meta.seed != r.seed) {
    differs("seed", std::to_string(meta.seed), std::to_string(r.seed));
  }
  reachability::BuildSettings bs;
  bs.resolution = res;
  bs.num_directions = map.directions().size();
  bs.manipulability = meta.manipulability;
  if (reachability::mapHash(collision, bs) != meta.map_hash) {
    throw ParseError(file, "reachability map was built for robot '" + s.robot->name() +
                               "' with other allowed self-collision pairs (robot config 'acm') "
                               "or by another map version: rebuild it");
  }
}

}  // namespace

PreparedScenario prepareScenario(Scenario scenario, std::uint64_t seed,
                                 const StatusCallback& status) {
  Stopwatch total;
  PreparedScenario p;
  p.seed = seed;
  p.scenario = std::move(scenario);
  const Scenario& s = p.scenario;
  std::vector<Eigen::Isometry3d> poses = s.explicit_poses;
  const auto grid = placement::gridPoses(s.regions);
  poses.insert(poses.end(), grid.begin(), grid.end());
  static_cast<pipeline::PreparedProblem&>(p) =
      pipeline::prepareWorld(s.robot, s.environment, poses, s.config.task);
  if (p.G.empty()) {
    throw ParseError(s.file.string(), "none of the " + std::to_string(poses.size()) +
                                          " placements is valid with the robot in its transport "
                                          "configuration (collision or instability)");
  }
  p.targets = sampleTargets(s, seed);

  Stopwatch map_time;
  if (!s.map_path.empty()) {
    if (status) status("loading reachability map " + s.map_path.string());
    auto map =
        std::make_shared<const reachability::ReachabilityMap>(reachability::loadMap(s.map_path));
    checkGivenMap(s, *p.collision, *map);
    p.map = std::move(map);
    p.map_file = s.map_path.string();
    p.map_from_cache = true;
  } else {
    reachability::BuildSettings bs;
    bs.resolution = s.config.map.resolution;
    bs.samples = s.config.map.samples;
    bs.num_directions = s.config.map.directions;
    bs.seed = s.config.map.seed;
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
  return pipeline::makePlanners(s.config);
}

placement::CombinedSettings combinedSettings(const Scenario& s, std::uint64_t seed) {
  pipeline::PlannerConfig c = s.config;
  c.seed = seed;
  return pipeline::combinedSettings(c);
}

placement::Solution runPlanner(const PreparedScenario& p,
                               const coverage::CoveragePlanners& planners,
                               const placement::CombinedProgress& progress) {
  pipeline::PlannerConfig c = p.scenario.config;
  c.seed = p.seed;
  return pipeline::plan(p, c, planners, progress);
}

placement::VerifiedPlanSettings verifiedSettings(const Scenario& s) {
  return pipeline::verifiedSettings(s.config.algorithm);
}

namespace {
// "; targets 'hood', 'roof' are solid (...)": a likely cause of invalid guards.
std::string solidTargetsHint(const Scenario& s) {
  std::string names;
  for (const auto& t : s.targets) {
    if (t.obstacle) names += (names.empty() ? "'" : ", '") + t.name + "'";
  }
  if (names.empty()) return "";
  return "; the targets " + names +
         " are obstacles: a tool reaching into them collides (task.standoff, or obstacle: false)";
}
}  // namespace

std::string noCoverageReason(const PreparedScenario& p, const placement::Solution& sol) {
  if (!sol.covered.empty()) return "";
  const Scenario& s = p.scenario;
  const placement::SelectionReport& sel = sol.selection;
  const std::string poses = std::to_string(p.G.size()) + " valid candidate poses";
  const std::string far =
      "likely cause: the placements are too far from the targets (placements) or the map is too "
      "sparse or coarse (reachability.samples, reachability.resolution)";
  const std::string invalid =
      "likely cause: the tool cannot face the surface within task.normal_tolerance at "
      "task.standoff, or every such configuration collides or is unstable" +
      solidTargetsHint(s);
  if (sol.poses_planned == 0 && sel.verified && sel.bound_pairs == 0) {
    return "phase 'reachability relation': no target point lies in the map's reach bound "
           "(position and tool direction) of any of the " +
           poses + "; " + far + ", or " + invalid.substr(std::string("likely cause: ").size());
  }
  if (sol.poses_planned == 0 && sel.verified) {
    return "phase 'verification': the map's reach bound allows " + std::to_string(sel.bound_pairs) +
           " pose x point pairs, but IK + the state validator " +
           "found no valid configuration covering any of the " + std::to_string(sel.pairs_checked) +
           " checked; " + invalid;
  }
  if (sol.poses_planned == 0) {
    return "phase 'reachability relation': no target point is reachable from any of the " + poses +
           " according to the map relation (" + sel.relation + ", algorithm.lambda " +
           fmtNum(s.config.algorithm.lambda) + "); " + far + ", or lambda is too high";
  }
  const std::string planned =
      std::to_string(sol.poses_planned) + " placement" + (sol.poses_planned == 1 ? "" : "s");
  if (sol.guards_found == 0) {
    return "phase 'guard sampling': the " + sel.relation + " relation finds target points " +
           "reachable from " + planned + ", but IK + the state validator found no guard at any " +
           "of them; " + invalid +
           (sel.relation == "map" ? " (relation map is by position only: try "
                                    "algorithm.orientation_aware or mode best)"
                                  : "");
  }
  return "phase 'trajectory planning': " + std::to_string(sol.guards_found) + " guards found at " +
         planned + ", but no edge connected any of them to the transport configuration (" +
         std::to_string(sol.edges_solved) +
         " edges solved in all); likely cause: the transport configuration is boxed in by "
         "obstacles or the edge budget is too small (algorithm.edge_time_limit, "
         "algorithm.edge_max_samples)";
}

}  // namespace placecover::io
