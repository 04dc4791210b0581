#include "placecover/io/evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "placecover/core/version.hpp"
#include "placecover/io/bound.hpp"
#include "placecover/io/solution_json.hpp"

namespace placecover::io {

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

std::string runsCsv(const std::vector<RunMetrics>& runs) {
  std::string out = "run,seed";
  const auto fields = fieldsOf(runs);
  for (const auto& [name, field] : fields) out += "," + name;
  out += "\n";
  char buf[64];
  for (std::size_t i = 0; i < runs.size(); ++i) {
    out += std::to_string(i) + "," + std::to_string(runs[i].seed);
    for (const auto& [name, field] : fields) {
      std::snprintf(buf, sizeof(buf), ",%.6g", runs[i].*field);
      out += buf;
    }
    out += "\n";
  }
  return out;
}

nlohmann::json summaryToJson(const Scenario& scenario, const std::vector<RunMetrics>& runs,
                             const std::string& first_solution, double coverage_target,
                             bool interrupted) {
  nlohmann::json doc;
  doc["format"] = "placecover-evaluation";
  doc["version"] = 1;
  doc["scenario"] = {{"name", scenario.name},
                     {"file", scenario.file.string()},
                     {"robot", scenario.robot->name()},
                     {"robot_file", scenario.robot_file.string()}};
  doc["config"] = configToJson(scenario);
  doc["placecover_version"] = kVersion;
  doc["inputs"] = inputsToJson(scenario, false);
  doc["coverage_target"] = coverage_target;
  doc["runs"] = runs.size();
  doc["interrupted"] = interrupted;
  nlohmann::json seeds = nlohmann::json::array();
  for (const auto& r : runs) seeds.push_back(r.seed);
  doc["seeds"] = seeds;
  nlohmann::json metrics;
  for (const auto& [name, field] : fieldsOf(runs)) {
    std::vector<double> v;
    v.reserve(runs.size());
    for (const auto& r : runs) v.push_back(r.*field);
    const MeanStd ms = meanStd(v);
    metrics[name] = {{"mean", ms.mean}, {"std", ms.std}};
  }
  doc["metrics"] = metrics;
  std::size_t kmax = 0;
  for (const auto& r : runs) kmax = std::max(kmax, r.coverage_after.size());
  nlohmann::json ks = nlohmann::json::array();
  nlohmann::json means = nlohmann::json::array();
  nlohmann::json stds = nlohmann::json::array();
  for (std::size_t k = 0; k < kmax; ++k) {
    std::vector<double> v;
    for (const auto& r : runs) {
      if (r.coverage_after.empty()) {
        v.push_back(0.0);
      } else {
        v.push_back(r.coverage_after[std::min(k, r.coverage_after.size() - 1)]);
      }
    }
    const MeanStd ms = meanStd(v);
    ks.push_back(k + 1);
    means.push_back(ms.mean);
    stds.push_back(ms.std);
  }
  doc["fig7"] = {{"k", ks}, {"mean", means}, {"std", stds}};
  nlohmann::json points = nlohmann::json::array();
  for (const auto& r : runs) {
    for (std::size_t k = 0; k < r.coverage_after.size(); ++k) {
      points.push_back({r.elapsed_after[k], r.coverage_after[k]});
    }
  }
  doc["fig8"] = {{"points", points}};
  doc["solution"] = first_solution;
  return doc;
}

}  // namespace placecover::io
