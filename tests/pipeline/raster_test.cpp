// task.process raster end to end (issue 25): the raster step after the plan on the small
// humanoid scenario — process segments on the table top, the swept coverage of their dense
// motion, the solution.json keys, the same result at one and two threads — and the settings.
#include "placecover/pipeline/raster.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstdlib>
#include <filesystem>

#include "placecover/core/error.hpp"
#include "placecover/io/scenario_run.hpp"
#include "placecover/io/solution_json.hpp"
#include "placecover/pipeline/problem.hpp"
#include "placecover/pipeline/settings.hpp"

namespace placecover::pipeline {
namespace {

io::Scenario rasterScenario(double width) {
  const auto cache = std::filesystem::temp_directory_path() / "placecover-test-cache";
  ::setenv("PLACECOVER_CACHE_DIR", cache.c_str(), 0);
  io::Scenario scen = io::loadScenario(std::filesystem::path(PLACECOVER_SOURCE_DIR) /
                                       "scenarios/small_humanoid/scenario.yaml");
  scen.config.process.kind = "raster";
  scen.config.process.width = width;
  scen.config.process.overlap = 0.2;
  return scen;
}

placement::Solution planAt(const io::PreparedScenario& prepared, int threads) {
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                  static_cast<std::size_t>(threads));
  return plan(prepared, prepared.config);
}

TEST(Raster, SegmentsCoverTheTableTopAndSolutionJsonCarriesThem) {
  const io::PreparedScenario prepared = io::prepareScenario(rasterScenario(0.1), 3);
  const placement::Solution sol = planAt(prepared, 1);
  ASSERT_GT(sol.partials.size(), 0U);
  EXPECT_DOUBLE_EQ(sol.swept_width_m, 0.1);
  double length = 0.0;
  std::size_t segments = 0;
  for (const auto& part : sol.partials) {
    const auto& r = part.raster;
    segments += r.segments.size();
    length += r.process_length_m;
    EXPECT_EQ(r.transitions.size(), r.segments.empty() ? 0U : r.segments.size() + 1);
    for (const auto& seg : r.segments) EXPECT_GE(seg.waypoints.size(), 2U);
    // The segments follow the region's lines or the fill round's.
    EXPECT_GE(r.line_length_m + r.fill_line_length_m + 1e-9, r.process_length_m * 0.9);
    EXPECT_EQ(r.fill_lines > 0, r.fill_line_length_m > 0.0);
  }
  ASSERT_GT(segments, 0U);
  // The table top is 0.6 x 0.3 m: lines 0.08 m apart, about area / spacing of passes.
  const double area = 0.6 * 0.3;
  EXPECT_LE(length, 1.3 * area / 0.08);
  // The swept figures come from the process motion (one pass per segment): most of the table
  // top is reached (76.6 % at seed 3: the far edge is out of reach at the standoff).
  EXPECT_GT(sol.swept.fraction(), 0.7);
  std::vector<coverage::FootprintPass> passes;
  for (const auto& part : sol.partials) {
    for (const auto& seg : part.raster.segments) passes.push_back(seg.focus);
  }
  coverage::FootprintSettings fs;
  fs.width = 0.1;
  fs.max_normal_offset = 0.05;
  const coverage::SweptCoverage again =
      coverage::sweptCoverage(*prepared.surface_cells, passes, fs);
  EXPECT_NEAR(again.covered_area_m2, sol.swept.covered_area_m2, 1e-9);

  const nlohmann::json doc = io::solutionToJson(prepared, sol);
  EXPECT_EQ(doc["coverage_map"]["footprint"], "segments");
  EXPECT_NEAR(doc["metrics"]["process_length_m"].get<double>(), length, 1e-9);
  bool seen = false;
  for (const auto& part : doc["partial_solutions"]) {
    if (!part.contains("process_segments")) continue;
    seen = true;
    ASSERT_TRUE(part.contains("transitions"));
    for (const auto& seg : part["process_segments"]) {
      EXPECT_EQ(seg["waypoints"].size(), seg["tool_poses"].size());
      EXPECT_EQ(seg["tool_poses"][0].size(), 7U);
    }
    EXPECT_EQ(part["transitions"].size(), part["process_segments"].size() + 1);
    EXPECT_EQ(part["transitions"][0]["from"], "transport");
  }
  EXPECT_TRUE(seen);

  // The same plan at two threads.
  const placement::Solution two = planAt(prepared, 2);
  ASSERT_EQ(two.partials.size(), sol.partials.size());
  for (std::size_t k = 0; k < sol.partials.size(); ++k) {
    const auto& a = sol.partials[k].raster;
    const auto& b = two.partials[k].raster;
    ASSERT_EQ(a.segments.size(), b.segments.size());
    for (std::size_t s = 0; s < a.segments.size(); ++s) {
      EXPECT_EQ(a.segments[s].waypoints, b.segments[s].waypoints);
    }
    ASSERT_EQ(a.transitions.size(), b.transitions.size());
    for (std::size_t t = 0; t < a.transitions.size(); ++t) {
      EXPECT_EQ(a.transitions[t].path.waypoints, b.transitions[t].path.waypoints);
    }
  }
  EXPECT_EQ(two.swept.hits, sol.swept.hits);
}

TEST(Raster, PointsModeHasNoRaster) {
  const io::PreparedScenario prepared = io::prepareScenario(rasterScenario(0.1), 3);
  PlannerConfig config = prepared.config;
  config.process.kind = "points";
  const placement::Solution sol = plan(prepared, config);
  for (const auto& part : sol.partials) EXPECT_EQ(part.raster.lines, 0);
  const nlohmann::json doc = io::solutionToJson(prepared, sol);
  EXPECT_FALSE(doc["metrics"].contains("process_length_m"));
  EXPECT_FALSE(doc["partial_solutions"][0].contains("process_segments"));
}

TEST(Raster, DirectionSetting) {
  ProcessConfig p;
  std::string what;
  EXPECT_FALSE(rasterDirection(p, &what));
  EXPECT_TRUE(what.empty());
  p.direction = std::vector<std::string>{"auto"};
  EXPECT_FALSE(rasterDirection(p, &what));
  EXPECT_TRUE(what.empty());
  p.direction = std::vector<std::string>{"0", "2", "0"};
  const auto d = rasterDirection(p, &what);
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->y(), 1.0, 1e-12);
  for (const auto& bad : std::vector<std::vector<std::string>>{
           {"1", "0"}, {"0", "0", "0"}, {"x", "0", "1"}, {"1", "nan", "0"}}) {
    p.direction = bad;
    EXPECT_FALSE(rasterDirection(p, &what));
    EXPECT_FALSE(what.empty());
  }
  PlannerConfig c;
  c.process.direction = std::vector<std::string>{"0", "0"};
  EXPECT_EQ(checkConfig(c).key, "task.raster_direction");
  EXPECT_EQ(PlannerConfig().process.kind, "points");
}

}  // namespace
}  // namespace placecover::pipeline
