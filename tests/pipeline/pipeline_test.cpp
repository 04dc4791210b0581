// The pipeline layer: strategy registry, settings table, config JSON, and plan() on a Problem
// built from plain data (no files) against the CLI's path through io.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <set>

#include "placecover/core/error.hpp"
#include "placecover/io/config_json.hpp"
#include "placecover/io/scenario_run.hpp"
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
  for (const Setting& s : settingsOf(c)) EXPECT_TRUE(paths.insert(s.path()).second) << s.path();
  EXPECT_TRUE(paths.count("algorithm.n_guards") && paths.count("reachability.samples") &&
              paths.count("task.clearance") && paths.count("seed"));
  EXPECT_EQ(checkConfig(c).key, "");
  PlannerConfig paper;
  applyMode(paper, "paper");
  EXPECT_EQ(checkConfig(paper).key, "");
  EXPECT_EQ(paper.task.clearance, 0.0);
  EXPECT_EQ(paper.algorithm.tour, "mst");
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
  const auto a = settingsOf(copy);
  const auto b = settingsOf(back);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(valueText(a[i]), valueText(b[i]));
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
            "cfg.json: key 'task.coverage_radius': must be > 0");
  EXPECT_EQ(message({{"seed", -3}}), "cfg.json: key 'seed': expected an integer >= 0");
  EXPECT_EQ(message({{"algorithm", {{"relation", "map"}}}}),
            "cfg.json: key 'algorithm.selector': lazy needs relation verified, got map");
  EXPECT_EQ(message({{"bogus", 1}}), "cfg.json: key 'bogus': unknown setting");
}

// A Problem from plain data (the robot, meshes, points and poses the scenario file describes)
// plans the same solution as the CLI's path through io, in both modes.
TEST(Plan, ProblemFromPlainDataPlansWhatTheScenarioPlans) {
  useTestCache();
  for (const std::string mode : {"paper", "best"}) {
    io::Scenario scenario = io::loadScenario(smallScenario());
    io::overrideMode(scenario, mode);
    const io::PreparedScenario prepared = io::prepareScenario(scenario, 5);
    const placement::Solution via_io = plan(prepared, prepared.config);

    geometry::TriangleMesh surface;
    for (const auto& t : scenario.targets) surface.append(t.mesh);
    Problem problem;
    problem.robot = scenario.robot;
    problem.environment = scenario.environment;
    problem.targets = sampleTargets(surface, scenario.algorithm.target_points, 5);
    problem.poses = scenario.explicit_poses;
    const auto grid = placement::gridPoses(scenario.regions);
    problem.poses.insert(problem.poses.end(), grid.begin(), grid.end());
    problem.map = prepared.map;
    PlannerConfig config = io::plannerConfig(scenario);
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
  PlannerConfig config = io::plannerConfig(prepared.scenario);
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
