#include "placecover/io/evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "placecover/core/version.hpp"
#include "placecover/io/bound.hpp"
#include "placecover/io/solution_json.hpp"

namespace placecover::io {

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
