#include "placecover/pipeline/problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "placecover/core/error.hpp"
#include "placecover/core/format.hpp"
#include "placecover/core/hash.hpp"
#include "placecover/core/rng.hpp"
#include "placecover/core/timer.hpp"
#include "placecover/geometry/surface_sampling.hpp"
#include "placecover/motion/time_parameterization.hpp"
#include "placecover/pipeline/mission_search.hpp"
#include "placecover/pipeline/raster.hpp"
#include "placecover/pipeline/registry.hpp"
#include "placecover/pipeline/timing.hpp"
#include "placecover/placement/candidates.hpp"
#include "placecover/placement/verified_planner.hpp"
#include "placecover/reachability/map_cache.hpp"
#include "placecover/reachability/map_file.hpp"

namespace placecover::pipeline {

namespace {
constexpr std::uint64_t kTargetStream = 0x7a46;

// Cuts the problem's target surface into cells of an eighth of the footprint width (at most
// 200 000 cells), unless @p p already has the cells for that width.
void attachSurfaceCells(PreparedProblem& p, const Problem& problem, const PlannerConfig& config) {
  const double width = footprintWidth(*p.robot, config);
  if (problem.target_surface.empty()) {
    p.surface_cells.reset();
    p.target_surface.reset();
    p.footprint_width = width;
    return;
  }
  if (!p.target_surface) {
    p.target_surface = std::make_shared<const geometry::TriangleMesh>(problem.target_surface);
  }
  if (p.surface_cells && p.footprint_width == width) return;
  p.surface_cells = std::make_shared<const coverage::SurfaceCells>(
      coverage::surfaceCells(problem.target_surface, width / 8.0));
  p.footprint_width = width;
}

// The swept-coverage figures (issue 25): a footprint disc of the tool width stamped at every
// guard's focus (points mode) or swept along every process segment (raster mode: one pass per
// segment, its dense focus positions), per partial solution and in total (after the plan).
void sweptCoverageOf(placement::Solution& solution, const PreparedProblem& p, bool raster) {
  if (!p.surface_cells) return;
  Stopwatch watch;
  coverage::FootprintSettings fs;
  fs.width = p.footprint_width;
  fs.max_normal_offset = 0.5 * p.footprint_width;
  // Every guard (segment) is a pass of its own, so the total's hits are the partials' hits
  // added up.
  std::vector<std::uint16_t> hits(p.surface_cells->size(), 0);
  for (auto& part : solution.partials) {
    std::vector<coverage::FootprintPass> stamps;
    if (raster) {
      for (const auto& seg : part.raster.segments) stamps.push_back(seg.focus);
    } else {
      for (const auto& g : part.plan.guards) stamps.push_back({g.p_W});
    }
    part.swept = coverage::sweptCoverage(*p.surface_cells, stamps, fs);
    for (std::size_t i = 0; i < hits.size(); ++i) {
      hits[i] = static_cast<std::uint16_t>(
          std::min<int>(std::numeric_limits<std::uint16_t>::max(), hits[i] + part.swept.hits[i]));
    }
    part.swept.hits.clear();
  }
  solution.swept = coverage::coverageOfHits(*p.surface_cells, std::move(hits));
  solution.swept_width_m = p.footprint_width;
  solution.swept_s = watch.seconds();
}
}  // namespace

placement::CombinedSettings combinedSettings(const PlannerConfig& c) {
  placement::CombinedSettings cs;
  cs.task = c.task;
  cs.relation.lambda = c.algorithm.lambda;
  cs.seed = c.seed;
  cs.max_placements = c.algorithm.max_placements;
  cs.coverage_target = c.algorithm.coverage_target;
  return cs;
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

const char* toString(MapOrigin origin) {
  switch (origin) {
    case MapOrigin::kGiven:
      return "given";
    case MapOrigin::kCached:
      return "cached";
    case MapOrigin::kBuilt:
      return "built";
  }
  return "?";
}

namespace {
void hashVec(Hasher& h, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) h.value(v[i]);
}

std::uint64_t environmentHash(const std::vector<collision::EnvironmentMesh>& environment) {
  Hasher h;
  for (const auto& e : environment) {
    for (const auto& v : e.mesh.vertices) hashVec(h, v);
    for (const auto& t : e.mesh.triangles) h.bytes(t.data(), sizeof(int) * 3);
  }
  for (const auto& e : environment) {
    if (e.clearance) h.value(*e.clearance);
  }
  return h.digest();
}

reachability::BuildSettings buildSettingsOf(const MapConfig& map, bool continuous_free = false) {
  reachability::BuildSettings bs;
  bs.manipulability.continuous_free = continuous_free;
  bs.resolution = map.resolution;
  bs.samples = map.samples;
  bs.num_directions = map.directions;
  bs.seed = map.seed;
  return bs;
}

[[noreturn]] void failMap(const std::string& file, const std::string& what) {
  if (file.empty()) throw InvalidArgument("map: " + what);
  throw ParseError(file, what);
}
}  // namespace

PreparedWorld prepareWorld(std::shared_ptr<const robot::RobotModel> robot,
                           std::vector<collision::EnvironmentMesh> environment,
                           const coverage::TaskSettings& task) {
  if (!robot) throw InvalidArgument("prepareWorld: expected a robot, got none");
  PreparedWorld w;
  w.robot = std::move(robot);
  try {
    // Before any work: a planning joint without a velocity or acceleration limit cannot be timed.
    w.timing_limits = motion::limitsOf(*w.robot);
  } catch (const InvalidArgument& e) {
    if (w.robot->source().empty()) throw;
    throw ParseError(w.robot->source(), e.what());
  }
  w.environment_hash = environmentHash(environment);
  w.task = task;
  collision::CollisionSettings cs;
  cs.padding = paddingOf(task);
  w.collision = std::make_shared<const collision::CollisionModel>(w.robot, std::move(environment),
                                                                  std::move(cs));
  w.validator = std::make_shared<const constraints::StateValidator>(w.robot, w.collision);
  return w;
}

void checkMap(const reachability::ReachabilityMap& map, const collision::CollisionModel& collision,
              const MapConfig& wanted, const GivenKeys& given_keys, const std::string& file,
              const std::string& source) {
  const reachability::MapMetadata& meta = map.metadata();
  const robot::RobotModel& robot = collision.robot();
  if (meta.robot_hash != robot.hash()) {
    failMap(file, "reachability map was built for robot '" + meta.robot_name +
                      "' with other kinematics or geometry than '" + robot.name() + "'");
  }
  const auto given = [&](const char* key) {
    return given_keys.count(std::string("reachability.") + key) > 0;
  };
  const auto differs = [&](const std::string& key, const std::string& built,
                           const std::string& value) {
    failMap(file, "reachability map was built with " + key + " " + built + ", but " +
                      (source.empty() ? std::string("the config") : source) +
                      " sets reachability." + key + ": " + value +
                      " (rebuild the map or drop the key)");
  };
  const double res = map.grid().resolution;
  if (given("resolution") &&
      std::abs(res - wanted.resolution) > 1e-9 * std::max(1.0, wanted.resolution)) {
    differs("resolution", formatNumber(res), formatNumber(wanted.resolution));
  }
  if (given("directions") && map.directions().size() != wanted.directions) {
    differs("directions", std::to_string(map.directions().size()),
            std::to_string(wanted.directions));
  }
  if (given("samples") && meta.samples != wanted.samples) {
    differs("samples", std::to_string(meta.samples), std::to_string(wanted.samples));
  }
  if (given("seed") && meta.seed != wanted.seed) {
    differs("seed", std::to_string(meta.seed), std::to_string(wanted.seed));
  }
  reachability::BuildSettings bs;
  bs.resolution = res;
  bs.num_directions = map.directions().size();
  bs.manipulability = meta.manipulability;
  if (reachability::mapHash(collision, bs) != meta.map_hash) {
    failMap(file, "reachability map was built for robot '" + robot.name() +
                      "' with other allowed self-collision pairs (robot config 'acm') or by "
                      "another map version: rebuild it");
  }
}

void attachMap(PreparedWorld& w, const Problem& problem, const MapConfig& map,
               const StatusCallback& status, bool continuous_free) {
  Stopwatch map_time;
  w.map_config = map;
  w.map_continuous_free = continuous_free;
  if (problem.map || !problem.map_file.empty()) {
    std::shared_ptr<const reachability::ReachabilityMap> given = problem.map;
    w.map_file = problem.map_file.string();
    if (!given) {
      if (status) status("loading reachability map " + w.map_file);
      given = std::make_shared<const reachability::ReachabilityMap>(
          reachability::loadMap(problem.map_file));
    }
    checkMap(*given, *w.collision, map, problem.given_keys, w.map_file, problem.source);
    w.map = std::move(given);
    w.map_origin = MapOrigin::kGiven;
  } else {
    const reachability::BuildSettings bs = buildSettingsOf(map, continuous_free);
    const auto file = reachability::cacheFile(*w.collision, bs);
    if (status) status("reachability map: " + file.string());
    auto cached = reachability::loadOrBuildMap(*w.collision, bs);
    w.map = cached.map;
    w.map_origin = cached.from_cache ? MapOrigin::kCached : MapOrigin::kBuilt;
    w.map_file = cached.file.string();
  }
  w.map_seconds = map_time.seconds();
}

PreparedQuery prepareQuery(const PreparedWorld& world, const std::vector<Eigen::Isometry3d>& poses,
                           std::shared_ptr<const coverage::TargetPoints> targets,
                           std::uint64_t seed, const std::string& source) {
  if (!world.validator) throw InvalidArgument("prepareQuery: expected a prepared world");
  PreparedQuery q;
  q.candidates_total = poses.size();
  q.G = placement::filterByTransport(*world.validator, poses);
  if (q.G.empty()) {
    const std::string what =
        " is valid with the robot in its transport configuration "
        "(collision or instability)";
    const std::string n = std::to_string(poses.size());
    if (source.empty())
      throw InvalidArgument("prepare: none of the " + n + " candidate poses" + what);
    throw ParseError(source, "none of the " + n + " placements" + what);
  }
  q.targets = std::move(targets);
  q.seed = seed;
  return q;
}

std::vector<Eigen::Isometry3d> candidatePoses(const Problem& problem) {
  std::vector<Eigen::Isometry3d> poses = problem.poses;
  const auto grid = placement::gridPoses(problem.regions);
  poses.insert(poses.end(), grid.begin(), grid.end());
  return poses;
}

std::shared_ptr<const coverage::TargetPoints> targetsOf(const Problem& problem,
                                                        const PlannerConfig& config) {
  if (problem.targets) {
    if (problem.targets->size() == 0) {
      throw InvalidArgument("prepare: expected target points, got none");
    }
    return problem.targets;
  }
  if (problem.target_surface.empty()) {
    throw InvalidArgument("prepare: expected target points or a target surface, got none");
  }
  return sampleTargets(problem.target_surface, config.algorithm.target_points, config.seed);
}

PreparedProblem prepare(const Problem& problem, const PlannerConfig& config,
                        const PrepareOptions& options) {
  Stopwatch total;
  const PreparedProblem* prev = options.previous;
  if (prev && prev->validator && prev->map && sameWorldTask(prev->task, config.task) &&
      (problem.map || !problem.map_file.empty() ||
       (prev->map_config.resolution == config.map.resolution &&
        prev->map_config.samples == config.map.samples &&
        prev->map_config.directions == config.map.directions &&
        prev->map_config.seed == config.map.seed &&
        prev->map_continuous_free == (config.algorithm.continuous_joints == "wrap")))) {
    PreparedProblem p = reseed(*prev, problem, config);
    p.map_seconds = 0.0;
    p.prepare_seconds = total.seconds();
    return p;
  }
  PreparedProblem p;
  static_cast<PreparedWorld&>(p) = prepareWorld(problem.robot, problem.environment, config.task);
  static_cast<PreparedQuery&>(p) =
      prepareQuery(p, candidatePoses(problem), nullptr, config.seed, problem.source);
  p.mission = problem.mission;
  p.targets = targetsOf(problem, config);
  attachSurfaceCells(p, problem, config);
  attachMap(p, problem, config.map, options.status, config.algorithm.continuous_joints == "wrap");
  p.prepare_seconds = total.seconds();
  return p;
}

PreparedProblem reseed(const PreparedProblem& prepared, const Problem& problem,
                       const PlannerConfig& config) {
  PreparedProblem p = prepared;
  p.seed = config.seed;
  p.mission = problem.mission;
  p.targets = targetsOf(problem, config);
  attachSurfaceCells(p, problem, config);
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

std::shared_ptr<const reachability::ReachabilityMap> buildMapOf(
    const collision::CollisionModel& collision, const MapConfig& map,
    const reachability::BuildProgress& progress) {
  return std::make_shared<const reachability::ReachabilityMap>(
      reachability::buildMap(collision, buildSettingsOf(map), progress));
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
  placement::Solution solution = makeRelation(config)->plan(problem, config, planners, progress);
  // After the plan, so the plan does not depend on it.
  TimingStepSettings timing;
  timing.blend_deviation = config.algorithm.blend_deviation;
  timing.check_step = config.algorithm.edge_check_step;
  timing.blend_guards = config.algorithm.guard_pass == "blend";
  timing.coverage_radius = config.task.coverage_radius;
  timing.standoff = config.task.standoff;
  timing.wrap_continuous = config.algorithm.continuous_joints == "wrap";
  timing.sample_dt = config.algorithm.sample_check;
  timing.repair = config.algorithm.sample_repair;
  timeSolution(solution, *p.validator, p.timing_limits, timing, p.targets.get());
  if (p.mission.objective == "time") {
    improveMissionTime(solution, p, config, planners, timing);
  } else {
    planMissionOf(solution, p, config);
  }
  if (config.process.kind == "raster") {
    Stopwatch watch;
    rasterSolution(solution, p, config, planners);
    solution.raster_s = watch.seconds();
  }
  sweptCoverageOf(solution, p, config.process.kind == "raster");
  return solution;
}

}  // namespace placecover::pipeline
