#include "placecover/io/scenario_run.hpp"

#include "placecover/core/error.hpp"

namespace placecover::io {

pipeline::PlannerConfig plannerConfig(const Scenario& s) {
  pipeline::PlannerConfig c;
  c.seed = s.seed;
  c.task = s.task;
  c.algorithm = s.algorithm;
  c.map = {s.reachability.resolution, s.reachability.samples, s.reachability.directions,
           s.reachability.seed};
  return c;
}

pipeline::Problem problemOf(const Scenario& s) {
  pipeline::Problem pr;
  pr.robot = s.robot;
  pr.environment = s.environment;
  for (const auto& t : s.targets) pr.target_surface.append(t.mesh);
  pr.poses = s.explicit_poses;
  pr.regions = s.regions;
  pr.map_file = s.reachability.path;
  const ReachabilitySource& r = s.reachability;
  if (r.resolution_given) pr.given_keys.insert("reachability.resolution");
  if (r.samples_given) pr.given_keys.insert("reachability.samples");
  if (r.directions_given) pr.given_keys.insert("reachability.directions");
  if (r.seed_given) pr.given_keys.insert("reachability.seed");
  if (s.clearance_given) pr.given_keys.insert("task.clearance");
  pr.source = s.file.string();
  return pr;
}

std::vector<std::string> solidTargets(const Scenario& s) {
  std::vector<std::string> names;
  for (const auto& t : s.targets) {
    if (t.obstacle) names.push_back(t.name);
  }
  return names;
}

PreparedScenario prepareScenario(Scenario scenario, std::uint64_t seed,
                                 const StatusCallback& status, const PreparedScenario* previous) {
  PreparedScenario p;
  p.problem = problemOf(scenario);
  p.config = plannerConfig(scenario);
  p.config.seed = seed;
  p.scenario = std::move(scenario);
  pipeline::PrepareOptions options;
  options.status = status;
  options.previous = previous;
  static_cast<pipeline::PreparedProblem&>(p) = pipeline::prepare(p.problem, p.config, options);
  return p;
}

PreparedScenario reseedScenario(const PreparedScenario& prepared, std::uint64_t seed) {
  PreparedScenario p = prepared;
  p.config.seed = seed;
  static_cast<pipeline::PreparedProblem&>(p) = pipeline::reseed(prepared, p.problem, p.config);
  return p;
}

void overrideMode(Scenario& s, const std::string& mode) {
  if (mode != "paper" && mode != "best") {
    throw InvalidArgument("--mode: expected paper or best, got '" + mode + "'");
  }
  pipeline::PlannerConfig c = plannerConfig(s);
  pipeline::applyMode(c, mode, s.clearance_given);
  s.algorithm = c.algorithm;
  s.task = c.task;
}

}  // namespace placecover::io
