// `placecover export` of a mission (docs/export.md): io::readStoredSolution reads mission.order
// and mission.legs, pipeline::sampleStoredLegs samples each leg by its path times, and
// io::formatMission writes the legs between the partial solutions' trajectories.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../support/parse_errors.hpp"
#include "../support/temp_dir.hpp"
#include "placecover/io/trajectory_export.hpp"

namespace placecover::io {
namespace {

using nlohmann::json;
using placecover::testing::parseErrorOf;
using placecover::testing::TempDir;

// A one-joint partial solution timed by the trapezoidal rule (rest to rest over 1 rad at
// v = 0.5, a = 1: 2.5 s) at base pose (x, 2, yaw 0).
json partial(int k, double x) {
  return {{"index", k},
          {"pose_index", k},
          {"base_pose", {{"x", x}, {"y", 2.0}, {"z", 0.1}, {"quaternion_wxyz", {1, 0, 0, 0}}}},
          {"trajectory",
           {{"waypoints", {{0.0}, {1.0}}},
            {"timing",
             {{"method", "trapezoidal"},
              {"duration_s", 2.5},
              {"waypoint_time_s", {0, 2.5}},
              {"blend_deviation", {0, 0}},
              {"max_velocity", {0.5}},
              {"max_acceleration", {1.0}},
              {"continuous", {false}}}}}}};
}

// A straight leg along y = 2 from x = a to x = b at 1 m/s, path poses 0.1 m apart.
json leg(int from, int to, double a, double b) {
  json path = json::array(), times = json::array();
  const int n = static_cast<int>(std::lround(std::abs(b - a) / 0.1));
  for (int i = 0; i <= n; ++i) {
    path.push_back({a + (b - a) * i / n, 2.0, 0.0});
    times.push_back(std::abs(b - a) * i / n);
  }
  return {{"from", from},
          {"to", to},
          {"motion", "holonomic"},
          {"status", "direct"},
          {"path", path},
          {"path_time_s", times},
          {"length_m", std::abs(b - a)},
          {"time_s", std::abs(b - a)}};
}

// Two placements (x = 1 and x = 3), visited from the start (0, 2, 0) as #1 then #0.
json missionSolution() {
  return {{"format", "placecover-solution"},
          {"joint_names", {"j"}},
          {"partial_solutions", {partial(0, 1.0), partial(1, 3.0)}},
          {"mission",
           {{"start", {0.0, 2.0, 0.0}},
            {"order", {1, 0}},
            {"legs", {leg(-1, 1, 0.0, 3.0), leg(1, 0, 3.0, 1.0)}}}}};
}

std::string exported(const json& doc, ExportFormat format, double dt,
                     std::vector<std::string>* left_out = nullptr) {
  TempDir dir;
  const StoredSolution s = readStoredSolution(dir.write("solution.json", doc.dump()));
  return formatMission(s, pipeline::sampleStoredTrajectories(s.partials, dt),
                       pipeline::sampleStoredLegs(s.legs, dt, left_out), format);
}

double seconds(const json& point) {
  return point["time_from_start"]["sec"].get<double>() +
         1e-9 * point["time_from_start"]["nanosec"].get<double>();
}

TEST(MissionExport, LegsComeBetweenThePartialsInDrivingOrder) {
  const json docs =
      json::parse(exported(missionSolution(), ExportFormat::kJointTrajectoryJson, 0.25));
  ASSERT_EQ(docs.size(), 4U);
  EXPECT_EQ(docs[0]["format"], "placecover-base-leg");
  EXPECT_EQ(docs[1]["partial_index"], 1);
  EXPECT_EQ(docs[2]["format"], "placecover-base-leg");
  EXPECT_EQ(docs[3]["partial_index"], 0);
  for (int k : {0, 2}) {
    const json& d = docs[static_cast<std::size_t>(k)];
    const json& points = d["multi_dof_joint_trajectory"]["points"];
    const double length = k == 0 ? 3.0 : 2.0;
    EXPECT_EQ(d["duration_s"], length);
    ASSERT_EQ(points.size(), static_cast<std::size_t>(length / 0.25) + 1);  // 0, 0.25, ..., end
    for (std::size_t i = 1; i < points.size(); ++i) {
      EXPECT_GT(seconds(points[i]), seconds(points[i - 1]));
    }
    EXPECT_NEAR(seconds(points.back()), length, 1e-9);
    const json& first = points.front()["transforms"][0]["translation"];
    const json& last = points.back()["transforms"][0]["translation"];
    EXPECT_EQ(first["x"], k == 0 ? 0.0 : 3.0);
    EXPECT_EQ(last["x"], k == 0 ? 3.0 : 1.0);
    EXPECT_EQ(last["z"], 0.1);  // the placements' height
    // At 1 m/s: x follows the time.
    const json& mid = points[4]["transforms"][0]["translation"];
    EXPECT_NEAR(mid["x"].get<double>(), k == 0 ? 1.0 : 2.0, 1e-9);
  }
  // YAML: the same documents as a stream.
  const std::string yaml = exported(missionSolution(), ExportFormat::kJointTrajectoryYaml, 0.25);
  EXPECT_EQ(yaml.rfind("---\nformat: placecover-base-leg\n", 0), 0U);
  std::size_t count = 0;
  for (auto pos = yaml.find("---\n"); pos != std::string::npos; pos = yaml.find("---\n", pos + 1)) {
    ++count;
  }
  EXPECT_EQ(count, 4U);
}

TEST(MissionExport, CsvAddsTheBaseColumnsAndTheLegRows) {
  std::istringstream csv(exported(missionSolution(), ExportFormat::kCsv, 0.5));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "partial,t,j_position,j_velocity,j_acceleration,leg,base_x,base_y,base_yaw");
  std::vector<std::string> rows;
  while (std::getline(csv, line)) rows.push_back(line);
  // Leg 0: 0, 0.5, ..., 3 (7 rows); partial 1: 0 .. 2.5 (6); leg 1: 0 .. 2 (5); partial 0 (6).
  ASSERT_EQ(rows.size(), 24U);
  EXPECT_EQ(rows[0], ",0,0,0,0,0,0,2,0");  // the arm as partial 1 starts it
  EXPECT_EQ(rows[6], ",3,0,0,0,0,3,2,0");
  EXPECT_EQ(rows[7], "1,0,0,0,0,,3,2,0");
  EXPECT_EQ(rows[13], ",0,1,0,0,1,3,2,0");  // the arm as partial 1 ended it
}

TEST(MissionExport, ALegWithoutPathIsLeftOutAndNamed) {
  json doc = missionSolution();
  doc["mission"]["legs"][1]["status"] = "failed";
  doc["mission"]["legs"][1]["time_s"] = nullptr;
  std::vector<std::string> left_out;
  const json docs = json::parse(exported(doc, ExportFormat::kJointTrajectoryJson, 0.25, &left_out));
  ASSERT_EQ(docs.size(), 3U);
  EXPECT_EQ(docs[2]["partial_index"], 0);
  ASSERT_EQ(left_out.size(), 1U);
  EXPECT_EQ(left_out[0], "leg 1 (partial 1 -> partial 0): status failed, no path: left out");
}

TEST(MissionExport, BadLegsNameTheKey) {
  TempDir dir;
  const auto error = [&](const json& doc) {
    return parseErrorOf([&] { readStoredSolution(dir.write("s.json", doc.dump())); });
  };
  json a = missionSolution();
  a["mission"]["legs"][0].erase("path_time_s");
  EXPECT_NE(error(a).find("key 'mission.legs[0]': has no 'path_time_s'"), std::string::npos)
      << error(a);
  json b = missionSolution();
  b["mission"]["legs"][1]["path"][0][0] = 2.5;
  EXPECT_NE(error(b).find("key 'mission.legs[1].path': does not run from the base pose"),
            std::string::npos)
      << error(b);
  json c = missionSolution();
  c["mission"]["order"] = {1, 1};
  EXPECT_NE(error(c).find("key 'mission.order[1]': expected each partial solution index once"),
            std::string::npos)
      << error(c);
  json d = missionSolution();
  d["mission"]["legs"][0]["path_time_s"][3] = 0.0;
  EXPECT_NE(error(d).find("never decrease"), std::string::npos) << error(d);
}

}  // namespace
}  // namespace placecover::io
