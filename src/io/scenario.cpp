#include "placecover/io/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "placecover/core/error.hpp"
#include "placecover/core/limits.hpp"
#include "placecover/geometry/se3.hpp"
#include "placecover/io/robot_config.hpp"
#include "placecover/io/scenario_run.hpp"
#include "placecover/io/yaml_util.hpp"
#include "placecover/pipeline/settings.hpp"
#include "placecover/reachability/direction_set.hpp"

namespace placecover::io {

namespace {

Eigen::Isometry3d readPose(const YamlNode& n) {
  return geometry::poseFromXyzRpy(n.getVector3In("xyz", Eigen::Vector3d::Zero(), kCoordinateRange),
                                  n.getRpy("rpy"));
}

// `scale` of a scenario mesh: every factor finite, non-zero and at most limits::kMaxMeshScale in
// magnitude (a negative one mirrors).
Eigen::Vector3d readMeshScale(const YamlNode& n) {
  if (!n.has("scale")) return Eigen::Vector3d::Ones();
  const YamlNode sc = n["scale"];
  const Eigen::Vector3d scale = sc.asVector3In({-limits::kMaxMeshScale, limits::kMaxMeshScale});
  for (int i = 0; i < 3; ++i) {
    if (scale[i] == 0.0) sc.at(static_cast<std::size_t>(i)).fail("must not be 0");
  }
  return scale;
}

// A scaled scenario mesh reaches at most limits::kMaxLength from its frame (so that, posed within
// kCoordinateRange, every vertex stays within 2 x 10 km: no overflow in the distance queries).
void checkMeshReach(const YamlNode& n, const geometry::TriangleMesh& mesh) {
  double reach = 0.0;
  for (const auto& v : mesh.vertices) reach = std::max(reach, v.cwiseAbs().maxCoeff());
  if (reach > limits::kMaxLength) {
    std::ostringstream what;
    what << "the scaled mesh reaches " << reach << " m from its frame, above the limit of "
         << limits::kMaxLength << " m (docs/limits.md)";
    n["mesh"].fail(what.str());
  }
}

int atLeast(const YamlNode& n, const std::string& key, int fallback, int lo) {
  const int v = n.getInt(key, fallback);
  if (v < lo) n[key].fail("must be >= " + std::to_string(lo) + ", got " + std::to_string(v));
  return v;
}

// A count in full up to 1e15, else like 8e+18 (a double: counts may be astronomical).
std::string fmtCount(double v) {
  std::ostringstream out;
  if (v == std::floor(v) && std::abs(v) < 1e15) {
    out << static_cast<long long>(v);
  } else {
    out << v;
  }
  return out.str();
}

// Poses placement::gridPoses makes of @p r (the same count, in double: never overflows).
double gridPoseCount(const placement::GroundRegion& r) {
  const double nx = std::floor((r.max.x() - r.min.x()) / r.spacing + 1e-9) + 1.0;
  const double ny = std::floor((r.max.y() - r.min.y()) / r.spacing + 1e-9) + 1.0;
  return nx * ny * r.yaw_count;
}

double candidatePoseCount(const Scenario& s) {
  auto n = static_cast<double>(s.explicit_poses.size());
  for (const auto& r : s.regions) n += gridPoseCount(r);
  return n;
}

std::string poseLimit(double n) {
  return fmtCount(n) + " candidate poses in all are above the limit of " +
         std::to_string(limits::kMaxCandidatePoses) + " (docs/limits.md)";
}

// The memory the candidate poses, target points and their reachability relation (one bit per
// pair, a working copy) take: refused when above what the machine has.
void checkJobSize(const YamlNode& root, const Scenario& s) {
  const double poses = candidatePoseCount(s);
  const double points = s.algorithm.target_points;
  const double words = std::ceil(points / 64.0);
  const double bytes = poses * 256.0 + points * 112.0 + 2.0 * poses * words * 8.0;
  limits::checkMemory(bytes, root.file(),
                      "a job of " + fmtCount(poses) + " candidate poses (placements) x " +
                          fmtCount(points) + " target points (algorithm.target_points)");
}

// A `box`, `mesh` or `rectangle` shape, posed by xyz/rpy, in the world frame.
geometry::TriangleMesh readShape(const YamlNode& n, bool allow_rectangle) {
  geometry::TriangleMesh mesh;
  const int kinds = (n.has("box") ? 1 : 0) + (n.has("mesh") ? 1 : 0) + (n.has("rectangle") ? 1 : 0);
  if (kinds != 1) {
    n.fail(allow_rectangle ? "needs exactly one of 'box', 'mesh', 'rectangle' or 'part'"
                           : "needs exactly one of 'box' or 'mesh'");
  }
  if (n.has("box")) {
    const YamlNode b = n["box"];
    b.allowOnly({"size"});
    mesh = geometry::makeBox(b["size"].asVector3In(kLengthRange));
  } else if (n.has("mesh")) {
    const auto file = n.dir() / n["mesh"].asString();
    mesh = geometry::loadMesh(file, readMeshScale(n));
    checkMeshReach(n, mesh);
  } else {
    if (!allow_rectangle) n.fail("'rectangle' is only allowed for targets");
    const YamlNode r = n["rectangle"];
    r.allowOnly({"size"});
    const Eigen::Vector2d size = r["size"].asVector2In(kLengthRange);
    const double hx = size.x() / 2;
    const double hy = size.y() / 2;
    mesh.vertices = {{-hx, -hy, 0}, {hx, -hy, 0}, {hx, hy, 0}, {-hx, hy, 0}};
    mesh.triangles = {{0, 1, 2}, {0, 2, 3}};  // normal +z of the rectangle frame
  }
  mesh.transform(readPose(n));
  return mesh;
}

// "-1.000000" as before for ordinary values, "1e-07" for tiny or huge ones.
std::string gotText(double v) {
  const double a = std::abs(v);
  if (a == 0.0 || (a >= 1e-4 && a < 1e15)) return std::to_string(v);
  std::ostringstream out;
  out << v;
  return out.str();
}

void readEnvironment(const YamlNode& root, Scenario& s) {
  if (!root.has("environment")) return;
  const YamlNode env = root["environment"];
  if (!env.isSequence()) env.fail("expected a list");
  for (std::size_t i = 0; i < env.size(); ++i) {
    const YamlNode e = env.at(i);
    e.allowOnly({"name", "box", "mesh", "scale", "xyz", "rpy", "clearance"});
    collision::EnvironmentMesh m;
    m.name = e.getString("name", "environment_" + std::to_string(i));
    m.mesh = readShape(e, false);
    if (e.has("clearance")) {
      const YamlNode c = e["clearance"];
      const double v = c.asDouble();
      if (!(v >= 0.0 && v <= limits::kMaxClearance)) {
        std::ostringstream what;
        what << "must be in [0, " << limits::kMaxClearance << "] (docs/limits.md), got "
             << gotText(v);
        c.fail(what.str());
      }
      m.clearance = v;
    }
    s.environment.push_back(std::move(m));
  }
}

void readTargets(const YamlNode& root, Scenario& s) {
  const YamlNode targets = root["targets"];
  if (!targets.isSequence() || targets.size() == 0) {
    targets.fail("needs at least one target surface");
  }
  std::vector<collision::EnvironmentMesh> solid;  // added after all `part` lookups
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const YamlNode t = targets.at(i);
    t.allowOnly({"name", "box", "mesh", "rectangle", "part", "scale", "xyz", "rpy", "obstacle"});
    TargetSurface surface;
    surface.name = t.getString("name", "target_" + std::to_string(i));
    if (t.has("part")) {
      if (t.has("obstacle")) {
        t["obstacle"].fail("does not apply to a 'part' target (the environment item is solid)");
      }
      surface.obstacle = true;
      const std::string part = t["part"].asString();
      bool found = false;
      for (const auto& e : s.environment) {
        if (e.name == part) {
          surface.mesh = e.mesh;
          found = true;
        }
      }
      if (!found) t["part"].fail("no environment item is named '" + part + "'");
    } else {
      surface.mesh = readShape(t, true);
      // Boxes and meshes are solid bodies; a rectangle is a thin patch, typically painted onto
      // an environment item (docs/scenario-format.md).
      surface.obstacle = t.getBool("obstacle", !t.has("rectangle"));
      if (surface.obstacle) solid.push_back({surface.name, surface.mesh});
    }
    if (!(surface.mesh.area() > 0.0)) t.fail("target surface '" + surface.name + "' has no area");
    s.targets.push_back(std::move(surface));
  }
  for (auto& m : solid) s.environment.push_back(std::move(m));
}

// One [x, y, yaw] of placements.poses: x and y in kCoordinateRange, yaw in kAngleRange.
Eigen::Vector3d readPlanarPose(const YamlNode& n) {
  if (!n.isSequence() || n.size() != 3) n.fail("expected a list of 3 numbers");
  const Eigen::Vector3d v(n.at(0).asDoubleIn(kCoordinateRange),
                          n.at(1).asDoubleIn(kCoordinateRange), n.at(2).asDoubleIn(kAngleRange));
  n.warnIfDegrees(v.z());
  return v;
}

void readPlacements(const YamlNode& root, Scenario& s) {
  const YamlNode p = root["placements"];
  p.allowOnly({"poses", "grid"});
  if (p.has("poses")) {
    const YamlNode poses = p["poses"];
    if (!poses.isSequence()) poses.fail("expected a list of [x, y, yaw]");
    if (poses.size() > limits::kMaxCandidatePoses) {
      poses.fail(poseLimit(static_cast<double>(poses.size())));
    }
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const Eigen::Vector3d v = readPlanarPose(poses.at(i));
      s.explicit_poses.push_back(geometry::planarPose(v.x(), v.y(), v.z()));
    }
  }
  if (p.has("grid")) {
    const YamlNode grid = p["grid"];
    if (!grid.isSequence()) grid.fail("expected a list of regions");
    for (std::size_t i = 0; i < grid.size(); ++i) {
      const YamlNode g = grid.at(i);
      g.allowOnly({"min", "max", "spacing", "yaw_count", "yaw_offset"});
      placement::GroundRegion r;
      r.min = g["min"].asVector2In(kCoordinateRange);
      r.max = g["max"].asVector2In(kCoordinateRange);
      if ((r.max.array() < r.min.array()).any()) g["max"].fail("must be >= min on both axes");
      r.spacing = g.getDoubleIn("spacing", 1.0, kLengthRange);
      r.yaw_count = atLeast(g, "yaw_count", 8, 1);
      r.yaw_offset = g.getDoubleIn("yaw_offset", 0.0, kAngleRange);
      if (g.has("yaw_offset")) g["yaw_offset"].warnIfDegrees(r.yaw_offset);
      s.regions.push_back(r);
      if (candidatePoseCount(s) > static_cast<double>(limits::kMaxCandidatePoses)) {
        g.fail(fmtCount(gridPoseCount(r)) +
               " poses (positions x yaw_count): " + poseLimit(candidatePoseCount(s)));
      }
    }
  }
  if (s.explicit_poses.empty() && s.regions.empty()) {
    p.fail("needs 'poses' or 'grid' with at least one placement");
  }
}

// One setting from its YAML key, checked against its row of the settings table.
void readSetting(const YamlNode& section, const pipeline::Setting& s) {
  const YamlNode v = section[std::string(s.info->key)];
  const auto range = [&](double x, const std::string& shown) {
    const std::string what = pipeline::checkRange(*s.info, x);
    if (!what.empty()) v.fail(what + ", got " + shown);
  };
  std::visit(
      [&](auto* p) {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, std::string>) {
          *p = v.asString();
          const auto names = pipeline::allowedNames(*s.info);
          if (!names.empty() && std::find(names.begin(), names.end(), *p) == names.end()) {
            std::string list;
            for (const auto& name : names) list += (list.empty() ? "" : " | ") + name;
            v.fail("unknown name '" + *p + "' (expected " + list + ")");
          }
        } else if constexpr (std::is_same_v<T, bool>) {
          *p = v.asBool();
        } else if constexpr (std::is_same_v<T, double>) {
          *p = v.asDouble();
          range(*p, gotText(*p));
        } else if constexpr (std::is_same_v<T, int>) {
          *p = v.asInt();
          range(*p, std::to_string(*p));
        } else if constexpr (std::is_same_v<T, pipeline::NameList>) {
          *p = v.asStringList();
        } else {
          *p = v.asUint64();
          range(static_cast<double>(*p), std::to_string(*p));
        }
      },
      s.ref);
}

// The keys of @p section in the settings table (plus io's own, e.g. reachability.path).
std::vector<std::string> sectionKeys(std::vector<pipeline::Setting>& settings,
                                     std::string_view section) {
  std::vector<std::string> keys;
  for (const auto& s : settings) {
    if (s.info->section == section) keys.emplace_back(s.info->key);
  }
  if (section == "reachability") keys.emplace_back("path");
  return keys;
}

// seed, task, algorithm and reachability: every key of the settings table
// (pipeline/settings.hpp); a given algorithm.mode first sets that mode's defaults.
void readConfig(const YamlNode& root, pipeline::PlannerConfig& c) {
  std::vector<pipeline::Setting> settings = pipeline::settingsOf(c);
  for (const char* name : {"task", "algorithm", "reachability"}) {
    if (root.has(name)) root[name].allowOnly(sectionKeys(settings, name));
  }
  if (root.has("algorithm")) {
    const YamlNode a = root["algorithm"];
    for (const auto& s : settings) {
      if (s.info->section == "algorithm" &&
          (s.info->key == "orientation_aware" || s.info->key == "mode") &&
          a.has(std::string(s.info->key))) {
        readSetting(a, s);
      }
    }
    if (a.has("mode")) pipeline::applyMode(c, c.algorithm.mode, true);
  }
  for (const auto& s : settings) {
    const std::string key(s.info->key);
    if (s.info->section.empty()) {
      if (root.has(key)) readSetting(root, s);
    } else if (const std::string name(s.info->section); root.has(name) && root[name].has(key)) {
      readSetting(root[name], s);
    }
  }
  const pipeline::ConfigProblem p = pipeline::checkConfig(c);
  if (!p.key.empty()) {
    const std::size_t dot = p.key.find('.');
    const std::string name = p.key.substr(0, dot);
    if (dot == std::string::npos || !root.has(name)) root.fail(p.key + ": " + p.what);
    root[name][p.key.substr(dot + 1)].fail(p.what);
  }
}

void readSettings(const YamlNode& root, Scenario& s) {
  pipeline::PlannerConfig c = plannerConfig(s);
  readConfig(root, c);
  s.seed = c.seed;
  s.task = c.task;
  s.algorithm = c.algorithm;
  auto& rs = s.reachability;
  rs.resolution = c.map.resolution;
  rs.samples = c.map.samples;
  rs.directions = c.map.directions;
  rs.seed = c.map.seed;
  s.clearance_given = root.has("task") && root["task"].has("clearance");
  if (s.task.clearance_exempt_links) {
    const YamlNode list = root["task"]["clearance_exempt_links"];
    for (std::size_t i = 0; i < s.task.clearance_exempt_links->size(); ++i) {
      const std::string& link = (*s.task.clearance_exempt_links)[i];
      if (s.robot->linkIndex(link) < 0) {
        list.at(i).fail("robot '" + s.robot->name() + "' has no link '" + link + "'");
      }
    }
  }
  if (root.has("reachability")) {
    const YamlNode r = root["reachability"];
    if (r.has("path")) {
      rs.path = r.dir() / r["path"].asString();
      std::error_code ec;
      // A missing map is reported when it is loaded; anything else that is not a regular file
      // of at most limits::kMaxMapFileBytes is refused now.
      if (std::filesystem::exists(rs.path, ec)) {
        try {
          limits::checkInputFile(rs.path, limits::kMaxMapFileBytes, "the map file");
        } catch (const ParseError& e) {
          r["path"].fail(e.what());
        }
      }
    }
    rs.resolution_given = r.has("resolution");
    rs.samples_given = r.has("samples");
    rs.directions_given = r.has("directions");
    rs.seed_given = r.has("seed");
  }
  checkJobSize(root, s);
}

}  // namespace

Scenario loadScenario(const std::filesystem::path& path) {
  return loadScenarioText(limits::readInputFile(path, limits::kMaxTextFileBytes), path);
}

Scenario loadScenarioText(const std::string& text, const std::filesystem::path& path) {
  const YamlNode root = YamlNode::loadText(text, path.string());
  root.allowOnly({"name", "robot", "seed", "environment", "targets", "placements", "task",
                  "algorithm", "reachability"});
  Scenario s;
  s.file = path;
  s.text = text;
  s.name = root.getString("name", path.parent_path().filename().string());
  s.robot_file = root.dir() / root["robot"].asString();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(s.robot_file, ec)) {
    root["robot"].fail("robot config '" + s.robot_file.string() + "' not found");
  }
  s.robot = loadRobotConfig(s.robot_file);
  readEnvironment(root, s);
  readTargets(root, s);
  readPlacements(root, s);
  readSettings(root, s);
  if (!s.clearance_given) s.task.clearance = s.algorithm.mode == "best" ? kBestModeClearance : 0.0;
  return s;
}

}  // namespace placecover::io
