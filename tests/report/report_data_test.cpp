// Schema of the data document `placecover report` embeds (docs/report.md), on a real solution.
#include <gtest/gtest.h>

#include <cstring>
#include <set>

#include "placecover/core/error.hpp"
#include "placecover/coverage/coverage_types.hpp"
#include "placecover/io/report.hpp"
#include "placecover/io/scenario.hpp"
#include "placecover/robot/kinematics.hpp"
#include "report_test_util.hpp"

namespace placecover {
namespace {

using nlohmann::json;

std::string base64Decode(const std::string& s) {
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::uint32_t buf = 0;
  int bits = 0;
  for (char c : s) {
    if (c == '=') break;
    buf = (buf << 6) | static_cast<std::uint32_t>(alphabet.find(c));
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((buf >> bits) & 0xFF));
    }
  }
  return out;
}

Eigen::VectorXd vec(const json& a) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(a.size()));
  for (std::size_t i = 0; i < a.size(); ++i) v[static_cast<Eigen::Index>(i)] = a[i].get<double>();
  return v;
}

class ReportData : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = new io::Scenario(io::loadScenario(testing::smallScenario()));
    data_ = new json(io::solutionReportData(testing::smallSolution(), "out/solution.json"));
  }
  static void TearDownTestSuite() {
    delete data_;
    delete scenario_;
  }
  static const json& data() { return *data_; }
  static const json& solution() { return testing::smallSolution(); }
  static const robot::RobotModel& model() { return *scenario_->robot; }
  static io::Scenario* scenario_;
  static json* data_;
};
io::Scenario* ReportData::scenario_ = nullptr;
json* ReportData::data_ = nullptr;

TEST_F(ReportData, TopLevelKeysFormatAndVersion) {
  std::set<std::string> keys;
  for (const auto& [k, v] : data().items()) keys.insert(k);
  EXPECT_EQ(keys, (std::set<std::string>{"format", "version", "kind", "source", "scenario", "task",
                                         "metrics", "joint_names", "robot", "environment",
                                         "target_surfaces", "coverage_map", "targets", "candidates",
                                         "placements", "charts", "evaluation", "mission"}));
  EXPECT_EQ(data()["format"], "placecover-report");
  EXPECT_EQ(data()["version"], 1);
  EXPECT_EQ(data()["kind"], "solution");
  EXPECT_TRUE(data()["evaluation"].is_null());
  EXPECT_EQ(data()["scenario"]["name"], "small_humanoid");
  EXPECT_EQ(data()["joint_names"], solution()["joint_names"]);
  EXPECT_DOUBLE_EQ(data()["metrics"]["coverage"].get<double>(),
                   solution()["metrics"]["coverage"].get<double>());
  EXPECT_TRUE(data()["metrics"]["runtime_s"].contains("trajectory_planning"));
  EXPECT_DOUBLE_EQ(data()["task"]["standoff"].get<double>(), scenario_->config.task.standoff);
}

TEST_F(ReportData, RobotCarriesTheUrdfAndTheFullJointNames) {
  const json& r = data()["robot"];
  EXPECT_NE(r["urdf"].get<std::string>().find("<robot name=\"humanoid\""), std::string::npos);
  EXPECT_TRUE(r["meshes"].is_object());
  EXPECT_TRUE(r["meshes"].empty());  // the humanoid is made of primitives
  ASSERT_EQ(r["joint_names"].size(), static_cast<std::size_t>(model().numDofs()));
  for (int d = 0; d < model().numDofs(); ++d) {
    EXPECT_EQ(r["joint_names"][static_cast<std::size_t>(d)],
              model().joints()[static_cast<std::size_t>(model().dofJoint(d))].name);
  }
  EXPECT_EQ(r["root_link"], model().links().front().name);
  EXPECT_EQ(r["tool_link"], model().links()[static_cast<std::size_t>(model().tool().link)].name);
}

TEST_F(ReportData, MeshesAreLittleEndianBase64OfTheScenarioMeshes) {
  ASSERT_EQ(data()["environment"].size(), scenario_->environment.size());
  const json& m = data()["environment"][0];
  const auto& mesh = scenario_->environment[0].mesh;
  EXPECT_EQ(m["name"], "table");
  ASSERT_EQ(m["vertex_count"], mesh.vertices.size());
  ASSERT_EQ(m["triangle_count"], mesh.triangles.size());
  const std::string v = base64Decode(m["vertices"]), t = base64Decode(m["indices"]);
  ASSERT_EQ(v.size(), 12 * mesh.vertices.size());
  ASSERT_EQ(t.size(), 12 * mesh.triangles.size());
  float xyz[3];
  std::memcpy(xyz, v.data() + 12, sizeof xyz);
  EXPECT_FLOAT_EQ(xyz[2], static_cast<float>(mesh.vertices[1].z()));
  std::uint32_t idx[3];
  std::memcpy(idx, t.data(), sizeof idx);
  EXPECT_EQ(idx[1], static_cast<std::uint32_t>(mesh.triangles[0][1]));
  EXPECT_EQ(data()["target_surfaces"].size(), scenario_->targets.size());
}

TEST_F(ReportData, TargetsAreColouredByTheFirstCoveringPartialSolution) {
  const json& t = data()["targets"];
  const std::size_t n = solution()["target_points"].size();
  ASSERT_EQ(t["count"], n);
  EXPECT_EQ(t["positions"].size(), 3 * n);
  EXPECT_EQ(t["normals"].size(), 3 * n);
  ASSERT_EQ(t["cover"].size(), n);
  std::vector<int> expected(n, -1);
  const json& parts = solution()["partial_solutions"];
  for (std::size_t k = 0; k < parts.size(); ++k) {
    for (const auto& id : parts[k]["covered_points"]) {
      int& c = expected[id.get<std::size_t>()];
      if (c < 0) c = static_cast<int>(k);
    }
  }
  EXPECT_EQ(t["cover"].get<std::vector<int>>(), expected);
  const auto covered =
      std::count_if(expected.begin(), expected.end(), [](int c) { return c >= 0; });
  EXPECT_EQ(covered, solution()["metrics"]["covered_points"].get<long>());
  EXPECT_NEAR(t["positions"][0].get<double>(), solution()["target_points"][0]["p"][0].get<double>(),
              1e-5);
}

TEST_F(ReportData, CandidatesKeepEveryPoseAndItsInitialCount) {
  const json& c = data()["candidates"];
  const json& rows = solution()["candidate_poses"]["rows"];
  ASSERT_EQ(c["count"], rows.size());
  for (const char* key : {"x", "y", "yaw", "reach"}) EXPECT_EQ(c[key].size(), rows.size()) << key;
  EXPECT_NEAR(c["yaw"][3].get<double>(), rows[3][2].get<double>(), 1e-5);
  EXPECT_EQ(c["reach"][0].get<double>(), rows[0][3].get<double>());
}

TEST_F(ReportData, PlacementMotionIsTheFullJointTrajectoryWithTimesAndFocusPath) {
  const json& parts = solution()["partial_solutions"];
  const json& ps = data()["placements"];
  ASSERT_EQ(ps.size(), parts.size());
  ASSERT_GT(ps.size(), 0U);
  robot::RobotData rd(model());
  Eigen::VectorXd full(model().numDofs());
  for (std::size_t k = 0; k < ps.size(); ++k) {
    const json& p = ps[k];
    const json& wps = parts[k]["trajectory"]["waypoints"];
    ASSERT_EQ(p["waypoints"].size(), wps.size());
    ASSERT_EQ(p["times"].size(), wps.size());
    EXPECT_EQ(p["index"], k);
    EXPECT_EQ(p["guard_count"], parts[k]["guards"].size());
    EXPECT_EQ(p["guards"].size(), 3 * parts[k]["guards"].size());
    for (std::size_t i = 0; i < wps.size(); ++i) {
      model().expand(vec(wps[i]), full);
      EXPECT_LT((vec(p["waypoints"][i]) - full).cwiseAbs().maxCoeff(), 1e-6);
      if (i > 0) {
        EXPECT_GE(p["times"][i].get<double>(), p["times"][i - 1].get<double>());
      }
    }
    EXPECT_EQ(p["times"][0], 0.0);
    EXPECT_DOUBLE_EQ(p["duration_s"].get<double>(), p["times"].back().get<double>());
    ASSERT_EQ(p["focus_path"].size(), 3 * p["focus_times"].size());
    EXPECT_NEAR(p["focus_times"].back().get<double>(), p["duration_s"].get<double>(), 1e-3);
    // Every guard's tool focus is a vertex of the focus path (the trajectory passes the guards).
    const Eigen::Isometry3d X_WB = Eigen::Translation3d(p["pose"]["x"], p["pose"]["y"], 0.0) *
                                   Eigen::AngleAxisd(p["pose"]["yaw"], Eigen::Vector3d::UnitZ());
    for (const auto& g : parts[k]["guards"]) {
      robot::toolForwardKinematics(model(), rd, vec(g["joints"]));
      const Eigen::Vector3d f =
          coverage::toolFocus(model(), rd, X_WB, scenario_->config.task.standoff);
      EXPECT_LT((f - vec(g["end_effector"])).norm(), 1e-6);
      double best = 1e9;
      for (std::size_t i = 0; i < p["focus_times"].size(); ++i) {
        best = std::min(
            best, (vec(p["focus_path"]).segment(3 * static_cast<Eigen::Index>(i), 3) - f).norm());
      }
      EXPECT_LT(best, 1e-4);
    }
    const Eigen::Isometry3d X_WR = X_WB * model().X_BR();
    EXPECT_LT((vec(p["root"]["position"]) - X_WR.translation()).norm(), 1e-4);
    EXPECT_EQ(p["root"]["quaternion_xyzw"].size(), 4U);
  }
}

TEST_F(ReportData, SegmentTimesAreTheTimedTrajectorysElseTheSlowestJoint) {
  // Timed: the waypoints' times of trajectory.timing (playback in real time).
  const json& timed = solution()["partial_solutions"][0]["trajectory"]["timing"]["waypoint_time_s"];
  const json& shown = data()["placements"][0]["times"];
  ASSERT_EQ(shown.size(), timed.size());
  for (std::size_t i = 0; i < timed.size(); ++i) {
    EXPECT_NEAR(shown[i].get<double>(), timed[i].get<double>(), 1e-4);
  }
  // Without timing (older solutions): each segment at its slowest joint's velocity limit.
  json sol = solution();
  for (auto& part : sol["partial_solutions"]) part["trajectory"].erase("timing");
  const json d = io::solutionReportData(sol, "out/solution.json");
  const json& wps = sol["partial_solutions"][0]["trajectory"]["waypoints"];
  const json& times = d["placements"][0]["times"];
  ASSERT_GE(wps.size(), 2U);
  const Eigen::VectorXd dq = vec(wps[1]) - vec(wps[0]);
  double dt = 0.0;
  for (int j = 0; j < model().numPlanning(); ++j) {
    const double v = model()
                         .joints()[static_cast<std::size_t>(
                             model().planningJoints()[static_cast<std::size_t>(j)])]
                         .max_velocity;
    dt = std::max(dt, std::abs(dq[j]) / (v > 0 ? v : 1.0));
  }
  EXPECT_NEAR(times[1].get<double>() - times[0].get<double>(), dt, 2e-4);
}

TEST_F(ReportData, AFarOffWaypointIsDrawnWithTheCappedNumberOfSamples) {
  // A hand-edited waypoint 1e300 rad away: the segment gets the cap of 64 focus samples (the
  // sample count was cast to int before it was clamped: undefined, and 1 sample on x86).
  json sol = solution();
  json& wps = sol["partial_solutions"][0]["trajectory"]["waypoints"];
  ASSERT_GE(wps.size(), 1U);
  json far = wps[0];
  far[0] = far[0].get<double>() + 1e300;
  wps = json::array({wps[0], far});
  const json d = io::solutionReportData(sol, "out/solution.json");
  const json& p = d["placements"][0];
  EXPECT_EQ(p["waypoints"].size(), 2U);
  EXPECT_EQ(p["focus_times"].size(), 1U + 64U);
  EXPECT_GT(p["duration_s"].get<double>(), 1e299);
}

// The mission (the humanoid has a base model, mode best plans one): its order, every leg with
// its path and path times, and the times of solution.json.
TEST_F(ReportData, MissionCarriesTheLegsAndTheTimes) {
  const json& m = data()["mission"];
  const json& sm = solution()["mission"];
  ASSERT_TRUE(m.is_object());
  EXPECT_EQ(m["order"], sm["order"]);
  ASSERT_EQ(m["legs"].size(), sm["legs"].size());
  ASSERT_GE(m["legs"].size(), data()["placements"].size() - 1);
  for (std::size_t i = 0; i < m["legs"].size(); ++i) {
    const json& l = m["legs"][i];
    const json& sl = sm["legs"][i];
    EXPECT_EQ(l["from"], sl["from"]);
    EXPECT_EQ(l["to"], sl["to"]);
    ASSERT_EQ(l["path"].size(), 3 * sl["path"].size());
    ASSERT_EQ(l["times"].size(), sl["path"].size());
    EXPECT_NEAR(l["path"][0].get<double>(), sl["path"][0][0].get<double>(), 1e-5);
    EXPECT_NEAR(l["times"].back().get<double>(), sl["time_s"].get<double>(), 1e-4);
  }
  for (const char* key : {"setup_time_s", "base_travel_time_s", "arm_time_s", "total_time_s"}) {
    EXPECT_EQ(m[key], sm[key]) << key;
  }
  EXPECT_EQ(m["base_to_root"]["position"].size(), 3U);
}

TEST_F(ReportData, CoverageMapFitsTheTargetSurfacesAndCarriesTheSweptFigures) {
  const json& c = data()["coverage_map"];
  const json& sc = solution()["coverage_map"];
  ASSERT_TRUE(c.is_object());
  std::size_t triangles = 0;
  for (const auto& t : scenario_->targets) triangles += t.mesh.size();
  ASSERT_EQ(c["subdivisions"].size(), triangles);
  std::size_t cells = 0;
  for (const auto& n : c["subdivisions"]) cells += n.get<std::size_t>() * n.get<std::size_t>();
  EXPECT_EQ(c["hits"].size(), cells);
  EXPECT_EQ(c["hits"], sc["hits"]);
  EXPECT_EQ(c["footprint"], sc["footprint"]);
  EXPECT_EQ(c["swept_coverage"], solution()["metrics"]["swept_coverage"]);
  EXPECT_EQ(c["overlap"], solution()["metrics"]["overlap"]);
}

TEST_F(ReportData, ACoverageMapOfAnotherSurfaceIsAnErrorNamingTheKey) {
  const auto message = [](const json& doc) -> std::string {
    try {
      io::solutionReportData(doc, "out/solution.json");
    } catch (const ParseError& e) {
      return e.what();
    }
    return "";
  };
  json doc = solution();
  doc["coverage_map"]["subdivisions"].push_back(1);
  EXPECT_NE(message(doc).find("key 'coverage_map.subdivisions': expected one entry per"),
            std::string::npos)
      << message(doc);
  doc = solution();
  doc["coverage_map"]["hits"].erase(doc["coverage_map"]["hits"].begin());
  EXPECT_NE(message(doc).find("key 'coverage_map.hits': expected one entry per cell"),
            std::string::npos)
      << message(doc);
  doc = solution();
  doc["coverage_map"]["hits"][0] = -1;
  EXPECT_NE(message(doc).find("key 'coverage_map.hits[0]': expected a count >= 0"),
            std::string::npos)
      << message(doc);
  doc = solution();
  doc.erase("coverage_map");
  EXPECT_TRUE(io::solutionReportData(doc, "out/solution.json")["coverage_map"].is_null());
}

TEST_F(ReportData, SpeedChartGetsTheStoredTrajectoryOfTheExportReader) {
  io::ReportOptions opt;
  std::vector<std::size_t> waypoints;
  opt.speed_chart = [&](const pipeline::StoredTrajectory& s) {
    waypoints.push_back(s.waypoints.size());
    EXPECT_GT(s.duration_s, 0.0);
    EXPECT_EQ(s.max_velocity.size(), static_cast<Eigen::Index>(model().numPlanning()));
    return json{{"t", {0.0, s.duration_s}}, {"ratio", json::array()}};
  };
  const json d = io::solutionReportData(solution(), "out/solution.json", opt);
  ASSERT_EQ(waypoints.size(), solution()["partial_solutions"].size());
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    EXPECT_EQ(waypoints[k], solution()["partial_solutions"][k]["trajectory"]["waypoints"].size());
    EXPECT_EQ(d["placements"][k]["speed"]["t"].size(), 2U);
  }
  // A bad timing record is an error of the file naming the key, as in `export`.
  json bad = solution();
  bad["partial_solutions"][1]["trajectory"]["timing"]["max_velocity"][0] = -1.0;
  try {
    io::solutionReportData(bad, "out/solution.json", opt);
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "key 'partial_solutions[1].trajectory.timing.max_velocity': expected limits > 0"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(ReportData, RasterProcessPathsAreTheToolFocusOfTheSegments) {
  json doc = solution();
  // Two tool poses: identity, and a quarter turn about x (the tool axis turns with it).
  doc["partial_solutions"][0]["process_segments"] = {
      {{"line", 0},
       {"waypoints", json::array()},
       {"tool_poses",
        {{1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 1.0},
         {0.0, 0.0, 1.0, std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5)}}},
       {"length_m", 1.0}}};
  const json d = io::solutionReportData(doc, "out/solution.json");
  const json& paths = d["placements"][0]["process_paths"];
  ASSERT_EQ(paths.size(), 1U);
  ASSERT_EQ(paths[0].size(), 6U);
  const double s = scenario_->config.task.standoff;
  const Eigen::Vector3d axis = model().tool().axis_T;
  const Eigen::Vector3d turned = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()) * axis;
  const Eigen::Vector3d f0 = Eigen::Vector3d(1, 2, 3) + s * axis;
  const Eigen::Vector3d f1 = Eigen::Vector3d(0, 0, 1) + s * turned;
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(paths[0][k].get<double>(), f0[k], 1e-5);
    EXPECT_NEAR(paths[0][3 + k].get<double>(), f1[k], 1e-5);
  }
  EXPECT_FALSE(d["placements"][1].contains("process_paths"));
  doc["partial_solutions"][0]["process_segments"][0]["tool_poses"][1] = {0.0, 0.0, 1.0};
  try {
    io::solutionReportData(doc, "out/solution.json");
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("partial_solutions[0].process_segments[0].tool_poses[1]"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(ReportData, ChartSeriesOfASingleRun) {
  const json& f7 = data()["charts"]["fig7"];
  const json& parts = solution()["partial_solutions"];
  const auto n = static_cast<double>(solution()["target_points"].size());
  ASSERT_EQ(f7["k"].size(), parts.size());
  EXPECT_TRUE(f7["std"].is_null());
  EXPECT_EQ(f7["runs"], 1);
  for (std::size_t k = 0; k < parts.size(); ++k) {
    EXPECT_EQ(f7["k"][k], k + 1);
    EXPECT_DOUBLE_EQ(f7["mean"][k].get<double>(), parts[k]["covered_total"].get<double>() / n);
  }
  const json& f8 = data()["charts"]["fig8"]["points"];
  ASSERT_EQ(f8.size(), parts.size());
  EXPECT_DOUBLE_EQ(f8.back()[0].get<double>(), parts.back()["elapsed_s"].get<double>());
}

TEST(ReportBase64, Rfc4648Vectors) {
  EXPECT_EQ(io::base64Encode(""), "");
  EXPECT_EQ(io::base64Encode("f"), "Zg==");
  EXPECT_EQ(io::base64Encode("fo"), "Zm8=");
  EXPECT_EQ(io::base64Encode("foo"), "Zm9v");
  EXPECT_EQ(io::base64Encode("foob"), "Zm9vYg==");
  EXPECT_EQ(io::base64Encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(io::base64Encode("foobar"), "Zm9vYmFy");
  EXPECT_EQ(io::base64Encode(std::string("\xff\x00\x80", 3)), "/wCA");
}

}  // namespace
}  // namespace placecover
