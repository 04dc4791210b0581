// Provenance of solution.json (placecover_version, inputs with content hashes and the scenario
// text) and how `placecover report` uses it: the recorded scenario text, `config`, one warning
// per input file changed since the plan, and the fallback for solutions without `inputs`.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "../support/temp_dir.hpp"
#include "placecover/core/error.hpp"
#include "placecover/core/version.hpp"
#include "placecover/io/evaluation.hpp"
#include "placecover/io/report.hpp"
#include "placecover/io/scenario.hpp"
#include "report_test_util.hpp"

namespace placecover {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// FNV-1a 64, written out here as an independent oracle of io::contentHash.
std::string fnv1a64(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ULL;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path sourceDir() { return fs::path(PLACECOVER_SOURCE_DIR); }

void expectFile(const json& entry, const fs::path& expected) {
  const fs::path path = entry.at("path").get<std::string>();
  EXPECT_TRUE(path.is_absolute()) << path;
  EXPECT_EQ(fs::weakly_canonical(path), fs::weakly_canonical(expected));
  const std::string bytes = readFile(expected);
  EXPECT_EQ(entry.at("bytes"), bytes.size());
  EXPECT_EQ(entry.at("hash"), fnv1a64(bytes));
}

TEST(SolutionInputs, ContentHashIsFnv1a64InHex) {
  EXPECT_EQ(io::contentHash(""), "cbf29ce484222325");
  EXPECT_EQ(io::contentHash("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(io::contentHash("foobar"), "85944171f73967e8");
  EXPECT_STREQ(io::kInputHashAlgorithm, "fnv1a64");
  testing::TempDir tmp;
  std::string big(200000, '\0');  // several read chunks
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<char>(i * 7 % 251);
  const auto d = io::digestFile(tmp.write("big.bin", big));
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->bytes, big.size());
  EXPECT_EQ(d->hash, fnv1a64(big));
  EXPECT_FALSE(io::digestFile(tmp.path() / "missing").has_value());
  EXPECT_FALSE(io::digestFile(tmp.path()).has_value());
}

TEST(SolutionInputs, SolutionCarriesVersionHashesAndTheScenarioText) {
  const json& doc = testing::smallSolution();
  EXPECT_EQ(doc["placecover_version"], kVersion);
  EXPECT_EQ(doc["version"], 1);  // the format version is unchanged
  EXPECT_TRUE(doc["config"].contains("algorithm"));
  const json& in = doc["inputs"];
  EXPECT_EQ(in["hash_algorithm"], "fnv1a64");
  const fs::path scenario = testing::smallScenario();
  expectFile(in["scenario"], scenario);
  EXPECT_EQ(in["scenario"]["text"], readFile(scenario));
  expectFile(in["robot_config"], sourceDir() / "robots/humanoid/robot.yaml");
  expectFile(in["urdf"], sourceDir() / "robots/humanoid/humanoid.urdf");
  EXPECT_FALSE(in.contains("srdf"));
  EXPECT_EQ(in["meshes"], json::array());
}

TEST(SolutionInputs, MeshesSrdfAndSummaryInputs) {
  testing::TempDir tmp;
  const std::string stl =
      "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
      "endloop\nendfacet\nendsolid t\n";
  tmp.write("meshes/wall.stl", stl);
  const fs::path robot = sourceDir() / "robots/manlift/robot.yaml";
  const auto file = tmp.write("s/scenario.yaml", "robot: " + robot.string() + R"(
environment:
  - {name: wall, mesh: ../meshes/wall.stl, xyz: [3, 0, 0]}
  - {name: wall2, mesh: ../meshes/wall.stl, xyz: [3, 2, 0]}
targets:
  - {name: t, mesh: ../meshes/wall.stl, xyz: [3, 0, 1]}
placements: {poses: [[0, 0, 0]]}
)");
  const io::Scenario s = io::loadScenario(file);
  const json in = io::inputsToJson(s, true);
  expectFile(in["scenario"], file);
  EXPECT_EQ(in["scenario"]["text"], readFile(file));
  expectFile(in["robot_config"], robot);
  expectFile(in["urdf"], sourceDir() / "robots/manlift/manlift.urdf");
  expectFile(in["srdf"], sourceDir() / "robots/manlift/manlift.srdf");
  ASSERT_EQ(in["meshes"].size(), 1U);  // one file, named three times
  expectFile(in["meshes"][0], tmp.path() / "meshes/wall.stl");
  EXPECT_EQ(in["meshes"][0]["path"], (tmp.path() / "meshes/wall.stl").lexically_normal().string());

  const json summary = io::summaryToJson(s, pipeline::summarize({}, 1.0), "run_000/solution.json");
  EXPECT_EQ(summary["placecover_version"], kVersion);
  EXPECT_EQ(summary["inputs"]["scenario"]["hash"], in["scenario"]["hash"]);
  EXPECT_FALSE(summary["inputs"]["scenario"].contains("text"));
  EXPECT_EQ(summary["inputs"]["meshes"], in["meshes"]);
}

TEST(SolutionInputs, LoadScenarioTextMatchesTheFileAndNamesThePath) {
  const fs::path file = testing::smallScenario();
  const io::Scenario a = io::loadScenario(file);
  const io::Scenario b = io::loadScenarioText(readFile(file), file);
  EXPECT_EQ(b.name, a.name);
  EXPECT_EQ(b.file, a.file);
  EXPECT_EQ(b.robot_file, a.robot_file);
  EXPECT_EQ(b.targets.size(), a.targets.size());
  EXPECT_EQ(b.environment.size(), a.environment.size());
  EXPECT_EQ(b.explicit_poses.size(), a.explicit_poses.size());
  EXPECT_EQ(b.config.algorithm.target_points, a.config.algorithm.target_points);
  EXPECT_EQ(b.config.task.standoff, a.config.task.standoff);
  EXPECT_EQ(b.config.seed, a.config.seed);
  const auto error = [](const std::string& text) {
    try {
      io::loadScenarioText(text, "/somewhere/plan.yaml");
    } catch (const ParseError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("name: [").rfind("/somewhere/plan.yaml: ", 0), 0U) << error("name: [");
  EXPECT_NE(error("robot: r.yaml\n").find("/somewhere/plan.yaml"), std::string::npos);
  EXPECT_NE(error("bogus: 1\n").find("bogus"), std::string::npos);
}

// A copy of small_humanoid (scenario + robot) in a temp folder, planned into out/solution.json.
class EditedInputs : public ::testing::Test {
 protected:
  void SetUp() override {
    testing::smallSolution();  // sets the map cache folder (and fills it)
    for (const char* f : {"robot.yaml", "humanoid.urdf"}) {
      tmp_.write(std::string("robots/humanoid/") + f,
                 readFile(sourceDir() / "robots/humanoid" / f));
    }
    scenario_ = tmp_.write("scenarios/s/scenario.yaml", readFile(testing::smallScenario()));
    const io::PreparedScenario p = io::prepareScenario(io::loadScenario(scenario_), 3);
    const placement::Solution sol = pipeline::plan(p, p.config);
    solution_ = io::solutionToJson(p, sol);
    file_ = tmp_.write("out/solution.json", solution_.dump());
  }
  json report(std::vector<std::string>& warnings, const io::ReportOptions& base = {}) const {
    io::ReportOptions opt = base;
    opt.warn = [&warnings](const std::string& line) { warnings.push_back(line); };
    return io::loadReportData(file_, opt);
  }
  void edit(const fs::path& p, const std::string& from, const std::string& to) const {
    std::string text = readFile(p);
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    std::ofstream(p, std::ios::binary) << text;
  }
  testing::TempDir tmp_;
  fs::path scenario_, file_;
  json solution_;
};

TEST_F(EditedInputs, UnchangedInputsGiveNoWarning) {
  std::vector<std::string> warnings;
  const json data = report(warnings);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  EXPECT_EQ(data["target_surfaces"][0]["name"], "table_top");
}

TEST_F(EditedInputs, EditedScenarioKeepsThePlannedScenarioAndWarns) {
  std::vector<std::string> none;
  const json before = report(none);
  ASSERT_TRUE(none.empty());
  edit(scenario_, "name: table_top", "name: renamed_top");
  edit(scenario_, "target_points: 60", "target_points: 30");
  edit(scenario_, "coverage_radius: 0.1", "coverage_radius: 0.3");
  edit(tmp_.path() / "robots/humanoid/robot.yaml", "urdf:", "# edited after the plan\nurdf:");
  std::vector<std::string> warnings;
  const json after = report(warnings);
  EXPECT_EQ(after, before);  // the report rebuilds the scenario as planned
  EXPECT_EQ(after["target_surfaces"][0]["name"], "table_top");
  EXPECT_DOUBLE_EQ(after["task"]["coverage_radius"].get<double>(), 0.1);
  ASSERT_EQ(warnings.size(), 2U);
  const std::string old_hash = solution_["inputs"]["scenario"]["hash"];
  const std::string new_hash = io::contentHash(readFile(scenario_));
  EXPECT_EQ(warnings[0], "warning: " + scenario_.string() +
                             " changed since the plan (recorded hash " + old_hash + ", now " +
                             new_hash + "); the report uses the plan's scenario text");
  EXPECT_EQ(warnings[1].rfind("warning: " + (tmp_.path() / "robots/humanoid/robot.yaml").string() +
                                  " changed since the plan (recorded hash " +
                                  solution_["inputs"]["robot_config"]["hash"].get<std::string>(),
                              0),
            0U)
      << warnings[1];
  EXPECT_NE(warnings[1].find("; the report uses the plan's scenario text but the current robot "
                             "files"),
            std::string::npos);
  for (const auto& w : warnings) EXPECT_EQ(w.find('\n'), std::string::npos);

  // --scenario reads the edited file from disk instead (and says so).
  warnings.clear();
  io::ReportOptions opt;
  opt.scenario = scenario_;
  const json edited = report(warnings, opt);
  EXPECT_EQ(edited["target_surfaces"][0]["name"], "renamed_top");
  ASSERT_EQ(warnings.size(), 2U);
  EXPECT_NE(warnings[0].find("differs from the plan's scenario"), std::string::npos);
  EXPECT_NE(warnings[1].find("the report uses the current robot files"), std::string::npos);
}

TEST_F(EditedInputs, MissingScenarioFileUsesTheRecordedText) {
  fs::remove(scenario_);
  std::vector<std::string> warnings;
  const json data = report(warnings);
  EXPECT_EQ(data["scenario"]["name"], "small_humanoid");
  EXPECT_FALSE(data["placements"].empty());
  ASSERT_EQ(warnings.size(), 1U);
  EXPECT_EQ(warnings[0], "warning: " + scenario_.string() + " is missing (recorded hash " +
                             solution_["inputs"]["scenario"]["hash"].get<std::string>() +
                             "); the report uses the plan's scenario text");
}

TEST_F(EditedInputs, OldSolutionWithoutInputsReadsTheScenarioFile) {
  json old = solution_;
  old.erase("inputs");
  old.erase("placecover_version");
  std::vector<std::string> none;
  const json with_inputs = report(none);
  file_ = tmp_.write("out/old.json", old.dump());
  const json plain = report(none);
  EXPECT_TRUE(none.empty());
  EXPECT_EQ(plain["placements"], with_inputs["placements"]);
  EXPECT_EQ(plain["targets"], with_inputs["targets"]);
  // Without recorded text the report shows the scenario as it is now, silently (today's
  // behaviour), and needs the file.
  edit(scenario_, "name: table_top", "name: renamed_top");
  EXPECT_EQ(report(none)["target_surfaces"][0]["name"], "renamed_top");
  EXPECT_TRUE(none.empty());
  fs::remove(scenario_);
  try {
    report(none);
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("not found (pass --scenario FILE)"), std::string::npos);
  }
}

TEST_F(EditedInputs, TaskSettingsComeFromConfig) {
  json doc = solution_;
  doc["config"]["task"]["standoff"] = 0.0;
  std::vector<std::string> warnings;
  io::ReportOptions opt;
  opt.warn = [&warnings](const std::string& line) { warnings.push_back(line); };
  const json a = io::solutionReportData(solution_, file_, opt);
  const json b = io::solutionReportData(doc, file_, opt);
  EXPECT_DOUBLE_EQ(a["task"]["standoff"].get<double>(), 0.05);
  EXPECT_DOUBLE_EQ(b["task"]["standoff"].get<double>(), 0.0);
  EXPECT_NE(a["placements"][0]["focus_path"], b["placements"][0]["focus_path"]);
  EXPECT_TRUE(warnings.empty());
}

}  // namespace
}  // namespace placecover
