#pragma once
/// @file
/// Shared pieces of the Python module `placecover` (module.cpp: errors, Robot, Map, Scenario,
/// settings; plan.cpp: Problem, plan; solution.cpp: Solution). docs/python.md is the user's
/// reference.

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "placecover/collision/collision_model.hpp"
#include "placecover/constraints/state_validator.hpp"
#include "placecover/io/scenario.hpp"
#include "placecover/io/scenario_run.hpp"
#include "placecover/pipeline/config.hpp"
#include "placecover/pipeline/problem.hpp"
#include "placecover/reachability/reachability_map.hpp"
#include "placecover/robot/robot_model.hpp"

namespace placecover::python {

namespace py = pybind11;

/// A double array of shape (n, 3), C order (numpy converts other inputs).
using Points = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// pc.Robot: the shared model plus the collision model and validator of is_valid (built on first
/// use: they sample the allowed-collision matrix, cached on disk like the CLI's).
class Robot {
 public:
  explicit Robot(std::shared_ptr<const robot::RobotModel> model) : model_(std::move(model)) {}
  const robot::RobotModel& model() const { return *model_; }
  const std::shared_ptr<const robot::RobotModel>& modelPtr() const { return model_; }
  /// The robot without environment (self-collision only); built once.
  std::shared_ptr<const collision::CollisionModel> collision() const;
  /// Limits + self-collision + stability with the base at the origin; built once.
  std::shared_ptr<const constraints::StateValidator> validator() const;

 private:
  std::shared_ptr<const robot::RobotModel> model_;
  mutable std::mutex mutex_;
  mutable std::shared_ptr<const collision::CollisionModel> collision_;
  mutable std::shared_ptr<const constraints::StateValidator> validator_;
};

/// pc.Map: an immutable reachability map.
struct Map {
  std::shared_ptr<const reachability::ReachabilityMap> map;
  std::string file;  ///< loaded from or saved to ("" when built and not saved)
};

/// pc.Scenario: a loaded scenario and the last problem prepared from it (reused by plan() for
/// another seed when the clearance and the map settings are the same).
struct Scenario {
  io::Scenario scenario;
  std::shared_ptr<Robot> robot;
  std::mutex mutex;
  std::shared_ptr<const io::PreparedScenario> prepared;
};

/// @p value as a (n, 3) array: @throws InvalidArgument "WHAT: expected an (n, 3) array, got ..."
std::vector<Eigen::Vector3d> toPoints(const Points& value, const std::string& what);
/// @p points as a new (n, 3) numpy array.
py::array_t<double> fromPoints(const std::vector<Eigen::Vector3d>& points);
/// A double array of any shape, C order.
using PoseArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
/// Rows of (x, y, yaw) or (n, 4, 4) homogeneous matrices. @throws InvalidArgument
std::vector<Eigen::Isometry3d> toPoses(const PoseArray& value, const std::string& what);
/// One pose: (x, y, yaw) or a 4x4 matrix. @throws InvalidArgument
Eigen::Isometry3d toPose(const PoseArray& value, const std::string& what);
/// (n, 3) rows x, y, yaw of @p poses.
py::array_t<double> fromPlanarPoses(const std::vector<Eigen::Isometry3d>& poses);

/// A JSON value as Python objects (dict, list, str, int, float, bool, None).
py::object toPython(const nlohmann::json& value);

/// The settings of @p config as {"seed": ..., "task": {...}, "algorithm": {...},
/// "reachability": {...}} (every row of pipeline/settings.hpp).
py::dict configToDict(pipeline::PlannerConfig config);
/// @p base with the settings of @p dict applied (nested by section or flat dotted keys) by
/// pipeline::applySettings: an algorithm.mode first resets that mode's defaults, as the CLI's
/// --mode; ranges, names and rules are checked.
/// @param given the keys given before (a scenario's: they count for a mode change); gains the
///        keys of @p dict (optional)
/// @throws InvalidArgument for an unknown key, a value of the wrong type or range, or a broken
///         rule
pipeline::PlannerConfig configFromDict(pipeline::PlannerConfig base, const py::handle& dict,
                                       pipeline::GivenKeys* given = nullptr);
/// pc.settings(): every row (path, section, key, type, unit, doc, default, min, max, choices).
py::list settingsTable();

/// Binds Robot, Map, Scenario, the error types and the settings functions.
void bindModels(py::module_& m);
/// Binds Problem, Solution (solution.hpp), PartialSolution, plan(), bound(), evaluate() and
/// sample_targets().
void bindPlanning(py::module_& m);
/// Binds export() (docs/export.md).
void bindExport(py::module_& m);

}  // namespace placecover::python
