#include "placecover/io/bound.hpp"

#include <cmath>

#include "placecover/core/version.hpp"
#include "placecover/io/solution_json.hpp"

namespace placecover::io {

namespace {
nlohmann::json coverJson(const PreparedScenario& p, const pipeline::CoverBound& b) {
  nlohmann::json j = {{"coverage", b.coverage}, {"feasible", b.feasible}};
  if (!b.feasible) return j;
  const auto& c = b.cover;
  nlohmann::json poses = nlohmann::json::array();
  for (int g : c.chosen) {
    const auto& X = p.G[static_cast<std::size_t>(g)];
    poses.push_back({{"pose_index", g},
                     {"x", X.translation().x()},
                     {"y", X.translation().y()},
                     {"yaw", std::atan2(X.linear()(1, 0), X.linear()(0, 0))}});
  }
  j["optimum_placements"] = c.status == placement::SetCoverStatus::kOptimal
                                ? nlohmann::json(c.chosen.size())
                                : nlohmann::json(nullptr);
  j["best_placements"] = c.chosen.size();
  j["lower_bound"] = c.lower_bound;
  j["gap"] = static_cast<int>(c.chosen.size()) - c.lower_bound;
  j["status"] = placement::toString(c.status);
  j["greedy_placements"] = c.greedy_count;
  j["covered_points"] = c.covered;
  j["required_points"] = c.required;
  j["solve_s"] = c.runtime_s;
  j["placements"] = poses;
  return j;
}
}  // namespace

nlohmann::json boundSummaryJson(const pipeline::BoundResult& r) {
  const auto& c = r.full.cover;
  const bool optimal = c.status == placement::SetCoverStatus::kOptimal;
  return {{"status", placement::toString(c.status)},
          {"best_placements", c.chosen.size()},
          {"optimum_placements", optimal ? nlohmann::json(c.chosen.size()) : nlohmann::json()},
          {"lower_bound", c.lower_bound},
          {"coverable_points", r.coverable_points},
          {"pairs_checked", r.pairs_checked},
          {"runtime_s", r.total_s}};
}

nlohmann::json boundToJson(const PreparedScenario& p, const pipeline::BoundResult& r) {
  nlohmann::json doc;
  doc["format"] = "placecover-bound";
  doc["version"] = 1;
  doc["scenario"] = {
      {"name", p.scenario.name}, {"file", p.scenario.file.string()}, {"seed", p.seed}};
  const pipeline::CoverBound& f = r.full;
  doc["optimum_placements"] = f.cover.status == placement::SetCoverStatus::kOptimal
                                  ? nlohmann::json(f.cover.chosen.size())
                                  : nlohmann::json(nullptr);
  doc["best_placements"] = f.cover.chosen.size();
  doc["lower_bound"] = f.cover.lower_bound;
  doc["status"] = placement::toString(f.cover.status);
  doc["coverage"] = r.target_points == 0 ? 0.0
                                         : static_cast<double>(r.coverable_points) /
                                               static_cast<double>(r.target_points);
  doc["target_points"] = r.target_points;
  doc["coverable_points"] = r.coverable_points;
  doc["candidate_poses"] = r.candidate_poses;
  doc["bound_pairs"] = r.bound_pairs;
  doc["pairs_checked"] = r.pairs_checked;
  doc["pairs_coverable"] = r.pairs_coverable;
  doc["relation_from_cache"] = r.from_cache;
  doc["effort"] = r.effort == placement::VerifyEffort::kExhaustive ? "exhaustive" : "default";
  doc["runtime_s"] = {{"total", r.total_s}, {"relation", r.relation_s}, {"solve", r.solve_s}};
  doc["full"] = coverJson(p, f);
  if (r.partial) doc["partial"] = coverJson(p, *r.partial);
  doc["config"] = configToJson(p.scenario);
  doc["placecover_version"] = kVersion;
  doc["inputs"] = inputsToJson(p.scenario, false);
  return doc;
}

}  // namespace placecover::io
