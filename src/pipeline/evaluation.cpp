#include "placecover/pipeline/evaluation.hpp"

#include <cmath>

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

std::vector<std::pair<std::string, double RunMetrics::*>> fieldsOf(
    const std::vector<RunMetrics>& runs) {
  auto fields = metricFields();
  const bool bound = !runs.empty() && std::all_of(runs.begin(), runs.end(),
                                                  [](const auto& r) { return r.has_bound; });
  if (bound) fields.insert(fields.end(), boundFields().begin(), boundFields().end());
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

}  // namespace placecover::pipeline
