#include "placecover/pipeline/evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "placecover/core/error.hpp"
#include "placecover/pipeline/registry.hpp"

namespace placecover::pipeline {

RunMetrics runMetrics(const placement::Solution& sol, std::uint64_t seed, double coverage_target) {
  RunMetrics m;
  m.seed = seed;
  m.partial_solutions = static_cast<double>(sol.partials.size());
  m.guards = static_cast<double>(sol.guardCount());
  m.path_length_m = sol.pathLength();
  for (const auto& part : sol.partials) {
    m.coverage_after.push_back(sol.target_count == 0 ? 0.0
                                                     : static_cast<double>(part.covered_total) /
                                                           static_cast<double>(sol.target_count));
    m.elapsed_after.push_back(part.elapsed_s);
  }
  m.coverage = sol.coverage();
  m.covered_points = static_cast<double>(sol.covered.size());
  m.runtime_total_s = sol.total_s;
  m.runtime_reachability_s = sol.reachability_s;
  m.runtime_guard_sampling_s = sol.guard_sampling_s;
  m.runtime_trajectory_planning_s = sol.trajectory_planning_s;
  m.runtime_tsp_s = sol.tsp_s;
  m.runtime_verification_s = sol.selection.verification_s;
  m.pairs_checked = static_cast<double>(sol.selection.pairs_checked);
  for (const auto& part : sol.partials) {
    m.edges_planned += part.plan.edges_planned;
    m.edges_all_pairs += part.plan.edges_all_pairs;
  }
  if (sol.mission.planned) {
    m.has_mission = true;
    m.mission_setup_time_s = sol.mission.setup_time_s;
    m.mission_travel_time_s = sol.mission.base_travel_time_s;
    m.mission_arm_time_s = sol.mission.arm_time_s;
    m.mission_total_time_s = sol.mission.total_time_s;
    m.mission_legs_planned = static_cast<double>(sol.mission.pairs_planned);
  }
  m.placements_at_coverage = m.partial_solutions;
  for (std::size_t k = 0; k < m.coverage_after.size(); ++k) {
    if (m.coverage_after[k] >= coverage_target - 1e-12) {
      m.placements_at_coverage = static_cast<double>(k + 1);
      break;
    }
  }
  return m;
}

const std::vector<std::pair<std::string, double RunMetrics::*>>& metricFields() {
  static const std::vector<std::pair<std::string, double RunMetrics::*>> fields = {
      {"partial_solutions", &RunMetrics::partial_solutions},
      {"guards", &RunMetrics::guards},
      {"path_length_m", &RunMetrics::path_length_m},
      {"coverage", &RunMetrics::coverage},
      {"covered_points", &RunMetrics::covered_points},
      {"runtime_total_s", &RunMetrics::runtime_total_s},
      {"runtime_reachability_s", &RunMetrics::runtime_reachability_s},
      {"runtime_guard_sampling_s", &RunMetrics::runtime_guard_sampling_s},
      {"runtime_trajectory_planning_s", &RunMetrics::runtime_trajectory_planning_s},
      {"runtime_tsp_s", &RunMetrics::runtime_tsp_s},
      {"runtime_verification_s", &RunMetrics::runtime_verification_s},
      {"placements_at_coverage", &RunMetrics::placements_at_coverage},
      {"edges_planned", &RunMetrics::edges_planned},
      {"edges_all_pairs", &RunMetrics::edges_all_pairs},
      {"pairs_checked", &RunMetrics::pairs_checked}};
  return fields;
}

const std::vector<std::pair<std::string, double RunMetrics::*>>& boundFields() {
  static const std::vector<std::pair<std::string, double RunMetrics::*>> fields = {
      {"bound_placements", &RunMetrics::bound_placements},
      {"bound_lower", &RunMetrics::bound_lower},
      {"bound_at_coverage", &RunMetrics::bound_at_coverage},
      {"bound_gap", &RunMetrics::bound_gap},
      {"bound_coverable_points", &RunMetrics::bound_coverable_points}};
  return fields;
}

const std::vector<std::pair<std::string, double RunMetrics::*>>& missionFields() {
  static const std::vector<std::pair<std::string, double RunMetrics::*>> fields = {
      {"mission_setup_time_s", &RunMetrics::mission_setup_time_s},
      {"mission_travel_time_s", &RunMetrics::mission_travel_time_s},
      {"mission_arm_time_s", &RunMetrics::mission_arm_time_s},
      {"mission_total_time_s", &RunMetrics::mission_total_time_s},
      {"mission_legs_planned", &RunMetrics::mission_legs_planned}};
  return fields;
}

std::vector<std::pair<std::string, double RunMetrics::*>> fieldsOf(
    const std::vector<RunMetrics>& runs) {
  auto fields = metricFields();
  const bool bound = !runs.empty() && std::all_of(runs.begin(), runs.end(),
                                                  [](const auto& r) { return r.has_bound; });
  if (bound) fields.insert(fields.end(), boundFields().begin(), boundFields().end());
  const bool mission = !runs.empty() && std::all_of(runs.begin(), runs.end(),
                                                    [](const auto& r) { return r.has_mission; });
  if (mission) fields.insert(fields.end(), missionFields().begin(), missionFields().end());
  return fields;
}

MeanStd meanStd(const std::vector<double>& v) {
  MeanStd r;
  if (v.empty()) return r;
  for (double x : v) r.mean += x;
  r.mean /= static_cast<double>(v.size());
  if (v.size() > 1) {
    double ss = 0;
    for (double x : v) ss += (x - r.mean) * (x - r.mean);
    r.std = std::sqrt(ss / static_cast<double>(v.size() - 1));
  }
  return r;
}

void addBound(RunMetrics& m, const BoundResult& b) {
  m.has_bound = true;
  m.bound_placements = static_cast<double>(b.full.cover.chosen.size());
  m.bound_lower = b.full.cover.lower_bound;
  m.bound_at_coverage = m.bound_placements;
  if (b.partial) {
    m.bound_at_coverage = b.partial->feasible ? static_cast<double>(b.partial->cover.chosen.size())
                                              : std::numeric_limits<double>::quiet_NaN();
  }
  m.bound_gap = m.partial_solutions - m.bound_lower;
  m.bound_coverable_points = static_cast<double>(b.coverable_points);
}

Evaluation summarize(std::vector<RunMetrics> runs, double coverage_target, bool interrupted) {
  Evaluation e;
  e.runs = std::move(runs);
  e.interrupted = interrupted;
  e.coverage_target = coverage_target;
  for (const auto& [name, field] : fieldsOf(e.runs)) {
    std::vector<double> v;
    v.reserve(e.runs.size());
    for (const auto& r : e.runs) v.push_back(r.*field);
    e.metrics.emplace_back(name, meanStd(v));
  }
  std::size_t kmax = 0;
  for (const auto& r : e.runs) kmax = std::max(kmax, r.coverage_after.size());
  for (std::size_t k = 0; k < kmax; ++k) {
    std::vector<double> v;
    for (const auto& r : e.runs) {
      v.push_back(r.coverage_after.empty()
                      ? 0.0
                      : r.coverage_after[std::min(k, r.coverage_after.size() - 1)]);
    }
    const MeanStd ms = meanStd(v);
    e.fig7.k.push_back(static_cast<int>(k + 1));
    e.fig7.mean.push_back(ms.mean);
    e.fig7.std.push_back(ms.std);
  }
  for (const auto& r : e.runs) {
    for (std::size_t k = 0; k < r.coverage_after.size(); ++k) {
      e.fig8.emplace_back(r.elapsed_after[k], r.coverage_after[k]);
    }
  }
  return e;
}

Evaluation evaluate(const PreparedProblem& prepared, const Problem& problem,
                    const PlannerConfig& config, const EvaluateSettings& settings,
                    const EvaluateCallbacks& callbacks) {
  if (settings.runs < 1) {
    throw InvalidArgument("evaluate: expected runs >= 1, got " + std::to_string(settings.runs));
  }
  if (!(settings.coverage_target > 0.0 && settings.coverage_target <= 1.0)) {
    throw InvalidArgument("evaluate: expected a coverage target in (0, 1], got " +
                          std::to_string(settings.coverage_target));
  }
  validateConfig(config);
  const coverage::CoveragePlanners planners = makePlanners(config);
  const auto stopped = [&] { return callbacks.should_stop && callbacks.should_stop(); };
  placement::CombinedProgress progress;
  progress.should_stop = callbacks.should_stop;
  std::vector<RunMetrics> runs;
  for (int i = 0; i < settings.runs; ++i) {
    PlannerConfig c = config;
    c.seed = settings.first_seed + static_cast<std::uint64_t>(i);
    const PreparedProblem p = reseed(prepared, problem, c);
    placement::Solution sol = plan(p, c, planners, progress);
    if (stopped()) sol.interrupted = true;
    if (sol.interrupted) {  // an unfinished run is no sample of the statistics
      if (callbacks.on_run) callbacks.on_run({i, p, c, sol, nullptr});
      break;
    }
    runs.push_back(runMetrics(sol, c.seed, settings.coverage_target));
    if (settings.bound) {
      BoundSettings bs;
      bs.coverage = settings.coverage_target;
      addBound(runs.back(), computeBound(p, c, bs));
    }
    if (callbacks.on_run) callbacks.on_run({i, p, c, sol, &runs.back()});
  }
  return summarize(std::move(runs), settings.coverage_target, stopped());
}

}  // namespace placecover::pipeline
