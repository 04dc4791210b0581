// Inputs and outputs of the report: bad solution files, evaluation summaries, embedded robot
// meshes, the HTML page and the atomic write.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "../support/temp_dir.hpp"
#include "placecover/core/error.hpp"
#include "placecover/io/report.hpp"
#include "report_test_util.hpp"

namespace placecover {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

std::string errorOf(const json& doc) {
  try {
    io::solutionReportData(doc, "s.json");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ReportInput, BadSolutionDocumentsNameFileAndKey) {
  json a = testing::smallSolution();
  a["metrics"].erase("coverage");
  EXPECT_EQ(errorOf(a), "s.json: missing key 'metrics.coverage'");
  json b = testing::smallSolution();
  b["format"] = "something";
  EXPECT_EQ(errorOf(b), "s.json: key 'format': expected \"placecover-solution\"");
  json c = testing::smallSolution();
  c["joint_names"][0] = "nope";
  EXPECT_NE(errorOf(c).find("key 'joint_names': do not match the planning joints"),
            std::string::npos);
  json d = testing::smallSolution();
  d["partial_solutions"][0]["covered_points"][0] = 100000;
  EXPECT_EQ(errorOf(d), "s.json: key 'partial_solutions[0].covered_points[0]': no such target");
  json e = testing::smallSolution();
  e["partial_solutions"][0]["trajectory"]["waypoints"][1] = {0.0};
  EXPECT_NE(errorOf(e).find("waypoints[1]': expected"), std::string::npos);
  json f = testing::smallSolution();
  f["scenario"]["file"] = "/nonexistent/scenario.yaml";
  f.erase("inputs");  // a solution from before `inputs` (with it, the recorded path is tried)
  EXPECT_NE(errorOf(f).find("scenario file '/nonexistent/scenario.yaml' not found"),
            std::string::npos);
  json g = testing::smallSolution();
  g["target_points"][0]["p"] = "x";
  EXPECT_EQ(errorOf(g), "s.json: key 'target_points[0].p': expected an array");
  json h = testing::smallSolution();
  h["candidate_poses"]["columns"] = {"x", "y"};
  EXPECT_NE(errorOf(h).find("has no column 'yaw'"), std::string::npos);
}

TEST(ReportInput, MissingMalformedAndUnknownFiles) {
  testing::TempDir tmp;
  const auto check = [](const fs::path& p, const std::string& what) {
    try {
      io::loadReportData(p);
      ADD_FAILURE() << "no error for " << p;
    } catch (const ParseError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(p.string() + ": ", 0), 0U) << msg;
      EXPECT_NE(msg.find(what), std::string::npos) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
  };
  check(tmp.path() / "missing.json", "cannot open file");
  check(tmp.write("bad.json", "{\"format\": \n"), "malformed JSON");
  check(tmp.write("other.json", R"({"format": "csv"})"),
        R"(expected "placecover-solution" or "placecover-evaluation", got "csv")");
  check(tmp.write("list.json", "[1, 2]"), "expected an object");
  check(tmp.path(), "not a regular file (a directory)");
  // Found by fuzz/report_fuzzer: a number nlohmann::json cannot hold escaped as exit 3.
  check(tmp.write("huge.json", R"({"format": 1e4000})"), "malformed JSON");
}

TEST(ReportInput, RelativeScenarioFileResolvesAgainstTheSolutionFolder) {
  testing::TempDir tmp;
  json doc = testing::smallSolution();
  const fs::path rel = fs::relative(testing::smallScenario(), tmp.path() / "out");
  doc["scenario"]["file"] = rel.string();
  const auto file = tmp.write("out/solution.json", doc.dump());
  EXPECT_EQ(io::loadReportData(file)["scenario"]["name"], "small_humanoid");
  io::ReportOptions opt;
  opt.scenario = testing::smallScenario();
  doc["scenario"]["file"] = "gone.yaml";
  EXPECT_EQ(io::solutionReportData(doc, file, opt)["kind"], "solution");
}

TEST(ReportInput, EvaluationSummaryGivesBandsScatterAndTheRunSolution) {
  testing::TempDir tmp;
  tmp.write("eval/run_000/solution.json", testing::smallSolution().dump());
  const json summary = {
      {"format", "placecover-evaluation"},
      {"version", 1},
      {"runs", 3},
      {"scenario", testing::smallSolution()["scenario"]},
      {"metrics",
       {{"coverage", {{"mean", 0.5}, {"std", 0.1}}}, {"guards", {{"mean", 6}, {"std", 1}}}}},
      {"fig7", {{"k", {1, 2}}, {"mean", {0.3, 0.5}}, {"std", {0.05, 0.1}}}},
      {"fig8", {{"points", {{0.01, 0.3}, {0.02, 0.5}, {0.015, 0.4}}}}},
      {"solution", "run_000/solution.json"}};
  const auto file = tmp.write("eval/summary.json", summary.dump());
  const json d = io::loadReportData(file);
  EXPECT_EQ(d["kind"], "evaluation");
  EXPECT_EQ(d["evaluation"]["runs"], 3);
  EXPECT_DOUBLE_EQ(d["evaluation"]["metrics"]["coverage"]["std"].get<double>(), 0.1);
  EXPECT_EQ(d["charts"]["fig7"]["std"].size(), 2U);
  EXPECT_EQ(d["charts"]["fig7"]["runs"], 3);
  EXPECT_EQ(d["charts"]["fig8"]["points"].size(), 3U);
  EXPECT_TRUE(d["charts"]["run"]["fig7"]["std"].is_null());
  EXPECT_FALSE(d["placements"].empty());

  json bad = summary;
  bad["fig7"]["std"] = {0.1};
  const auto bad_file = tmp.write("eval/bad.json", bad.dump());
  EXPECT_THROW(io::loadReportData(bad_file), ParseError);
  bad = summary;
  bad["solution"] = "run_009/solution.json";
  try {
    io::loadReportData(tmp.write("eval/bad2.json", bad.dump()));
    ADD_FAILURE();
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("run_009/solution.json: cannot open file"),
              std::string::npos);
  }
}

TEST(ReportRobot, VisualMeshesAreInlinedAndRenamed) {
  testing::TempDir tmp;
  const std::string stl =
      "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0.1 0 0\nvertex 0 0.1 0\n"
      "endloop\nendfacet\nendsolid t\n";
  tmp.write("robot/meshes/body.stl", stl);
  tmp.write("robot/arm.urdf", R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base"><visual><geometry><mesh filename="meshes/body.stl"/></geometry></visual>
    <collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link>
  <link name="tip"><visual><geometry><mesh filename="package://robot/meshes/body.stl" scale="2 2 2"/></geometry></visual></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="tip"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
)");
  tmp.write("robot/robot.yaml", R"(urdf: arm.urdf
package_roots: [..]
base_link: base
tool: {link: tip}
planning_joints: [j1]
transport: {j1: 0.0}
support_polygon: [[-1, -1], [1, -1], [1, 1], [-1, 1]]
)");
  const auto scenario = tmp.write("scenario.yaml", R"(name: arm_test
robot: robot/robot.yaml
targets: [{name: t, rectangle: {size: [0.2, 0.2]}, xyz: [0.5, 0, 0.3]}]
placements: {poses: [[0, 0, 0]]}
)");
  json doc = testing::smallSolution();
  doc.erase("inputs");  // hand-made: the arm scenario is read from its file
  doc["scenario"]["file"] = scenario.string();
  doc["joint_names"] = {"j1"};
  doc["partial_solutions"] = json::array();
  doc.erase("mission");  // the humanoid's mission: no placement of the arm
  const json d = io::solutionReportData(doc, tmp.path() / "solution.json");
  const json& meshes = d["robot"]["meshes"];
  ASSERT_EQ(meshes.size(), 1U);  // one file, referenced twice
  EXPECT_EQ(meshes["mesh-0.stl"], io::base64Encode(stl));
  const std::string urdf = d["robot"]["urdf"];
  EXPECT_EQ(urdf.find("meshes/body.stl"), std::string::npos);
  EXPECT_NE(urdf.find("filename=\"mesh-0.stl\" scale=\"2 2 2\""), std::string::npos);
  EXPECT_EQ(d["robot"]["joint_names"], json({"j1"}));
}

TEST(ReportHtml, InlinesDataAndBundleWithoutBreakingTheScriptTags) {
  const json data = {{"scenario", {{"name", "a<b"}}}, {"urdf", "<robot></script><x/>"}};
  const std::string html = io::renderReportHtml(data, "var s = \"</script>\"; run();");
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0U);
  EXPECT_NE(html.find("<title>placecover report: a&lt;b</title>"), std::string::npos);
  const std::string open = R"(<script id="placecover-data" type="application/json">)";
  const auto a = html.find(open) + open.size();
  const auto b = html.find("</script>", a);
  EXPECT_EQ(json::parse(html.substr(a, b - a)), data);
  EXPECT_NE(html.find("var s = \"<\\/script>\"; run();"), std::string::npos);
  std::size_t closes = 0;
  for (auto p = html.find("</script"); p != std::string::npos; p = html.find("</script", p + 1)) {
    ++closes;
  }
  EXPECT_EQ(closes, 2U);
  EXPECT_EQ(html.find("src="), std::string::npos);
  EXPECT_EQ(html.find("href="), std::string::npos);
}

TEST(ReportWrite, WritesAtomicallyAndNeedsTheBundle) {
  testing::TempDir tmp;
  const auto solution = tmp.write("out/solution.json", testing::smallSolution().dump());
  const auto bundle = tmp.write("bundle.js", "window.ok = 1;");
  const auto out = tmp.path() / "out/report.html";
  try {
    io::writeReport(solution, out, tmp.path() / "missing.js");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("scripts/setup.sh"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_THROW(io::writeReport(tmp.write("bad.json", "{"), out, bundle), ParseError);
  EXPECT_FALSE(fs::exists(out));
  io::writeReport(solution, out, bundle);
  std::ifstream in(out);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_NE(s.str().find("window.ok = 1;"), std::string::npos);
  EXPECT_NE(s.str().find("\"placecover-report\""), std::string::npos);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(tmp.path() / "out")) ++files;
  EXPECT_EQ(files, 2U);  // solution.json and report.html, no temp file left
}

}  // namespace
}  // namespace placecover
