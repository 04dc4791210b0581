// The Python module `placecover`: errors, Robot, Map, Scenario and the settings table
// (plan.cpp: Problem, Solution, plan). Reference: docs/python.md.

#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <span>
#include <utility>

#include "bindings.hpp"
#include "placecover/core/error.hpp"
#include "placecover/core/log.hpp"
#include "placecover/core/version.hpp"
#include "placecover/geometry/se3.hpp"
#include "placecover/io/robot_config.hpp"
#include "placecover/pipeline/registry.hpp"
#include "placecover/pipeline/settings.hpp"
#include "placecover/placement/candidates.hpp"
#include "placecover/reachability/map_build.hpp"
#include "placecover/reachability/map_cache.hpp"
#include "placecover/reachability/map_file.hpp"
#include "placecover/robot/kinematics.hpp"
#include "thread_limit.hpp"

namespace placecover::python {

using namespace pybind11::literals;

// ---------------------------------------------------------------- array helpers

std::vector<Eigen::Vector3d> toPoints(const Points& value, const std::string& what) {
  if (value.ndim() != 2 || value.shape(1) != 3) {
    std::string shape;
    for (py::ssize_t d = 0; d < value.ndim(); ++d) {
      shape += (d ? ", " : "") + std::to_string(value.shape(d));
    }
    throw InvalidArgument(what + ": expected an (n, 3) array, got shape (" + shape + ")");
  }
  std::vector<Eigen::Vector3d> out(static_cast<std::size_t>(value.shape(0)));
  const auto r = value.unchecked<2>();
  for (py::ssize_t i = 0; i < r.shape(0); ++i) {
    out[static_cast<std::size_t>(i)] = {r(i, 0), r(i, 1), r(i, 2)};
    if (!out[static_cast<std::size_t>(i)].allFinite()) {
      throw InvalidArgument(what + ": row " + std::to_string(i) + " is not finite");
    }
  }
  return out;
}

py::array_t<double> fromPoints(const std::vector<Eigen::Vector3d>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  auto w = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (int k = 0; k < 3; ++k) w(static_cast<py::ssize_t>(i), k) = points[i][k];
  }
  return out;
}

std::vector<Eigen::Isometry3d> toPoses(const PoseArray& value, const std::string& what) {
  std::vector<Eigen::Isometry3d> out;
  if (value.ndim() == 2 && value.shape(1) == 3) {
    const auto r = value.unchecked<2>();
    for (py::ssize_t i = 0; i < r.shape(0); ++i) {
      out.push_back(geometry::planarPose(r(i, 0), r(i, 1), r(i, 2)));
    }
  } else if (value.ndim() == 3 && value.shape(1) == 4 && value.shape(2) == 4) {
    const auto r = value.unchecked<3>();
    for (py::ssize_t i = 0; i < r.shape(0); ++i) {
      Eigen::Matrix4d M;
      for (int a = 0; a < 4; ++a) {
        for (int b = 0; b < 4; ++b) M(a, b) = r(i, a, b);
      }
      Eigen::Isometry3d X;
      X.matrix() = M;
      out.push_back(X);
    }
  } else {
    throw InvalidArgument(what +
                          ": expected an (n, 3) array of x, y, yaw or (n, 4, 4) poses, got " +
                          std::to_string(value.ndim()) + " dimensions");
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!out[i].matrix().allFinite()) {
      throw InvalidArgument(what + ": pose " + std::to_string(i) + " is not finite");
    }
  }
  return out;
}

Eigen::Isometry3d toPose(const PoseArray& value, const std::string& what) {
  const double* v = value.data();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (value.ndim() == 1 && value.shape(0) == 3) {
    X = geometry::planarPose(v[0], v[1], v[2]);
  } else if (value.ndim() == 2 && value.shape(0) == 4 && value.shape(1) == 4) {
    X.matrix() = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(v);
  } else {
    throw InvalidArgument(what + ": expected (x, y, yaw) or a 4x4 matrix");
  }
  if (!X.matrix().allFinite()) throw InvalidArgument(what + ": is not finite");
  return X;
}

py::array_t<double> fromPlanarPoses(const std::vector<Eigen::Isometry3d>& poses) {
  std::vector<Eigen::Vector3d> rows;
  rows.reserve(poses.size());
  for (const auto& X : poses) {
    rows.emplace_back(X.translation().x(), X.translation().y(),
                      std::atan2(X.linear()(1, 0), X.linear()(0, 0)));
  }
  return fromPoints(rows);
}

py::object toPython(const nlohmann::json& v) {
  switch (v.type()) {
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (const auto& [key, item] : v.items()) d[py::str(key)] = toPython(item);
      return d;
    }
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& item : v) l.append(toPython(item));
      return l;
    }
    case nlohmann::json::value_t::string:
      return py::str(v.get_ref<const std::string&>());
    case nlohmann::json::value_t::boolean:
      return py::bool_(v.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(v.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(v.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(v.get<double>());
    default:
      return py::none();
  }
}

// ---------------------------------------------------------------- Robot

std::shared_ptr<const collision::CollisionModel> Robot::collision() const {
  const std::lock_guard lock(mutex_);
  if (!collision_) collision_ = std::make_shared<const collision::CollisionModel>(model_);
  return collision_;
}

std::shared_ptr<const constraints::StateValidator> Robot::validator() const {
  auto c = collision();
  const std::lock_guard lock(mutex_);
  if (!validator_) validator_ = std::make_shared<const constraints::StateValidator>(model_, c);
  return validator_;
}

namespace {

void checkDof(const robot::RobotModel& model, const Eigen::VectorXd& q, const char* function) {
  if (q.size() != model.numPlanning()) {
    throw InvalidArgument(std::string("Robot.") + function + ": expected " +
                          std::to_string(model.numPlanning()) +
                          " joint values (joint_names), got " + std::to_string(q.size()));
  }
  if (!q.allFinite()) throw InvalidArgument(std::string("Robot.") + function + ": q is not finite");
}

Eigen::Matrix4d toolPose(const Robot& r, const Eigen::VectorXd& q) {
  checkDof(r.model(), q, "tool_pose");
  robot::RobotData data(r.model());
  robot::toolForwardKinematics(r.model(), data, q);
  return data.X_BT.matrix();
}

Eigen::MatrixXd jacobian(const Robot& r, const Eigen::VectorXd& q) {
  checkDof(r.model(), q, "jacobian");
  robot::RobotData data(r.model());
  robot::toolJacobian(r.model(), data, q);
  return data.J;
}

std::string check(const Robot& r, const Eigen::VectorXd& q) {
  checkDof(r.model(), q, "check");
  const auto validator = r.validator();
  constraints::ValidatorData data(*validator);
  return constraints::toString(validator->check(data, q, Eigen::Isometry3d::Identity()));
}

py::dict linkPoses(const Robot& r, const Eigen::VectorXd& q) {
  checkDof(r.model(), q, "link_poses");
  robot::RobotData data(r.model());
  robot::forwardKinematics(r.model(), data, q);
  py::dict out;
  const auto& links = r.model().links();
  for (std::size_t i = 0; i < links.size(); ++i) {
    out[py::str(links[i].name)] = Eigen::Matrix4d(data.X_BL[i].matrix());
  }
  return out;
}

void bindRobot(py::module_& m) {
  py::class_<Robot, std::shared_ptr<Robot>>(
      m, "Robot",
      "A robot (robot config YAML + URDF). Kinematic quantities are in the base frame, SI units; "
      "q holds the planning joint values in the order of joint_names.")
      .def_static(
          "load",
          [](const std::filesystem::path& path) {
            return std::make_shared<Robot>(io::loadRobotConfig(path));
          },
          "path"_a, "Loads a robot config YAML (docs/robot-config.md). ValueError on bad input.")
      .def_property_readonly("name", [](const Robot& r) { return r.model().name(); })
      .def_property_readonly(
          "dof", [](const Robot& r) { return r.model().numPlanning(); },
          "number of planning joints (size of q)")
      .def_property_readonly("joint_names",
                             [](const Robot& r) { return r.model().planningJointNames(); })
      .def_property_readonly(
          "transport", [](const Robot& r) { return Eigen::VectorXd(r.model().transport()); },
          "the transport configuration (planning values)")
      .def_property_readonly(
          "lower", [](const Robot& r) { return Eigen::VectorXd(r.model().lowerLimits()); },
          "lower joint limits (rad or m)")
      .def_property_readonly(
          "upper", [](const Robot& r) { return Eigen::VectorXd(r.model().upperLimits()); },
          "upper joint limits (rad or m)")
      .def_property_readonly(
          "base_link",
          [](const Robot& r) {
            return r.model().links()[static_cast<std::size_t>(r.model().baseLink())].name;
          })
      .def_property_readonly(
          "tool_link",
          [](const Robot& r) {
            return r.model().links()[static_cast<std::size_t>(r.model().tool().link)].name;
          })
      .def_property_readonly("link_names",
                             [](const Robot& r) {
                               std::vector<std::string> names;
                               for (const auto& l : r.model().links()) names.push_back(l.name);
                               return names;
                             })
      .def_property_readonly(
          "mass", [](const Robot& r) { return r.model().totalMass(); }, "kg, with the payload")
      .def_property_readonly("hash", [](const Robot& r) { return r.model().hash(); })
      .def_property_readonly("file", [](const Robot& r) { return r.model().source(); })
      .def("tool_pose", &toolPose, "q"_a, "4x4 pose of the tool frame in the base frame (m).")
      .def("jacobian", &jacobian, "q"_a,
           "6 x dof geometric tool Jacobian in the base frame: rows vx, vy, vz, wx, wy, wz at the "
           "tool origin; coupled joints folded into the planning columns.")
      .def("link_poses", &linkPoses, "q"_a, "{link name: 4x4 pose in the base frame}")
      .def(
          "manipulability",
          [](const Robot& r, const Eigen::VectorXd& q) {
            checkDof(r.model(), q, "manipulability");
            robot::RobotData data(r.model());
            robot::toolJacobian(r.model(), data, q);
            return robot::manipulability(r.model(), data, q);
          },
          "q"_a, "translational Yoshikawa manipulability with the joint-limit penalty")
      .def(
          "center_of_mass",
          [](const Robot& r, const Eigen::VectorXd& q) {
            checkDof(r.model(), q, "center_of_mass");
            robot::RobotData data(r.model());
            robot::forwardKinematics(r.model(), data, q);
            return Eigen::Vector3d(robot::centerOfMass(r.model(), data));
          },
          "q"_a, "centre of mass with the payload, base frame (m)")
      .def(
          "within_limits",
          [](const Robot& r, const Eigen::VectorXd& q) {
            checkDof(r.model(), q, "within_limits");
            return r.model().withinLimits(q);
          },
          "q"_a)
      .def("check", &check, "q"_a,
           "The first violated constraint with the base at the origin and no environment: "
           "'valid', 'joint limits', 'self collision', 'unstable', ...")
      .def(
          "is_valid",
          [](const Robot& r, const Eigen::VectorXd& q) { return check(r, q) == "valid"; }, "q"_a,
          "Joint limits (also of coupled joints), self-collision and static stability with the "
          "base at the origin, no environment.")
      .def("__repr__", [](const Robot& r) {
        return "<placecover.Robot '" + r.model().name() + "', " +
               std::to_string(r.model().numPlanning()) + " dof>";
      });
}

// ---------------------------------------------------------------- Map

/// Calls a Python progress(samples_so_far, total) from the building thread; the first exception
/// it raises is kept (and later calls skipped) and rethrown by rethrow() with the GIL held.
class BuildCallback {
 public:
  explicit BuildCallback(py::object f) : f_(std::move(f)) {}
  reachability::BuildProgress progress() {
    if (f_.is_none()) return {};
    return [this](const reachability::GrowthPoint& g, std::uint64_t total) {
      py::gil_scoped_acquire gil;
      if (error_) return;
      try {
        f_(g.samples, total);
      } catch (...) {
        error_ = std::current_exception();
      }
    };
  }
  void rethrow() {
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  }

 private:
  py::object f_;
  std::exception_ptr error_;
};

std::shared_ptr<Map> buildRobotMap(const Robot& r, double resolution, std::uint64_t samples,
                                   int directions, std::uint64_t seed, int threads, bool cache,
                                   const py::object& progress) {
  reachability::BuildSettings bs;
  bs.resolution = resolution;
  bs.samples = samples;
  bs.num_directions = directions;
  bs.seed = seed;
  bs.threads = threads;
  BuildCallback callback(progress);
  auto out = std::make_shared<Map>();
  {
    py::gil_scoped_release release;
    const auto collision = r.collision();
    const auto limit = app::limitThreads(threads);
    if (cache) {
      auto cached = reachability::loadOrBuildMap(*collision, bs, {}, callback.progress());
      out->map = cached.map;
      out->file = cached.file.string();
    } else {
      out->map = std::make_shared<const reachability::ReachabilityMap>(
          reachability::buildMap(*collision, bs, callback.progress()));
    }
  }
  callback.rethrow();
  return out;
}

py::array_t<float> query(const Map& m, const Points& points, const py::object& directions,
                         const py::object& max_angle) {
  const auto p = toPoints(points, "Map.query points");
  py::array_t<float> out(static_cast<py::ssize_t>(p.size()));
  float* q = out.mutable_data();
  if (directions.is_none()) {
    m.map->quality(p, std::span<float>(q, p.size()));
    return out;
  }
  const auto d = toPoints(directions.cast<Points>(), "Map.query directions");
  if (d.size() != p.size()) {
    throw InvalidArgument("Map.query: expected " + std::to_string(p.size()) + " directions, got " +
                          std::to_string(d.size()));
  }
  if (max_angle.is_none()) {
    m.map->quality(p, d, std::span<float>(q, p.size()));
  } else {
    const auto a = max_angle.cast<double>();
    for (std::size_t i = 0; i < p.size(); ++i) q[i] = m.map->quality(p[i], d[i], a);
  }
  return out;
}

void bindMap(py::module_& m) {
  py::class_<Map, std::shared_ptr<Map>>(
      m, "Map",
      "A reachability map: voxel grid in the robot base frame with the best normalised "
      "manipulability (quality in [0, 1], 0: never reached) overall and per tool direction.")
      .def_static("build", &buildRobotMap, "robot"_a, py::kw_only(), "resolution"_a = 0.05,
                  "samples"_a = 1000000, "directions"_a = 48, "seed"_a = 0, "threads"_a = 0,
                  "cache"_a = false, "progress"_a = py::none(),
                  "Builds the map of a robot (the GIL is released). cache=True loads it from / "
                  "stores it in the CLI's map cache. progress(samples_done, samples_total) is "
                  "called from the building thread.")
      .def_static(
          "load",
          [](const std::filesystem::path& path) {
            auto out = std::make_shared<Map>();
            out->map =
                std::make_shared<const reachability::ReachabilityMap>(reachability::loadMap(path));
            out->file = path.string();
            return out;
          },
          "path"_a, "Loads a .pcrm map file. ValueError naming the file on bad input.")
      .def(
          "save",
          [](Map& self, const std::filesystem::path& path) {
            reachability::saveMap(path, *self.map);
            self.file = path.string();
          },
          "path"_a)
      .def("query", &query, "points"_a, "directions"_a = py::none(), "max_angle"_a = py::none(),
           "Quality (float32) of each point (n x 3, base frame); with directions (n x 3, the tool "
           "axis, base frame) the direction bin's quality, with max_angle (rad) the best bin "
           "within that angle.")
      .def(
          "query_world",
          [](const Map& self, const PoseArray& pose, const Points& points) {
            const Eigen::Isometry3d X_WB = toPose(pose, "Map.query_world pose");
            const auto p = toPoints(points, "Map.query_world points");
            py::array_t<float> out(static_cast<py::ssize_t>(p.size()));
            self.map->qualityWorld(X_WB, p, std::span<float>(out.mutable_data(), p.size()));
            return out;
          },
          "pose"_a, "points"_a,
          "Quality of world points (n x 3) with the base at pose ((x, y, yaw) or 4x4).")
      .def_property_readonly("resolution", [](const Map& s) { return s.map->grid().resolution; })
      .def_property_readonly("num_directions",
                             [](const Map& s) { return s.map->directions().size(); })
      .def_property_readonly(
          "directions", [](const Map& s) { return fromPoints(s.map->directions().directions()); })
      .def_property_readonly("num_filled", [](const Map& s) { return s.map->numFilled(); })
      .def_property_readonly("dims",
                             [](const Map& s) { return Eigen::Vector3i(s.map->grid().dims); })
      .def_property_readonly(
          "min_corner", [](const Map& s) { return Eigen::Vector3d(s.map->grid().minCorner()); })
      .def_property_readonly(
          "max_corner", [](const Map& s) { return Eigen::Vector3d(s.map->grid().maxCorner()); })
      .def_property_readonly("robot_name",
                             [](const Map& s) { return s.map->metadata().robot_name; })
      .def_property_readonly("robot_hash",
                             [](const Map& s) { return s.map->metadata().robot_hash; })
      .def_property_readonly("samples", [](const Map& s) { return s.map->metadata().samples; })
      .def_property_readonly("valid_samples",
                             [](const Map& s) { return s.map->metadata().valid_samples; })
      .def_property_readonly("seed", [](const Map& s) { return s.map->metadata().seed; })
      .def_property_readonly("file", [](const Map& s) { return s.file; })
      .def_property_readonly("memory_bytes", [](const Map& s) { return s.map->memoryBytes(); })
      .def(
          "histogram",
          [](const Map& s, int bins) {
            if (bins < 1) throw InvalidArgument("Map.histogram: expected bins >= 1");
            const auto h = s.map->histogram(bins);
            return py::array_t<std::uint64_t>(static_cast<py::ssize_t>(h.size()), h.data());
          },
          "bins"_a = 10, "reached voxels per quality bin")
      .def("__repr__", [](const Map& s) {
        return "<placecover.Map '" + s.map->metadata().robot_name + "', resolution " +
               std::to_string(s.map->grid().resolution) + " m, " +
               std::to_string(s.map->numFilled()) + " voxels>";
      });
}

// ---------------------------------------------------------------- Scenario

void bindScenario(py::module_& m) {
  py::class_<Scenario, std::shared_ptr<Scenario>>(
      m, "Scenario", "A scenario YAML (docs/scenario-format.md), loaded and validated.")
      .def_static(
          "load",
          [](const std::filesystem::path& path) {
            auto s = std::make_shared<Scenario>();
            s->scenario = io::loadScenario(path);
            s->robot = std::make_shared<Robot>(s->scenario.robot);
            return s;
          },
          "path"_a, "Loads a scenario. ValueError naming the file and key on bad input.")
      .def_property_readonly("name", [](const Scenario& s) { return s.scenario.name; })
      .def_property_readonly("file", [](const Scenario& s) { return s.scenario.file.string(); })
      .def_property_readonly("robot_file",
                             [](const Scenario& s) { return s.scenario.robot_file.string(); })
      .def_property_readonly("robot", [](const Scenario& s) { return s.robot; })
      .def_property_readonly("seed", [](const Scenario& s) { return s.scenario.config.seed; })
      .def_property_readonly(
          "config", [](const Scenario& s) { return configToDict(s.scenario.config); },
          "every resolved setting as a nested dict")
      .def_property_readonly("target_names",
                             [](const Scenario& s) {
                               std::vector<std::string> names;
                               for (const auto& t : s.scenario.targets) names.push_back(t.name);
                               return names;
                             })
      .def_property_readonly("environment_names",
                             [](const Scenario& s) {
                               std::vector<std::string> names;
                               for (const auto& e : s.scenario.environment) names.push_back(e.name);
                               return names;
                             })
      .def_property_readonly(
          "poses",
          [](const Scenario& s) {
            auto poses = s.scenario.explicit_poses;
            const auto grid = placement::gridPoses(s.scenario.regions);
            poses.insert(poses.end(), grid.begin(), grid.end());
            return fromPlanarPoses(poses);
          },
          "candidate base poses (n x 3: x, y, yaw) before the transport filter")
      .def("__repr__", [](const Scenario& s) {
        return "<placecover.Scenario '" + s.scenario.name + "' (" + s.scenario.file.string() + ")>";
      });
}

// ---------------------------------------------------------------- settings

py::list strategyTable() {
  py::list out;
  for (const auto& s : pipeline::strategies()) {
    out.append(py::dict("kind"_a = std::string(s.kind), "name"_a = std::string(s.name),
                        "description"_a = std::string(s.description)));
  }
  return out;
}

void setLogLevel(const std::string& level) {
  static const std::pair<const char*, log::Level> kLevels[] = {{"debug", log::Level::kDebug},
                                                               {"info", log::Level::kInfo},
                                                               {"warn", log::Level::kWarn},
                                                               {"error", log::Level::kError},
                                                               {"off", log::Level::kOff}};
  for (const auto& [name, l] : kLevels) {
    if (level == name) return log::setLevel(l);
  }
  throw InvalidArgument("set_log_level: expected debug | info | warn | error | off, got '" + level +
                        "'");
}

void bindSettings(py::module_& m) {
  m.def("settings", &settingsTable,
        "Every planner setting: path, section, key, type, unit, doc, default, min, max, choices.");
  m.def("strategies", &strategyTable, "Every registered strategy: kind, name, description.");
  m.def(
      "default_config",
      [](const std::string& mode) {
        pipeline::PlannerConfig c;
        pipeline::applyMode(c, mode);
        return configToDict(c);
      },
      "mode"_a = "best", "The default settings of a mode as a nested dict.");
  m.def(
      "validate_config",
      [](const py::dict& config) {
        return configToDict(configFromDict(pipeline::PlannerConfig{}, config));
      },
      "config"_a,
      "The defaults with config applied (nested or dotted keys), checked; ValueError naming the "
      "key otherwise. Returns the resolved nested dict.");
  m.def("set_log_level", &setLogLevel, "level"_a,
        "Threshold of placecover's log on stderr: debug | info | warn (default) | error | off.");
}

void bindErrors(py::module_& m) {
  // Translators run newest first: the most specific class is registered last.
  py::register_exception<Error>(m, "Error", PyExc_RuntimeError);
  py::register_exception<InvalidArgument>(m, "InvalidArgument", PyExc_ValueError);
  py::register_exception<ParseError>(m, "ParseError", PyExc_ValueError);
}

}  // namespace

void bindModels(py::module_& m) {
  bindErrors(m);
  bindRobot(m);
  bindMap(m);
  bindScenario(m);
  bindSettings(m);
}

}  // namespace placecover::python

PYBIND11_MODULE(placecover, m) {
  m.doc() =
      "placecover: base placement and coverage path planning for mobile manipulators "
      "(docs/python.md).";
  m.attr("__version__") = placecover::kVersion;
  placecover::python::bindModels(m);
  placecover::python::bindPlanning(m);
  placecover::python::bindExport(m);
}
