// The plan's result in the Python module `placecover`: Solution, PartialSolution and Timing
// (plan.cpp: Problem, plan(), bound(), evaluate()). Reference: docs/python.md.

#include "solution.hpp"

#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "placecover/io/config_json.hpp"
#include "placecover/io/solution_json.hpp"
#include "placecover/motion/time_parameterization.hpp"

namespace placecover::python {

using namespace pybind11::literals;

namespace {

double yawOf(const Eigen::Isometry3d& X) { return std::atan2(X.linear()(1, 0), X.linear()(0, 0)); }

nlohmann::json metricsJson(const SolutionData& d) {
  return io::metricsToJson(d.prepared(), d.sol, d.prepared().map_seconds,
                           d.prepared().prepare_seconds);
}

// The solution.json layout for a problem without scenario: no `scenario` and `inputs` (there
// are no files), `problem` instead, and `config` with every setting of the settings table.
nlohmann::json problemJson(const SolutionData& d) {
  const auto& p = *d.problem;
  const auto& model = *p.robot;
  nlohmann::json doc = io::planToJson(p, d.sol, p.map_seconds, p.prepare_seconds);
  doc["problem"] = {{"source", "python"},
                    {"robot", model.name()},
                    {"robot_file", model.source()},
                    {"seed", d.config.seed},
                    {"environment_meshes", p.collision ? p.collision->numEnvironmentMeshes() : 0}};
  doc["config"] = io::plannerConfigToJson(d.config);
  return doc;
}

py::array_t<int> intArray(const std::vector<int>& v) {
  py::array_t<int> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

Eigen::MatrixXd rows(const std::vector<Eigen::VectorXd>& v, Eigen::Index cols) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(v.size()), cols);
  for (std::size_t i = 0; i < v.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = v[i];
  return out;
}

/// The timed trajectory of one partial solution, sampled every dt seconds.
struct TimingRef {
  PartialRef part;
  double dt = 0.01;
  std::shared_ptr<const motion::TimedPath> path;  // rebuilt from the record (motion::retime)

  const motion::TrajectoryTiming& get() const { return part.get().timing; }
  std::vector<motion::TimedState> samples() const { return path->sampleEvery(dt); }
};

py::array_t<double> doubleArray(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

Eigen::MatrixXd sampled(const TimingRef& t, Eigen::VectorXd motion::TimedState::*member) {
  const auto s = t.samples();
  const Eigen::Index n = t.get().limits.max_velocity.size();
  Eigen::MatrixXd out(static_cast<Eigen::Index>(s.size()), n);
  for (std::size_t i = 0; i < s.size(); ++i) {
    out.row(static_cast<Eigen::Index>(i)) = (s[i].*member).transpose();
  }
  return out;
}

void bindTiming(py::module_& m) {
  py::class_<TimingRef>(m, "Timing",
                        "The timed trajectory of a partial solution (solution.json "
                        "trajectory.timing), sampled every `dt` seconds (t, q, qd, qdd).")
      .def_property_readonly("method", [](const TimingRef& t) { return t.get().method; })
      .def_property_readonly("duration_s", [](const TimingRef& t) { return t.get().duration_s; })
      .def_property_readonly(
          "waypoint_time_s",
          [](const TimingRef& t) { return doubleArray(t.get().waypoint_time_s); },
          "time at (nearest) each trajectory waypoint (s)")
      .def_property_readonly(
          "blend_deviation",
          [](const TimingRef& t) { return doubleArray(t.get().blend_deviation); },
          "blend deviation used at each waypoint (rad or m; 0: no blend)")
      .def_property_readonly("max_velocity",
                             [](const TimingRef& t) { return t.get().limits.max_velocity; })
      .def_property_readonly("max_acceleration",
                             [](const TimingRef& t) { return t.get().limits.max_acceleration; })
      .def_readwrite("dt", &TimingRef::dt, "sampling step of t, q, qd, qdd (s, > 0)")
      .def_property_readonly(
          "t",
          [](const TimingRef& t) {
            std::vector<double> out;
            for (const auto& s : t.samples()) out.push_back(s.t);
            return doubleArray(out);
          },
          "sample times 0, dt, 2 dt, ..., duration_s (s)")
      .def_property_readonly(
          "q", [](const TimingRef& t) { return sampled(t, &motion::TimedState::q); },
          "samples x dof positions")
      .def_property_readonly(
          "qd", [](const TimingRef& t) { return sampled(t, &motion::TimedState::qd); },
          "samples x dof velocities")
      .def_property_readonly(
          "qdd", [](const TimingRef& t) { return sampled(t, &motion::TimedState::qdd); },
          "samples x dof accelerations")
      .def("__repr__", [](const TimingRef& t) {
        char line[96];
        std::snprintf(line, sizeof line, "<placecover.Timing %s %.3f s>", t.get().method.c_str(),
                      t.get().duration_s);
        return std::string(line);
      });
}

}  // namespace

nlohmann::json solutionJson(const SolutionData& d) {
  return d.scenario ? io::solutionToJson(*d.scenario, d.sol) : problemJson(d);
}

void bindSolution(py::module_& m) {
  using Data = std::shared_ptr<SolutionData>;
  bindTiming(m);
  py::class_<PartialRef>(m, "PartialSolution", "One base placement and its coverage trajectory.")
      .def_property_readonly(
          "pose_index", [](const PartialRef& p) { return p.get().pose_index; },
          "index into the valid candidate poses (Solution.candidate_poses)")
      .def_property_readonly(
          "base_pose", [](const PartialRef& p) { return Eigen::Matrix4d(p.get().X_WB.matrix()); },
          "4x4 base pose in the world")
      .def_property_readonly("base_xyyaw",
                             [](const PartialRef& p) {
                               const auto& X = p.get().X_WB;
                               return Eigen::Vector3d(X.translation().x(), X.translation().y(),
                                                      yawOf(X));
                             })
      .def_property_readonly("reachable_points",
                             [](const PartialRef& p) { return p.get().reachable_points; })
      .def_property_readonly(
          "covered_points", [](const PartialRef& p) { return intArray(p.get().plan.covered); },
          "target ids this placement covers")
      .def_property_readonly("covered_total",
                             [](const PartialRef& p) { return p.get().covered_total; })
      .def_property_readonly("path_length_m",
                             [](const PartialRef& p) { return p.get().plan.path_length_m; })
      .def_property_readonly("elapsed_s", [](const PartialRef& p) { return p.get().elapsed_s; })
      .def_property_readonly(
          "trajectory",
          [](const PartialRef& p) {
            return rows(p.get().plan.trajectory, p.data->prepared().robot->numPlanning());
          },
          "waypoints x dof joint values: transport -> guards -> transport")
      .def_property_readonly("waypoint_guard",
                             [](const PartialRef& p) { return p.get().plan.waypoint_guard; })
      .def_property_readonly(
          "guards",
          [](const PartialRef& p) {
            py::list out;
            for (const auto& g : p.get().plan.guards) {
              out.append(py::dict("joints"_a = g.q, "end_effector"_a = Eigen::Vector3d(g.p_W),
                                  "covered"_a = intArray(g.covered)));
            }
            return out;
          },
          "[{'joints', 'end_effector' (world, m), 'covered' (target ids)}] in tour order")
      .def_property_readonly("selected_guards",
                             [](const PartialRef& p) { return p.get().plan.selected_guards; })
      .def_property_readonly("edges_planned",
                             [](const PartialRef& p) { return p.get().plan.edges_planned; })
      .def_property_readonly("edges_solved",
                             [](const PartialRef& p) { return p.get().plan.edges_solved; })
      .def_property_readonly("edges_all_pairs",
                             [](const PartialRef& p) { return p.get().plan.edges_all_pairs; })
      .def_property_readonly(
          "timing",
          [](const PartialRef& p) -> std::optional<TimingRef> {
            const auto& timing = p.get().timing;
            if (timing.method.empty()) return std::nullopt;
            return TimingRef{p, 0.01, motion::retime(p.get().plan.trajectory, timing)};
          },
          "the timed trajectory (pc.Timing; None when not timed)")
      .def_property_readonly("execution_time_s",
                             [](const PartialRef& p) { return p.get().timing.duration_s; })
      .def_property_readonly(
          "swept_coverage",
          [](const PartialRef& p) -> std::optional<double> {
            if (!(p.get().swept.total_area_m2 > 0.0)) return std::nullopt;
            return p.get().swept.fraction();
          },
          "fraction of the target area this placement's footprints reach (None without a target "
          "surface)")
      .def("__repr__", [](const PartialRef& p) {
        return "<placecover.PartialSolution " + std::to_string(p.index) + ": " +
               std::to_string(p.get().plan.covered.size()) + " points, " +
               std::to_string(p.get().plan.guards.size()) + " guards>";
      });

  py::class_<SolutionData, Data>(m, "Solution", "The result of pc.plan().")
      .def_property_readonly(
          "coverage", [](const Data& d) { return d->sol.coverage(); },
          "covered fraction of the target points, 0..1")
      .def_property_readonly("partial_solutions",
                             [](const Data& d) {
                               std::vector<PartialRef> out;
                               for (std::size_t k = 0; k < d->sol.partials.size(); ++k) {
                                 out.push_back({d, k});  // keeps the solution alive
                               }
                               return out;
                             })
      .def_property_readonly(
          "covered", [](const Data& d) { return intArray(d->sol.covered); },
          "covered target ids, ascending")
      .def_property_readonly("target_count", [](const Data& d) { return d->sol.target_count; })
      .def_property_readonly("target_points",
                             [](const Data& d) { return fromPoints(d->prepared().targets->p_W); })
      .def_property_readonly("target_normals",
                             [](const Data& d) { return fromPoints(d->prepared().targets->n_W); })
      .def_property_readonly(
          "candidate_poses", [](const Data& d) { return fromPlanarPoses(d->prepared().G); },
          "valid candidate poses (x, y, yaw); pose_index points here")
      .def_property_readonly("guards", [](const Data& d) { return d->sol.guardCount(); })
      .def_property_readonly("path_length_m", [](const Data& d) { return d->sol.pathLength(); })
      .def_property_readonly("interrupted", [](const Data& d) { return d->sol.interrupted; })
      .def_property_readonly("total_s", [](const Data& d) { return d->sol.total_s; })
      .def_property_readonly(
          "execution_time_s", [](const Data& d) { return d->sol.executionTime(); },
          "duration of all timed trajectories (s)")
      .def_property_readonly(
          "swept_coverage",
          [](const Data& d) -> std::optional<double> {
            if (!(d->sol.swept.total_area_m2 > 0.0)) return std::nullopt;
            return d->sol.swept.fraction();
          },
          "fraction of the target area the footprints reach (metrics.swept_coverage; None without "
          "a target surface)")
      .def_property_readonly(
          "coverage_map",
          [](const Data& d) -> py::object {
            const auto& cells = d->prepared().surface_cells;
            if (!cells || !(d->sol.swept.total_area_m2 > 0.0)) return py::none();
            py::array_t<double> centres = fromPoints(cells->centre);
            py::array_t<double> area = doubleArray(cells->area);
            py::array_t<int> hits(static_cast<py::ssize_t>(d->sol.swept.hits.size()));
            std::copy(d->sol.swept.hits.begin(), d->sol.swept.hits.end(), hits.mutable_data());
            return py::dict("centres"_a = centres, "area_m2"_a = area, "hits"_a = hits,
                            "subdivisions"_a = intArray(cells->subdivisions),
                            "width_m"_a = d->sol.swept_width_m,
                            "overlap"_a = d->sol.swept.overlap(),
                            "uncovered_area_m2"_a = d->sol.swept.uncoveredArea());
          },
          "solution.json's coverage_map with the cells: {'centres' (n x 3, world), 'area_m2', "
          "'hits', 'subdivisions', 'width_m', 'overlap', 'uncovered_area_m2'}; None without a "
          "target surface")
      .def_property_readonly(
          "config", [](const Data& d) { return configToDict(d->config); },
          "every resolved setting of the run")
      .def_property_readonly(
          "metrics", [](const Data& d) { return toPython(metricsJson(*d)); },
          "solution.json's metrics")
      .def_property_readonly(
          "mission",
          [](const Data& d) -> py::object {
            if (!d->sol.mission.planned) return py::none();
            return toPython(solutionJson(*d)["mission"]);
          },
          "solution.json's mission (order, base legs, times; docs/solution-format.md), None "
          "when no mission was planned")
      .def(
          "to_json", [](const Data& d, int indent) { return solutionJson(*d).dump(indent); },
          "indent"_a = 1,
          "solution.json as text (a Scenario's plan: the CLI's document, which ends with a "
          "newline in the file).")
      .def(
          "to_dict", [](const Data& d) { return toPython(solutionJson(*d)); },
          "solution.json as Python objects")
      .def(
          "save",
          [](const Data& d, const std::filesystem::path& path) {
            io::writeJson(path, solutionJson(*d));
          },
          "path"_a, "Writes solution.json (atomically) for `placecover report`.")
      .def("__len__", [](const Data& d) { return d->sol.partials.size(); })
      .def("__repr__", [](const Data& d) {
        char line[128];
        std::snprintf(
            line, sizeof line, "<placecover.Solution %zu partial solutions, coverage %.3f%s>",
            d->sol.partials.size(), d->sol.coverage(), d->sol.interrupted ? ", interrupted" : "");
        return std::string(line);
      });
}

}  // namespace placecover::python
