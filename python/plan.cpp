// The Python module `placecover`: Problem, plan(), bound() and evaluate() (module.cpp: errors,
// Robot, Map, Scenario; config.cpp: settings dicts; solution.cpp: Solution, PartialSolution).
// Reference: docs/python.md.

#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <optional>
#include <utility>

#include "bindings.hpp"
#include "placecover/core/atomic_file.hpp"
#include "placecover/core/error.hpp"
#include "placecover/core/timer.hpp"
#include "placecover/core/version.hpp"
#include "placecover/io/bound.hpp"
#include "placecover/io/config_json.hpp"
#include "placecover/io/evaluation.hpp"
#include "placecover/io/solution_json.hpp"
#include "placecover/pipeline/settings.hpp"
#include "placecover/placement/candidates.hpp"
#include "placecover/reachability/map_cache.hpp"
#include "solution.hpp"
#include "thread_limit.hpp"

namespace placecover::python {

using namespace pybind11::literals;

// ---------------------------------------------------------------- Problem

namespace {

/// pc.Problem: a problem from Python objects (pipeline::Problem). Without a map, plan() loads or
/// builds the map of the config's `reachability` settings through the CLI's map cache.
struct Problem {
  std::shared_ptr<Robot> robot;
  std::shared_ptr<Map> map;
  pipeline::Problem problem;

  std::mutex mutex;  // guards the last prepared problem (pipeline::prepare reuses its world)
  std::shared_ptr<const pipeline::PreparedProblem> prepared;
};

geometry::TriangleMesh toMesh(const Points& vertices, const py::handle& triangles,
                              const std::string& what) {
  geometry::TriangleMesh mesh;
  mesh.vertices = toPoints(vertices, what + " vertices");
  const auto t =
      py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(triangles);
  if (!t || t.ndim() != 2 || t.shape(1) != 3) {
    throw InvalidArgument(what + " triangles: expected an (m, 3) integer array");
  }
  const auto r = t.unchecked<2>();
  const auto n = static_cast<long long>(mesh.vertices.size());
  for (py::ssize_t i = 0; i < r.shape(0); ++i) {
    for (int k = 0; k < 3; ++k) {
      if (r(i, k) < 0 || r(i, k) >= n) {
        throw InvalidArgument(what + " triangles: row " + std::to_string(i) + " names vertex " +
                              std::to_string(r(i, k)) + ", expected 0 .. " + std::to_string(n - 1));
      }
    }
    mesh.triangles.emplace_back(static_cast<int>(r(i, 0)), static_cast<int>(r(i, 1)),
                                static_cast<int>(r(i, 2)));
  }
  if (mesh.empty()) throw InvalidArgument(what + ": expected at least one triangle");
  return mesh;
}

// An environment item: {"name", "vertices", "triangles"} or (vertices, triangles) or
// (name, vertices, triangles).
collision::EnvironmentMesh toEnvironmentMesh(const py::handle& item, std::size_t i) {
  const std::string what = "Problem environment[" + std::to_string(i) + "]";
  collision::EnvironmentMesh out;
  out.name = "mesh" + std::to_string(i);
  if (py::isinstance<py::dict>(item)) {
    const auto d = py::reinterpret_borrow<py::dict>(item);
    if (!d.contains("vertices") || !d.contains("triangles")) {
      throw InvalidArgument(what + ": expected keys 'vertices' and 'triangles'");
    }
    if (d.contains("name")) out.name = d["name"].cast<std::string>();
    out.mesh = toMesh(d["vertices"].cast<Points>(), d["triangles"], what);
    return out;
  }
  const auto t = item.cast<py::tuple>();
  if (t.size() == 3) {
    out.name = t[0].cast<std::string>();
    out.mesh = toMesh(t[1].cast<Points>(), t[2], what);
  } else if (t.size() == 2) {
    out.mesh = toMesh(t[0].cast<Points>(), t[1], what);
  } else {
    throw InvalidArgument(what + ": expected (vertices, triangles) or a dict");
  }
  return out;
}

std::shared_ptr<const coverage::TargetPoints> toTargets(const Points& points,
                                                        const Points& normals) {
  auto p = toPoints(points, "Problem targets");
  auto n = toPoints(normals, "Problem normals");
  if (p.empty()) throw InvalidArgument("Problem targets: expected at least one point");
  if (n.size() != p.size()) {
    throw InvalidArgument("Problem normals: expected " + std::to_string(p.size()) +
                          " normals (one per target), got " + std::to_string(n.size()));
  }
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (n[i].norm() < 1e-12) {
      throw InvalidArgument("Problem normals: row " + std::to_string(i) + " is zero");
    }
    n[i].normalize();
  }
  return std::make_shared<const coverage::TargetPoints>(std::move(p), std::move(n));
}

std::shared_ptr<Problem> makeProblem(std::shared_ptr<Robot> robot, const Points& targets,
                                     const Points& normals, const PoseArray& poses,
                                     const py::object& environment, std::shared_ptr<Map> map) {
  if (!robot) throw InvalidArgument("Problem: expected a robot, got None");
  auto pr = std::make_shared<Problem>();
  pr->robot = std::move(robot);
  pr->problem.robot = pr->robot->modelPtr();
  pr->problem.targets = toTargets(targets, normals);
  pr->problem.poses = toPoses(poses, "Problem poses");
  if (pr->problem.poses.empty()) {
    throw InvalidArgument("Problem poses: expected at least one pose");
  }
  if (!environment.is_none()) {
    std::size_t i = 0;
    for (const auto& item : environment) {
      pr->problem.environment.push_back(toEnvironmentMesh(item, i++));
    }
  }
  if (map) {
    const auto& meta = map->map->metadata();
    if (meta.robot_hash != pr->robot->model().hash()) {
      throw InvalidArgument("Problem: the map was built for robot '" + meta.robot_name +
                            "' with other kinematics or geometry than '" +
                            pr->robot->model().name() + "'");
    }
  }
  if (map) {
    pr->problem.map = map->map;
    pr->problem.map_file = map->file;
  }
  pr->map = std::move(map);
  return pr;
}

// Without the GIL. pipeline::prepare() of @p pr for @p c (reusing the last prepared world).
std::shared_ptr<const pipeline::PreparedProblem> prepareProblem(Problem& pr,
                                                                const pipeline::PlannerConfig& c) {
  const std::lock_guard lock(pr.mutex);
  pipeline::PrepareOptions options;
  options.previous = pr.prepared.get();
  auto p =
      std::make_shared<const pipeline::PreparedProblem>(pipeline::prepare(pr.problem, c, options));
  pr.prepared = p;
  return p;
}

// ---------------------------------------------------------------- plan()

/// The Python progress callback of a plan, called with the GIL re-acquired after each partial
/// solution. An exception it raises (or a pending KeyboardInterrupt) is kept, later calls are
/// skipped and the planner is asked to stop; rethrow() raises it once the plan has returned.
class PlanCallback {
 public:
  PlanCallback(py::object f, std::shared_ptr<SolutionData> context)
      : f_(std::move(f)), context_(std::move(context)) {}

  placement::CombinedProgress progress() {
    placement::CombinedProgress p;
    p.on_partial = [this](const placement::Solution& s) { onPartial(s); };
    p.should_stop = [this] { return stop_.load(std::memory_order_relaxed); };
    return p;
  }

  void rethrow() {
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  }

 private:
  void onPartial(const placement::Solution& s) {
    py::gil_scoped_acquire gil;
    if (error_) return;
    try {
      if (!f_.is_none()) {
        auto snapshot = std::make_shared<SolutionData>(*context_);
        snapshot->sol = s;
        f_(std::move(snapshot));
      }
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    } catch (...) {
      error_ = std::current_exception();
      stop_ = true;
    }
  }

  py::object f_;
  std::shared_ptr<SolutionData> context_;  // prepared problem + config, for the snapshots
  std::atomic<bool> stop_{false};
  std::exception_ptr error_;
};

// The scenario with the settings of the dict @p config applied (pipeline::applySettings: the
// keys the scenario gave count for a mode change).
io::Scenario configured(const Scenario& scen, const py::object& config) {
  io::Scenario s = scen.scenario;
  if (!config.is_none()) s.config = configFromDict(s.config, config, &s.given);
  return s;
}

std::shared_ptr<SolutionData> planScenario(Scenario& scen, std::optional<std::uint64_t> seed,
                                           int threads, const py::object& progress,
                                           const py::object& config) {
  io::Scenario s = configured(scen, config);
  const std::uint64_t run_seed = seed.value_or(s.config.seed);
  std::shared_ptr<const io::PreparedScenario> previous;
  {
    const std::lock_guard lock(scen.mutex);
    previous = scen.prepared;
  }
  auto data = std::make_shared<SolutionData>();
  PlanCallback callback(progress, data);
  std::shared_ptr<const io::PreparedScenario> prepared;
  {
    py::gil_scoped_release release;
    const auto limit = app::limitThreads(threads);
    prepared = std::make_shared<const io::PreparedScenario>(
        io::prepareScenario(std::move(s), run_seed, {}, previous.get()));
    data->scenario = prepared;
    data->config = prepared->config;
    data->sol = pipeline::plan(*prepared, prepared->config, callback.progress());
  }
  callback.rethrow();
  {
    const std::lock_guard lock(scen.mutex);
    scen.prepared = prepared;
  }
  return data;
}

std::shared_ptr<SolutionData> planProblem(Problem& pr, const py::object& config,
                                          std::optional<std::uint64_t> seed, int threads,
                                          const py::object& progress) {
  pipeline::PlannerConfig c = configFromDict(pipeline::PlannerConfig{}, config);
  if (seed) c.seed = *seed;
  auto data = std::make_shared<SolutionData>();
  data->config = c;
  PlanCallback callback(progress, data);
  {
    py::gil_scoped_release release;
    const auto limit = app::limitThreads(threads);
    data->problem = prepareProblem(pr, c);
    data->sol = pipeline::plan(*data->problem, c, callback.progress());
  }
  callback.rethrow();
  return data;
}

std::shared_ptr<Problem> problemFromScenario(const Scenario& scen,
                                             std::optional<std::uint64_t> seed) {
  auto pr = std::make_shared<Problem>();
  pr->robot = scen.robot;
  {
    py::gil_scoped_release release;
    const io::PreparedScenario p =
        io::prepareScenario(scen.scenario, seed.value_or(scen.scenario.config.seed));
    pr->problem = p.problem;
    pr->problem.given_keys.clear();  // the map is checked here; a plan's config is its own
    pr->problem.source.clear();
    pr->problem.targets = p.targets;
    pr->problem.poses = pipeline::candidatePoses(p.problem);
    pr->problem.regions.clear();
    pr->problem.map = p.map;
    pr->map = std::make_shared<Map>();
    pr->map->map = p.map;
    pr->map->file = p.map_file;
    pr->problem.map_file = p.map_file;
  }
  return pr;
}

// ---------------------------------------------------------------- bound(), evaluate()

py::object boundScenario(const Scenario& scen, std::optional<std::uint64_t> seed,
                         std::optional<double> coverage, double time_limit,
                         const std::string& effort, bool cache, int threads,
                         const py::object& config) {
  pipeline::BoundSettings bs;
  bs.coverage = coverage;
  bs.time_limit_s = time_limit;
  bs.use_cache = cache;
  if (effort != "default" && effort != "exhaustive") {
    throw InvalidArgument("bound: effort: expected default or exhaustive, got '" + effort + "'");
  }
  bs.effort = effort == "exhaustive" ? placement::VerifyEffort::kExhaustive
                                     : placement::VerifyEffort::kDefault;
  pipeline::checkBoundSettings(bs);
  io::Scenario s = configured(scen, config);
  nlohmann::json doc;
  {
    py::gil_scoped_release release;
    const auto limit = app::limitThreads(threads);
    const std::uint64_t run_seed = seed.value_or(s.config.seed);
    const io::PreparedScenario p = io::prepareScenario(std::move(s), run_seed);
    doc = io::boundToJson(p, pipeline::computeBound(p, p.config, bs));
  }
  return toPython(doc);
}

/// pc.Evaluation: the runs of pc.evaluate() and their statistics, as `placecover evaluate` writes
/// them.
struct EvaluationData {
  pipeline::Evaluation evaluation;
  nlohmann::json summary;         ///< summary.json
  nlohmann::json first_solution;  ///< run_000/solution.json
};

std::shared_ptr<EvaluationData> evaluateScenario(const Scenario& scen, int runs,
                                                 std::optional<std::uint64_t> seed, double coverage,
                                                 bool bound, int threads,
                                                 const py::object& config) {
  io::Scenario s = configured(scen, config);
  auto data = std::make_shared<EvaluationData>();
  {
    py::gil_scoped_release release;
    const auto limit = app::limitThreads(threads);
    pipeline::EvaluateSettings es;
    es.runs = runs;
    es.first_seed = seed.value_or(s.config.seed);
    es.coverage_target = coverage;
    es.bound = bound;
    const io::PreparedScenario base = io::prepareScenario(s, es.first_seed);
    pipeline::EvaluateCallbacks callbacks;
    callbacks.on_run = [&](const pipeline::EvaluatedRun& run) {
      if (run.index != 0) return;
      io::PreparedScenario first_run = base;
      static_cast<pipeline::PreparedProblem&>(first_run) = run.prepared;
      first_run.config = run.config;
      data->first_solution = io::solutionToJson(first_run, run.solution);
    };
    data->evaluation = pipeline::evaluate(base, base.problem, base.config, es, callbacks);
    data->summary = io::summaryToJson(s, data->evaluation, "run_000/solution.json");
  }
  return data;
}

void bindEvaluation(py::module_& m) {
  using Data = std::shared_ptr<EvaluationData>;
  py::class_<EvaluationData, Data>(m, "Evaluation",
                                   "The runs of pc.evaluate() and their statistics.")
      .def_property_readonly("runs", [](const Data& d) { return d->evaluation.runs.size(); })
      .def_property_readonly("interrupted", [](const Data& d) { return d->evaluation.interrupted; })
      .def_property_readonly(
          "metrics", [](const Data& d) { return toPython(d->summary["metrics"]); },
          "{metric: {'mean', 'std'}} (summary.json's metrics)")
      .def_property_readonly(
          "summary", [](const Data& d) { return toPython(d->summary); }, "summary.json")
      .def(
          "runs_csv", [](const Data& d) { return io::runsCsv(d->evaluation.runs); },
          "runs.csv as text")
      .def(
          "fig7_csv", [](const Data& d) { return io::fig7Csv(d->evaluation); }, "fig7.csv as text")
      .def(
          "fig8_csv", [](const Data& d) { return io::fig8Csv(d->evaluation); }, "fig8.csv as text")
      .def(
          "save",
          [](const Data& d, const std::filesystem::path& folder) {
            writeFileAtomic(folder / "runs.csv", io::runsCsv(d->evaluation.runs));
            writeFileAtomic(folder / "fig7.csv", io::fig7Csv(d->evaluation));
            writeFileAtomic(folder / "fig8.csv", io::fig8Csv(d->evaluation));
            io::writeJson(folder / "run_000" / "solution.json", d->first_solution);
            io::writeJson(folder / "summary.json", d->summary);
          },
          "folder"_a, "Writes the files of `placecover evaluate --out FOLDER` (atomically each).")
      .def("__repr__", [](const Data& d) {
        return "<placecover.Evaluation " + std::to_string(d->evaluation.runs.size()) + " runs>";
      });
}

void bindProblem(py::module_& m) {
  py::class_<Problem, std::shared_ptr<Problem>>(
      m, "Problem",
      "A planning problem from Python objects (world frame, m): target points + unit normals "
      "(n x 3 each), candidate base poses (n x 3 rows x, y, yaw, or n x 4 x 4), optional "
      "environment meshes and reachability map.")
      .def(py::init(&makeProblem), "robot"_a, "targets"_a, "normals"_a, "poses"_a,
           "environment"_a = py::none(), "map"_a = nullptr,
           "environment: a list of {'name', 'vertices' (n x 3), 'triangles' (m x 3)} dicts or "
           "(vertices, triangles) / (name, vertices, triangles) tuples. map: a pc.Map of this "
           "robot; None: plan() loads or builds the map of config['reachability'] through the "
           "map cache.")
      .def_static("from_scenario", &problemFromScenario, "scenario"_a, "seed"_a = py::none(),
                  "The problem a scenario describes for a seed (its target points, environment, "
                  "candidate poses and map).")
      .def_property_readonly("robot", [](const Problem& p) { return p.robot; })
      .def_property_readonly("targets",
                             [](const Problem& p) { return fromPoints(p.problem.targets->p_W); })
      .def_property_readonly("normals",
                             [](const Problem& p) { return fromPoints(p.problem.targets->n_W); })
      .def_property_readonly("poses",
                             [](const Problem& p) { return fromPlanarPoses(p.problem.poses); })
      .def_property_readonly("map", [](const Problem& p) { return p.map; })
      .def_property_readonly("environment_names", [](const Problem& p) {
        std::vector<std::string> names;
        for (const auto& e : p.problem.environment) names.push_back(e.name);
        return names;
      });
}

}  // namespace

void bindPlanning(py::module_& m) {
  bindProblem(m);
  bindSolution(m);
  bindEvaluation(m);
  m.def("bound", &boundScenario, "scenario"_a, py::kw_only(), "seed"_a = py::none(),
        "coverage"_a = py::none(), "time_limit"_a = 60.0, "effort"_a = "default", "cache"_a = true,
        "threads"_a = 0, "config"_a = py::none(),
        "The fewest placements that cover the verified relation, as `placecover bound` "
        "(bound.json as a dict; the relation is cached unless cache=False).");
  m.def("evaluate", &evaluateScenario, "scenario"_a, py::kw_only(), "runs"_a = 10,
        "seed"_a = py::none(), "coverage"_a = 0.967, "bound"_a = false, "threads"_a = 0,
        "config"_a = py::none(),
        "Plans the scenario for runs seeds from seed (the scenario's by default), as "
        "`placecover evaluate` (the same runs.csv, summary.json and figures).");
  m.def("plan", &planScenario, "scenario"_a, py::kw_only(), "seed"_a = py::none(), "threads"_a = 0,
        "progress"_a = py::none(), "config"_a = py::none(),
        "Plans a scenario as `placecover plan` does (seed: the scenario's by default; threads 0: "
        "all cores). progress(solution) is called after each partial solution; config overrides "
        "settings (nested or dotted keys). The GIL is released while planning.");
  m.def("plan", &planProblem, "problem"_a, py::kw_only(), "config"_a = py::none(),
        "seed"_a = py::none(), "threads"_a = 0, "progress"_a = py::none(),
        "Plans a Problem with the default settings (mode best) overridden by config.");
  m.def(
      "sample_targets",
      [](const Points& vertices, const py::handle& triangles, int count, std::uint64_t seed) {
        const auto mesh = toMesh(vertices, triangles, "sample_targets");
        const auto t = pipeline::sampleTargets(mesh, count, seed);
        return py::make_tuple(fromPoints(t->p_W), fromPoints(t->n_W));
      },
      "vertices"_a, "triangles"_a, "count"_a, "seed"_a = 1,
      "(points, normals): count points drawn area-weighted from a mesh, as the CLI samples a "
      "scenario's targets for a seed.");
}

}  // namespace placecover::python
