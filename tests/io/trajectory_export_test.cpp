// `placecover export`'s layers: io::readStoredSolution (solution.json trajectory.timing),
// pipeline::sampleStoredTrajectories (the rebuild with the stored limits and blend deviations)
// and io::formatTrajectories (JointTrajectory YAML / JSON, CSV), on hand-made paths with a
// reversal, collinear waypoints and a zero-length segment.
#include "placecover/io/trajectory_export.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "../support/parse_errors.hpp"
#include "../support/temp_dir.hpp"
#include "placecover/motion/time_parameterization.hpp"

namespace placecover::io {
namespace {

using nlohmann::json;
using placecover::testing::parseErrorOf;
using placecover::testing::TempDir;

std::vector<Eigen::VectorXd> path() {
  std::vector<Eigen::VectorXd> w;
  for (const auto& [a, b] : std::vector<std::pair<double, double>>{
           {0, 0}, {0.5, 0.2}, {1.0, 0.4}, {1.0, 0.4}, {0.2, -0.3}, {0.8, 0.1}, {0, 0}}) {
    w.push_back(Eigen::Vector2d(a, b));  // collinear, zero-length, reversal
  }
  return w;
}

// A solution.json of two partial solutions, timed as the planner stores it.
json solution(const std::string& method) {
  motion::TimingLimits limits;
  limits.max_velocity = Eigen::Vector2d(1.0, 0.5);
  limits.max_acceleration = Eigen::Vector2d(2.0, 1.5);
  limits.continuous = {false, false};
  motion::TimingOptions options;
  options.max_deviation = Eigen::Vector2d(0.05, 0.05);
  json partials = json::array();
  for (int k = 0; k < 2; ++k) {
    const auto wps = path();
    const auto timed = method == "totg" ? motion::timeParameterize(wps, limits, options)
                                        : motion::trapezoidalStops(wps, limits);
    json w = json::array();
    for (const auto& q : wps) w.push_back({q[0], q[1]});
    const auto v = [](const Eigen::VectorXd& x) { return std::vector<double>{x[0], x[1]}; };
    partials.push_back(
        {{"index", k},
         {"pose_index", 3 + k},
         {"base_pose",
          {{"x", 1.0 + k}, {"y", -2.0}, {"z", 0.0}, {"quaternion_wxyz", {0.0, 0.0, 0.0, 1.0}}}},
         {"trajectory",
          {{"waypoints", w},
           {"timing",
            {{"method", timed->method()},
             {"duration_s", timed->duration()},
             {"waypoint_time_s", timed->waypointTimes()},
             {"blend_deviation", timed->blendDeviations()},
             {"max_velocity", v(limits.max_velocity)},
             {"max_acceleration", v(limits.max_acceleration)},
             {"continuous", {false, false}}}}}}});
  }
  return {{"format", "placecover-solution"},
          {"joint_names", {"a", "b"}},
          {"partial_solutions", partials}};
}

StoredSolution stored(TempDir& dir, const json& doc) {
  return readStoredSolution(dir.write("solution.json", doc.dump()));
}

TEST(TrajectoryExport, RebuildsTheStoredTrajectoryAndEndsAtRest) {
  for (const char* method : {"totg", "trapezoidal"}) {
    TempDir dir;
    const json doc = solution(method);
    const StoredSolution s = stored(dir, doc);
    ASSERT_EQ(s.partials.size(), 2U);
    EXPECT_EQ(s.joint_names, (std::vector<std::string>{"a", "b"}));
    const auto sampled = pipeline::sampleStoredTrajectories(s.partials, 0.01);
    ASSERT_EQ(sampled.size(), 2U);
    const auto& t = sampled[0];
    const double duration = doc["partial_solutions"][0]["trajectory"]["timing"]["duration_s"];
    EXPECT_EQ(t.t.front(), 0.0);
    EXPECT_EQ(t.t.back(), duration) << method;
    EXPECT_EQ(t.t.size(), static_cast<std::size_t>(std::ceil(duration / 0.01 - 1e-9)) + 1);
    for (std::size_t i = 1; i < t.t.size(); ++i) {
      ASSERT_GT(std::llround(t.t[i] * 1e9), std::llround(t.t[i - 1] * 1e9)) << i;
    }
    EXPECT_TRUE(t.qd.back().isZero(0.0) && t.qdd.back().isZero(0.0));
    EXPECT_TRUE(t.qd.front().isZero(0.0) && t.qdd.front().isZero(0.0));
    EXPECT_LT((t.q.back() - path().back()).norm(), 1e-6) << method;
    EXPECT_NEAR(t.X_WB.translation().x(), 1.0, 1e-15);
    EXPECT_NEAR(sampled[1].X_WB.translation().x(), 2.0, 1e-15);
    // Within the stored limits (the rebuild is the planner's trajectory, not another one).
    for (std::size_t i = 0; i < t.t.size(); ++i) {
      EXPECT_LE(std::abs(t.qd[i][0]), 1.0 + 1e-6);
      EXPECT_LE(std::abs(t.qd[i][1]), 0.5 + 1e-6);
    }
  }
}

TEST(TrajectoryExport, FormatsMirrorJointTrajectory) {
  TempDir dir;
  const auto sampled =
      pipeline::sampleStoredTrajectories(stored(dir, solution("totg")).partials, 0.05);
  const std::vector<std::string> names{"a", "b"};
  const json docs =
      json::parse(formatTrajectories(names, sampled, ExportFormat::kJointTrajectoryJson));
  ASSERT_EQ(docs.size(), 2U);
  const std::vector<YAML::Node> yaml =
      YAML::LoadAll(formatTrajectories(names, sampled, ExportFormat::kJointTrajectoryYaml));
  ASSERT_EQ(yaml.size(), 2U);
  for (std::size_t k = 0; k < 2; ++k) {
    const json& jt = docs[k]["joint_trajectory"];
    const YAML::Node yt = yaml[k]["joint_trajectory"];
    EXPECT_EQ(jt["joint_names"], json(names));
    ASSERT_EQ(jt["points"].size(), sampled[k].t.size());
    ASSERT_EQ(yt["points"].size(), sampled[k].t.size());
    for (std::size_t i = 0; i < sampled[k].t.size(); ++i) {
      const json& p = jt["points"][i];
      const std::int64_t ns = std::llround(sampled[k].t[i] * 1e9);
      EXPECT_EQ(p["time_from_start"]["sec"].get<std::int64_t>(), ns / 1'000'000'000);
      EXPECT_EQ(p["time_from_start"]["nanosec"].get<std::int64_t>(), ns % 1'000'000'000);
      EXPECT_EQ(yt["points"][i]["time_from_start"]["nanosec"].as<std::int64_t>(),
                ns % 1'000'000'000);
      for (const char* key : {"positions", "velocities", "accelerations"}) {
        ASSERT_EQ(p[key].size(), 2U);
        ASSERT_EQ(yt["points"][i][key].size(), 2U);
      }
      // YAML and JSON carry the same numbers (shortest round-trip text).
      EXPECT_EQ(yt["points"][i]["positions"][1].as<double>(), p["positions"][1].get<double>());
      EXPECT_EQ(p["positions"][0].get<double>(), sampled[k].q[i][0]);
    }
    const json& tf = docs[k]["multi_dof_joint_trajectory"]["points"][0]["transforms"][0];
    EXPECT_EQ(tf["translation"]["x"].get<double>(), 1.0 + static_cast<double>(k));
    EXPECT_EQ(tf["rotation"]["z"].get<double>(), 1.0);  // wxyz (0, 0, 0, 1): yaw pi
    EXPECT_EQ(docs[k]["partial_index"], k);
    EXPECT_EQ(yaml[k]["pose_index"].as<int>(), 3 + static_cast<int>(k));
  }
  std::istringstream csv(formatTrajectories(names, sampled, ExportFormat::kCsv));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line,
            "partial,t,a_position,b_position,a_velocity,b_velocity,a_acceleration,"
            "b_acceleration");
  std::size_t rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, sampled[0].t.size() + sampled[1].t.size());
}

TEST(TrajectoryExport, BadInputNamesTheFileAndTheKey) {
  TempDir dir;
  const std::string f = (dir.path() / "solution.json").string();
  json doc = solution("totg");
  json untimed = doc;
  untimed["partial_solutions"][1]["trajectory"].erase("timing");
  EXPECT_EQ(parseErrorOf([&] { stored(dir, untimed); }),
            f + ": key 'partial_solutions[1].trajectory': has no 'timing' (solution.json of a "
                "placecover without time parameterisation: plan again)");
  json bad = doc;
  bad["partial_solutions"][0]["trajectory"]["timing"]["blend_deviation"] = {0.0};
  EXPECT_EQ(parseErrorOf([&] { stored(dir, bad); }),
            f + ": key 'partial_solutions[0].trajectory.timing.blend_deviation': expected 7 "
                "values (one per waypoint), got 1");
  bad = doc;
  bad["partial_solutions"][0]["trajectory"]["timing"]["max_velocity"] = {1.0, 0.0};
  EXPECT_EQ(parseErrorOf([&] { stored(dir, bad); }),
            f + ": key 'partial_solutions[0].trajectory.timing.max_velocity': expected limits > 0");
  bad = doc;
  bad["partial_solutions"][0]["trajectory"]["waypoints"][2] = {1.0};
  EXPECT_EQ(parseErrorOf([&] { stored(dir, bad); }),
            f + ": key 'partial_solutions[0].trajectory.waypoints[2]': expected 2 values (one "
                "per joint), got 1");
  EXPECT_EQ(parseErrorOf([&] {
              stored(dir, json{{"format", "x"}});
            }),
            f + ": document: not a placecover solution.json (expected \"format\": "
                "\"placecover-solution\")");
  dir.write("solution.json", "{\"format\": ");
  EXPECT_EQ(parseErrorOf([&] {
              readStoredSolution(dir.path() / "solution.json");
            }).rfind(f + ": malformed JSON", 0),
            0U);
  // The rebuild must match what was stored; the step must be in range.
  bad = doc;
  bad["partial_solutions"][1]["trajectory"]["timing"]["duration_s"] =
      doc["partial_solutions"][1]["trajectory"]["timing"]["duration_s"].get<double>() + 0.5;
  const auto edited = stored(dir, bad);
  try {
    pipeline::sampleStoredTrajectories(edited.partials, 0.01);
    ADD_FAILURE() << "no error";
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(std::string(e.what()).rfind(
                  "key 'partial_solutions[1].trajectory.timing': the trajectory rebuilt", 0),
              0U)
        << e.what();
  }
  const auto good = stored(dir, doc);
  EXPECT_THROW(pipeline::sampleStoredTrajectories(good.partials, 0.0), InvalidArgument);
  EXPECT_THROW(pipeline::sampleStoredTrajectories(good.partials, 1e-5), InvalidArgument);
  EXPECT_THROW(pipeline::sampleStoredTrajectories(good.partials, 11.0), InvalidArgument);
}

}  // namespace
}  // namespace placecover::io
