// The pipeline layer: strategy registry, settings table, config JSON, and plan() on a Problem
// built from plain data (no files) against the CLI's path through io.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "placecover/core/error.hpp"
#include "placecover/io/config_json.hpp"
#include "placecover/io/scenario_run.hpp"
#include "placecover/pipeline/bound.hpp"
#include "placecover/pipeline/problem.hpp"
#include "placecover/pipeline/registry.hpp"
#include "placecover/pipeline/settings.hpp"
#include "placecover/placement/verified_planner.hpp"

namespace placecover::pipeline {
namespace {

std::filesystem::path smallScenario() {
  return std::filesystem::path(PLACECOVER_SOURCE_DIR) / "scenarios/small_humanoid/scenario.yaml";
}

void useTestCache() {
  const auto cache = std::filesystem::temp_directory_path() / "placecover-test-cache";
  ::setenv("PLACECOVER_CACHE_DIR", cache.c_str(), 0);
}

TEST(Registry, ListsEveryKindWithAFactoryForEachStrategy) {
  EXPECT_EQ(strategyNames("guards"), (std::vector<std::string>{"random"}));
  EXPECT_EQ(strategyNames("edges"), (std::vector<std::string>{"birrt_eager", "birrt_lazy"}));
  EXPECT_EQ(strategyNames("tour"), (std::vector<std::string>{"mst", "exact_2opt", "mst_2opt"}));
  EXPECT_EQ(strategyNames("selector"), (std::vector<std::string>{"greedy", "lazy", "ilp"}));
  for (const StrategyInfo& s : strategies()) {
    EXPECT_FALSE(s.description.empty()) << s.name;
    EXPECT_EQ(s.guards != nullptr, s.kind == "guards") << s.name;
    EXPECT_EQ(s.edges != nullptr, s.kind == "edges") << s.name;
    EXPECT_EQ(s.tour != nullptr, s.kind == "tour") << s.name;
    EXPECT_EQ(s.relation != nullptr, s.kind == "relation") << s.name;
    EXPECT_EQ(s.selector != nullptr, s.kind == "selector") << s.name;
    EXPECT_EQ(s.improve != nullptr, s.kind == "improve") << s.name;
  }
}

TEST(Registry, UnknownNamesListTheRegisteredOnes) {
  try {
    findStrategy("tour", "concorde");
    FAIL() << "no throw";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "unknown tour 'concorde' (expected mst | exact_2opt | mst_2opt)");
  }
}

TEST(Registry, MakesThePiecesTheConfigNames) {
  PlannerConfig c;
  for (const std::string& tour : strategyNames("tour")) {
    c.algorithm.tour = tour;
    const auto planners = makePlanners(c);
    EXPECT_TRUE(planners.guards && planners.edges && planners.strategy && planners.tour) << tour;
  }
  c.algorithm.tour = "nope";
  EXPECT_THROW(makePlanners(c), InvalidArgument);
}

TEST(Settings, PathsAreUniqueAndDefaultsPassTheirOwnChecks) {
  PlannerConfig c;
  std::set<std::string> paths;
  for (const SettingRow* r : allSettings()) {
    EXPECT_TRUE(paths.insert(std::string(r->path)).second) << r->path;
  }
  EXPECT_TRUE(paths.count("algorithm.n_guards") && paths.count("reachability.samples") &&
              paths.count("task.clearance") && paths.count("seed") &&
              paths.count("algorithm.verify_ik_attempts") &&
              paths.count("algorithm.ilp_time_limit"));
  EXPECT_EQ(checkConfig(c).key, "");
  PlannerConfig paper;
  applyMode(paper, "paper");
  EXPECT_EQ(checkConfig(paper).key, "");
  EXPECT_EQ(paper.task.clearance, 0.0);
  EXPECT_EQ(paper.algorithm.tour, "mst");
}

// Each row binds its own member: no two rows write the same one.
TEST(Settings, EveryRowBindsADistinctMember) {
  PlannerConfig c;
  std::set<const void*> members;
  for (const SettingRow* r : allSettings()) {
    const void* member = std::visit([](auto* p) -> const void* { return p; }, r->ref(c));
    EXPECT_TRUE(members.insert(member).second) << r->path;
  }
}

// Every number has a finite documented range (docs/limits.md) that its defaults lie in.
TEST(Settings, EveryNumberHasAFiniteRangeHoldingItsDefaults) {
  for (const SettingRow* r : allSettings()) {
    if (!r->numeric()) continue;
    EXPECT_TRUE(std::isfinite(r->range.min) && std::isfinite(r->range.max)) << r->path;
    PlannerConfig best;
    PlannerConfig paper;
    applyMode(paper, "paper");
    EXPECT_EQ(checkValue(*r, r->ref(best)), "") << r->path;
    EXPECT_EQ(checkValue(*r, r->ref(paper)), "") << r->path;
  }
}

// The per-mode defaults of the rows are what PlannerConfig() and applyMode() set.
TEST(Settings, ModeDefaultsComeFromTheRows) {
  PlannerConfig best;
  PlannerConfig paper;
  applyMode(paper, "paper");
  for (const SettingRow* r : allSettings()) {
    EXPECT_EQ(valueText(r->ref(best)), valueText(r->best)) << r->path;
    EXPECT_EQ(valueText(r->ref(paper)), valueText(r->paper)) << r->path;
    if (r->mode == ModeRule::kNone) {
      EXPECT_EQ(valueText(r->best), valueText(r->paper)) << r->path;
    }
  }
  // A mode change keeps a given clearance (ModeRule::kSetsUnlessGiven), not a given tour.
  PlannerConfig c;
  c.task.clearance = 0.03;
  c.algorithm.tour = "mst_2opt";
  applyMode(c, "paper", {"task.clearance", "algorithm.tour"});
  EXPECT_EQ(c.task.clearance, 0.03);
  EXPECT_EQ(c.algorithm.tour, "mst");
  c.algorithm.orientation_aware = true;
  applyMode(c, "paper");
  EXPECT_EQ(c.algorithm.relation, "map_oriented");
  EXPECT_EQ(c.task.clearance, 0.0);
}

// A strategy declares its own rows (strategies.def: PLACECOVER_SETTINGS); rows two strategies
// share are one row, and `plan --list` lists them under each strategy.
TEST(Settings, StrategiesDeclareTheirOwnRows) {
  const auto rowsOf = [](std::string_view kind, std::string_view name) {
    std::set<std::string> paths;
    for (const SettingRow& r : findStrategy(kind, name).settings) paths.emplace(r.path);
    return paths;
  };
  EXPECT_EQ(rowsOf("relation", "verified"),
            (std::set<std::string>{"algorithm.reach_dilation", "algorithm.verify_ik_attempts",
                                   "algorithm.verify_slack", "algorithm.verify_slack_disc",
                                   "algorithm.verify_quick_reject"}));
  EXPECT_EQ(rowsOf("selector", "ilp"), std::set<std::string>{"algorithm.ilp_time_limit"});
  EXPECT_EQ(rowsOf("improve", "ilp"), std::set<std::string>{"algorithm.ilp_time_limit"});
  EXPECT_EQ(rowsOf("edges", "birrt_lazy"), rowsOf("edges", "birrt_eager"));
  EXPECT_EQ(rowsOf("edges", "birrt_lazy").count("algorithm.edge_time_limit"), 1U);
  EXPECT_EQ(
      rowsOf("guards", "random"),
      (std::set<std::string>{"algorithm.n_guards", "algorithm.f_max", "algorithm.guard_align"}));
  EXPECT_TRUE(rowsOf("tour", "mst").empty());
  for (const SettingRow& r : coreSettings()) EXPECT_NE(r.path, "algorithm.edge_time_limit");
  const std::vector<std::string> keys = sectionKeys("algorithm");
  EXPECT_EQ(keys.size(), std::set<std::string>(keys.begin(), keys.end()).size());
  EXPECT_EQ(unknownSetting("n_guards"),
            "unknown setting 'n_guards' (did you mean 'algorithm.n_guards'?)");
}

// A reader of plain key -> text values, as the YAML, JSON and Python readers are of theirs.
class TextSettings final : public SettingReader {
 public:
  explicit TextSettings(std::map<std::string, std::string> values) : values_(std::move(values)) {}
  bool has(const SettingRow& row) const override { return values_.count(std::string(row.path)); }
  void read(const SettingRow& row, const SettingRef& ref) override {
    const std::string& v = values_.at(std::string(row.path));
    std::visit(
        [&](auto* p) {
          using T = std::remove_pointer_t<decltype(p)>;
          if constexpr (std::is_same_v<T, std::string>) {
            *p = v;
          } else if constexpr (std::is_same_v<T, bool>) {
            *p = v == "true";
          } else if constexpr (std::is_same_v<T, NameList>) {
            *p = std::vector<std::string>{v};
          } else {
            *p = static_cast<T>(std::stod(v));
          }
        },
        ref);
  }
  [[noreturn]] void fail(std::string_view path, const std::string& what) const override {
    throw InvalidArgument(std::string(path) + ": " + what);
  }

 private:
  std::map<std::string, std::string> values_;
};

// Adding a setting is one row: a fake table with one more row (here bound to an existing member
// under a new key) is read, range-checked, listed and given like the real ones.
TEST(Settings, AddingASettingIsOneRow) {
  static constexpr SettingRow kExtra =
      number("algorithm.demo_budget", "s", PLACECOVER_FIELD(algorithm.ilp_time_limit), 2.0,
             aboveUpTo(0, 60, true), "a demo setting");
  std::vector<const SettingRow*> table = allSettings();
  table.push_back(&kExtra);
  PlannerConfig c;
  GivenKeys given;
  TextSettings ok(std::map<std::string, std::string>{{"algorithm.demo_budget", "30"},
                                                     {"algorithm.mode", "paper"}});
  applySettings(c, ok, given, table);
  EXPECT_EQ(c.algorithm.ilp_time_limit, 30.0);
  EXPECT_EQ(c.algorithm.tour, "mst");  // the mode's defaults first
  EXPECT_TRUE(given.count("algorithm.demo_budget") && given.count("algorithm.mode"));
  EXPECT_EQ(rangeText(kExtra), "(0, 60]");
  EXPECT_EQ(valueText(kExtra.best), "2");
  TextSettings bad(std::map<std::string, std::string>{{"algorithm.demo_budget", "61"}});
  try {
    applySettings(c, bad, given, table);
    FAIL() << "no throw";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(),
                 "algorithm.demo_budget: must be in (0, 60] (docs/limits.md), got 61.000000");
  }
}

// docs/scenario-format.md's settings table is the rows (settingsMarkdown(), printed here when
// they differ: paste it between the markers).
TEST(Settings, TheDocTableIsTheRows) {
  std::ifstream in(std::filesystem::path(PLACECOVER_SOURCE_DIR) / "docs/scenario-format.md");
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  const std::string begin =
      "<!-- settings table: generated from the rows (TheDocTableIsTheRows) -->\n";
  const std::string end = "<!-- end of the settings table -->";
  const std::size_t b = doc.find(begin);
  const std::size_t e = doc.find(end);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  const std::string table = doc.substr(b + begin.size(), e - b - begin.size());
  EXPECT_EQ(table, settingsMarkdown()) << "expected:\n" << settingsMarkdown();
}

TEST(Settings, ChecksRangesNamesAndRules) {
  PlannerConfig c;
  c.algorithm.lambda = 1.0;
  EXPECT_EQ(checkConfig(c).key, "algorithm.lambda");
  EXPECT_EQ(checkConfig(c).what, "must be in [0, 1)");
  c = {};
  c.algorithm.edges = "prm";
  EXPECT_EQ(checkConfig(c).what, "unknown name 'prm' (expected birrt_eager | birrt_lazy)");
  c = {};
  c.algorithm.relation = "map";
  EXPECT_EQ(checkConfig(c).key, "algorithm.selector");
  c = {};
  applyMode(c, "paper");
  c.algorithm.tour = "exact_2opt";
  EXPECT_EQ(checkConfig(c).key, "algorithm.mode");
  EXPECT_THROW(validateConfig(c), InvalidArgument);
}

TEST(ConfigJson, RoundTripsEverySetting) {
  PlannerConfig c;
  applyMode(c, "best");
  c.seed = 42;
  c.task.coverage_radius = 0.07;
  c.algorithm.n_guards = 3;
  c.algorithm.tour = "mst_2opt";
  c.algorithm.prune_guards = false;
  c.algorithm.edge_max_samples = 123;
  c.map.resolution = 0.02;
  const nlohmann::json doc = io::plannerConfigToJson(c);
  EXPECT_EQ(doc["algorithm"]["tour"], "mst_2opt");
  EXPECT_EQ(doc["reachability"]["resolution"], 0.02);
  PlannerConfig back;
  io::plannerConfigFromJson(doc, back, "doc");
  EXPECT_EQ(io::plannerConfigToJson(back), doc);
  PlannerConfig copy = c;
  for (const SettingRow* r : allSettings()) {
    EXPECT_EQ(valueText(r->ref(copy)), valueText(r->ref(back))) << r->path;
  }
}

TEST(ConfigJson, ModeFirstThenTheGivenKeys) {
  PlannerConfig c;
  io::plannerConfigFromJson({{"algorithm", {{"mode", "paper"}, {"n_guards", 4}}}}, c, "d");
  EXPECT_EQ(c.algorithm.selector, "greedy");
  EXPECT_EQ(c.algorithm.n_guards, 4);
  EXPECT_EQ(c.task.clearance, 0.0);
  PlannerConfig k;
  io::plannerConfigFromJson({{"algorithm", {{"mode", "paper"}}}, {"task", {{"clearance", 0.02}}}},
                            k, "d");
  EXPECT_EQ(k.task.clearance, 0.02);
}

TEST(ConfigJson, RejectsUnknownKeysWrongTypesAndBrokenRules) {
  const auto message = [](const nlohmann::json& doc) {
    PlannerConfig c;
    try {
      io::plannerConfigFromJson(doc, c, "cfg.json");
    } catch (const ParseError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({{"algorithm", {{"n_gards", 3}}}}),
            "cfg.json: key 'algorithm.n_gards': unknown setting");
  EXPECT_EQ(message({{"algorithm", {{"n_guards", "3"}}}}),
            "cfg.json: key 'algorithm.n_guards': expected an integer");
  EXPECT_EQ(message({{"task", {{"coverage_radius", -1.0}}}}),
            "cfg.json: key 'task.coverage_radius': must be in (0, 10] (docs/limits.md), got "
            "-1.000000");
  EXPECT_EQ(message({{"seed", -3}}), "cfg.json: key 'seed': expected an integer >= 0");
  EXPECT_EQ(message({{"algorithm", {{"relation", "map"}}}}),
            "cfg.json: key 'algorithm.selector': lazy needs relation verified, got map");
  EXPECT_EQ(message({{"bogus", 1}}), "cfg.json: key 'bogus': unknown setting");
  // The fuzz findings of issue 22: accepted before, refused by the rows' ranges now.
  EXPECT_EQ(message({{"task", {{"coverage_radius", 1e30}}}}),
            "cfg.json: key 'task.coverage_radius': must be in (0, 10] (docs/limits.md), got 1e+30");
  EXPECT_EQ(message({{"task", {{"standoff", 1e30}}}}),
            "cfg.json: key 'task.standoff': must be in [0, 10] (docs/limits.md), got 1e+30");
  EXPECT_EQ(message({{"reachability", {{"resolution", 1e30}}}}),
            "cfg.json: key 'reachability.resolution': must be in [0.001, 10] (docs/limits.md), "
            "got 1e+30");
  EXPECT_EQ(message({{"algorithm", {{"edge_time_limit", 1e30}}}}),
            "cfg.json: key 'algorithm.edge_time_limit': must be in (0, 3600] (docs/limits.md), got "
            "1e+30");
  EXPECT_EQ(message({{"algorithm", {{"simplification_steps", 2147483647}}}}),
            "cfg.json: key 'algorithm.simplification_steps': must be in [0, 1000000] "
            "(docs/limits.md), got 2147483647");
  EXPECT_EQ(message({{"algorithm", {{"mode", "paper"}, {"orientation_aware", true}}}}),
            "no error");  // orientation_aware is read before the mode's relation is chosen
  // path_cost: mode best may tour by time, mode paper by tool path length only.
  EXPECT_EQ(message({{"algorithm", {{"path_cost", "time"}}}}), "no error");
  EXPECT_EQ(message({{"algorithm", {{"mode", "paper"}, {"path_cost", "time"}}}}),
            "cfg.json: key 'algorithm.path_cost': mode paper tours by tool path length (length)");
  EXPECT_EQ(message({{"algorithm", {{"path_cost", "speed"}}}}),
            "cfg.json: key 'algorithm.path_cost': unknown name 'speed' (expected length | time)");
  EXPECT_EQ(message({{"algorithm", {{"guard_pass", "fly"}}}}),
            "cfg.json: key 'algorithm.guard_pass': unknown name 'fly' (expected stop | blend)");
}

// A Problem from plain data (the robot, meshes, points and poses the scenario file describes)
// plans the same solution as the CLI's path through io, in both modes.
TEST(Plan, ProblemFromPlainDataPlansWhatTheScenarioPlans) {
  useTestCache();
  for (const std::string mode : {"paper", "best"}) {
    io::Scenario scenario = io::loadScenario(smallScenario());
    pipeline::applyMode(scenario.config, mode, scenario.given);
    const io::PreparedScenario prepared = io::prepareScenario(scenario, 5);
    const placement::Solution via_io = plan(prepared, prepared.config);

    geometry::TriangleMesh surface;
    for (const auto& t : scenario.targets) surface.append(t.mesh);
    Problem problem;
    problem.robot = scenario.robot;
    problem.environment = scenario.environment;
    problem.targets = sampleTargets(surface, scenario.config.algorithm.target_points, 5);
    problem.poses = scenario.explicit_poses;
    const auto grid = placement::gridPoses(scenario.regions);
    problem.poses.insert(problem.poses.end(), grid.begin(), grid.end());
    problem.map = prepared.map;
    PlannerConfig config = scenario.config;
    config.seed = 5;
    int reported = 0;
    placement::CombinedProgress progress = [&](const placement::Solution&) { ++reported; };
    const placement::Solution direct = plan(prepare(problem, config), config, progress);

    EXPECT_EQ(direct.partials.size(), via_io.partials.size()) << mode;
    EXPECT_EQ(direct.covered, via_io.covered) << mode;
    EXPECT_DOUBLE_EQ(direct.pathLength(), via_io.pathLength()) << mode;
    EXPECT_EQ(reported, static_cast<int>(direct.partials.size())) << mode;
    EXPECT_GT(direct.covered.size(), 0U) << mode;
  }
}

TEST(Plan, RejectsABadConfigAndAnIncompleteProblem) {
  useTestCache();
  const io::PreparedScenario prepared = io::prepareScenario(io::loadScenario(smallScenario()), 1);
  PlannerConfig config = prepared.scenario.config;
  config.algorithm.selector = "random";
  EXPECT_THROW(plan(prepared, config), InvalidArgument);
  Problem empty;
  empty.robot = prepared.scenario.robot;
  empty.poses = prepared.G;
  EXPECT_THROW(prepare(empty, config), InvalidArgument);
}

// Every kind is built by a registry factory: a name that is not registered is an error in
// validation, in makeRelation and in the verified planner's settings, never a default.
TEST(Registry, UnregisteredNamesOfEveryKindAreErrors) {
  for (const char* kind : {"guards", "edges", "tour", "relation", "selector", "improve"}) {
    EXPECT_FALSE(strategyNames(kind).empty()) << kind;
    EXPECT_THROW(findStrategy(kind, "nope"), InvalidArgument) << kind;
  }
  PlannerConfig c;
  c.algorithm.selector = "nope";
  EXPECT_THROW(verifiedPlanSettings(c), InvalidArgument);
  EXPECT_THROW(validateConfig(c), InvalidArgument);
  c = PlannerConfig{};
  c.algorithm.improve = "nope";
  EXPECT_THROW(verifiedPlanSettings(c), InvalidArgument);
  c = PlannerConfig{};
  c.algorithm.relation = "nope";
  EXPECT_THROW(makeRelation(c), InvalidArgument);
}

// Each registered selector and improve step names its own kind (the solution reports the name
// it ran with), so none runs as another.
TEST(Registry, SelectorAndImproveFactoriesNameWhatTheyBuild) {
  PlannerConfig c;
  for (const std::string& name : strategyNames("selector")) {
    c.algorithm.selector = name;
    EXPECT_EQ(placement::toString(verifiedPlanSettings(c).selector), name);
  }
  for (const std::string& name : strategyNames("improve")) {
    c.algorithm.improve = name;
    EXPECT_EQ(placement::toString(verifiedPlanSettings(c).improve), name);
  }
  for (const std::string& name : strategyNames("relation")) {
    c.algorithm.relation = name;
    EXPECT_NE(makeRelation(c), nullptr) << name;
  }
}

// The verified relation's IK wraps continuous joints as the guard sampler's does
// (algorithm.continuous_joints: wrap steps across +-pi instead of stopping there), and the
// relation's cache key tells the two apart.
TEST(Registry, VerifiedRelationIkWrapsContinuousJointsWithTheSetting) {
  PlannerConfig c;
  ASSERT_EQ(c.algorithm.continuous_joints, "wrap");
  EXPECT_TRUE(verifiedPlanSettings(c).verify.ik.wrap_continuous);
  const std::uint64_t wrap_key = relationSettingsKey(c);
  c.algorithm.continuous_joints = "bounded";
  EXPECT_FALSE(verifiedPlanSettings(c).verify.ik.wrap_continuous);
  EXPECT_NE(relationSettingsKey(c), wrap_key);
  ASSERT_NE(findSetting("algorithm.continuous_joints"), nullptr);
  EXPECT_TRUE(affectsRelation(*findSetting("algorithm.continuous_joints")));
}

// A map the user gives is checked in pipeline::prepare (the CLI's and Python's one path): it
// must match the robot, its allowed-collision pairs, the map version and every reachability
// setting given explicitly.
TEST(Prepare, ChecksAGivenMapAgainstTheGivenReachabilitySettings) {
  useTestCache();
  const io::PreparedScenario prepared = io::prepareScenario(io::loadScenario(smallScenario()), 1);
  Problem problem = prepared.problem;
  problem.map = prepared.map;
  problem.map_file = "given.pcrm";
  problem.given_keys = {"reachability.samples"};
  EXPECT_EQ(prepare(problem, prepared.config).map_origin, MapOrigin::kGiven);
  PlannerConfig other = prepared.config;
  other.map.samples += 1;
  try {
    prepare(problem, other);
    FAIL() << "no throw";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("given.pcrm"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("reachability.samples"), std::string::npos) << e.what();
  }
  problem.given_keys.clear();  // not given: the map's own sample count stands
  EXPECT_NO_THROW(prepare(problem, other));
  EXPECT_NO_THROW(checkMap(*prepared.map, *prepared.collision, other.map, {}, "", ""));
}

}  // namespace
}  // namespace placecover::pipeline
