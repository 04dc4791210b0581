// The swept-coverage figures after a plan (issue 25, points mode): a footprint disc stamped at
// every guard, checked against an independent estimate from random surface samples, and the
// coverage map in solution.json.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "placecover/core/rng.hpp"
#include "placecover/geometry/surface_sampling.hpp"
#include "placecover/io/scenario_run.hpp"
#include "placecover/io/solution_json.hpp"
#include "placecover/pipeline/problem.hpp"

namespace placecover::pipeline {
namespace {

TEST(Swept, GuardStampsMatchAnIndependentAreaEstimate) {
  const auto cache = std::filesystem::temp_directory_path() / "placecover-test-cache";
  ::setenv("PLACECOVER_CACHE_DIR", cache.c_str(), 0);
  const io::Scenario scen = io::loadScenario(std::filesystem::path(PLACECOVER_SOURCE_DIR) /
                                             "scenarios/small_humanoid/scenario.yaml");
  const io::PreparedScenario prepared = io::prepareScenario(scen, 1);
  const placement::Solution sol = plan(prepared, prepared.config);
  ASSERT_GT(sol.partials.size(), 0U);
  ASSERT_TRUE(prepared.surface_cells);
  const geometry::TriangleMesh surface = prepared.problem.target_surface;
  const double width = 2.0 * prepared.config.task.coverage_radius;  // no tool.width given
  EXPECT_DOUBLE_EQ(sol.swept_width_m, width);
  EXPECT_NEAR(sol.swept.total_area_m2, surface.area(), 1e-9);
  ASSERT_EQ(sol.swept.hits.size(), prepared.surface_cells->size());

  // Independent estimate: the fraction of 20 000 uniform surface samples within the footprint of
  // some guard (tangential distance <= width / 2, normal distance <= width / 2).
  Rng rng(99);
  const auto samples = geometry::sampleSurface(surface, 20000, rng);
  int reached = 0;
  for (std::size_t i = 0; i < samples.points.size(); ++i) {
    const Eigen::Vector3d& x = samples.points[i];
    const Eigen::Vector3d& n = samples.normals[i];
    bool hit = false;
    for (const auto& part : sol.partials) {
      for (const auto& g : part.plan.guards) {
        const Eigen::Vector3d d = g.p_W - x;
        const double along = d.dot(n);
        if (std::abs(along) <= width / 2 && (d - along * n).norm() <= width / 2) hit = true;
      }
    }
    if (hit) ++reached;
  }
  const double estimate = reached / 20000.0;
  EXPECT_NEAR(sol.swept.fraction(), estimate, 0.02);
  EXPECT_GT(sol.swept.fraction(), 0.0);
  EXPECT_LE(sol.swept.fraction(), 1.0);
  EXPECT_LE(sol.swept.overlap(), sol.swept.fraction());

  // Per partial: a part of the total; together at least the total.
  double sum = 0.0;
  for (const auto& part : sol.partials) {
    EXPECT_LE(part.swept.covered_area_m2, sol.swept.covered_area_m2 + 1e-12);
    sum += part.swept.covered_area_m2;
  }
  EXPECT_GE(sum, sol.swept.covered_area_m2 - 1e-12);

  const nlohmann::json doc = io::solutionToJson(prepared, sol);
  EXPECT_DOUBLE_EQ(doc["metrics"]["swept_coverage"].get<double>(), sol.swept.fraction());
  EXPECT_EQ(doc["coverage_map"]["hits"].size(), prepared.surface_cells->size());
  std::size_t cells = 0;
  for (int n : doc["coverage_map"]["subdivisions"]) cells += static_cast<std::size_t>(n) * n;
  EXPECT_EQ(cells, prepared.surface_cells->size());
  EXPECT_EQ(doc["coverage_map"]["subdivisions"].size(), surface.size());
  EXPECT_TRUE(doc["partial_solutions"][0].contains("swept_coverage"));
}

}  // namespace
}  // namespace placecover::pipeline
