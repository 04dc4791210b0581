#include "placecover/io/evaluation.hpp"

#include <cstdio>

#include "placecover/core/version.hpp"
#include "placecover/io/solution_json.hpp"

namespace placecover::io {

std::string runsCsv(const std::vector<pipeline::RunMetrics>& runs) {
  std::string out = "run,seed";
  const auto fields = pipeline::fieldsOf(runs);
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

std::string fig7Csv(const pipeline::Evaluation& e) {
  std::string out = "partial_solutions,coverage_mean,coverage_std\n";
  char buf[96];
  for (std::size_t i = 0; i < e.fig7.k.size(); ++i) {
    std::snprintf(buf, sizeof(buf), "%d,%.6f,%.6f\n", e.fig7.k[i], e.fig7.mean[i], e.fig7.std[i]);
    out += buf;
  }
  return out;
}

std::string fig8Csv(const pipeline::Evaluation& e) {
  std::string out = "runtime_s,coverage\n";
  char buf[64];
  for (const auto& [t, c] : e.fig8) {
    std::snprintf(buf, sizeof(buf), "%.6f,%.6f\n", t, c);
    out += buf;
  }
  return out;
}

nlohmann::json summaryToJson(const Scenario& scenario, const pipeline::Evaluation& e,
                             const std::string& first_solution) {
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
  doc["coverage_target"] = e.coverage_target;
  doc["runs"] = e.runs.size();
  doc["interrupted"] = e.interrupted;
  nlohmann::json seeds = nlohmann::json::array();
  for (const auto& r : e.runs) seeds.push_back(r.seed);
  doc["seeds"] = seeds;
  nlohmann::json metrics;
  for (const auto& [name, ms] : e.metrics) metrics[name] = {{"mean", ms.mean}, {"std", ms.std}};
  doc["metrics"] = metrics;
  doc["fig7"] = {{"k", e.fig7.k}, {"mean", e.fig7.mean}, {"std", e.fig7.std}};
  nlohmann::json points = nlohmann::json::array();
  for (const auto& [t, c] : e.fig8) points.push_back({t, c});
  doc["fig8"] = {{"points", points}};
  doc["solution"] = first_solution;
  return doc;
}

}  // namespace placecover::io
