#pragma once
// A real solution document of the small bundled scenario, planned once per test binary.

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "placecover/io/scenario_run.hpp"
#include "placecover/io/solution_json.hpp"

namespace placecover::testing {

inline std::filesystem::path smallScenario() {
  return std::filesystem::path(PLACECOVER_SOURCE_DIR) / "scenarios/small_humanoid/scenario.yaml";
}

/// solution.json of small_humanoid (seed 3), with scenario.file made absolute.
inline const nlohmann::json& smallSolution() {
  static const nlohmann::json doc = [] {
    const auto cache = std::filesystem::temp_directory_path() / "placecover-test-cache";
    ::setenv("PLACECOVER_CACHE_DIR", cache.c_str(), 0);
    const io::PreparedScenario p = io::prepareScenario(io::loadScenario(smallScenario()), 3);
    const placement::Solution sol = pipeline::plan(p, p.config);
    nlohmann::json j = io::solutionToJson(p, sol);
    j["scenario"]["file"] = smallScenario().string();
    return j;
  }();
  return doc;
}

}  // namespace placecover::testing
