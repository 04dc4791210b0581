#include "placecover/io/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "placecover/core/error.hpp"
#include "placecover/core/limits.hpp"
#include "placecover/geometry/se3.hpp"
#include "placecover/io/robot_config.hpp"
#include "placecover/io/yaml_util.hpp"
#include "placecover/pipeline/settings.hpp"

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
  const double points = s.config.algorithm.target_points;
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

// The settings of a scenario file for pipeline::applySettings: `seed` and the sections task,
// algorithm and reachability.
class YamlSettings final : public pipeline::SettingReader {
 public:
  explicit YamlSettings(const YamlNode& root) : root_(root) {}

  bool has(const pipeline::SettingRow& row) const override {
    const std::string section(row.section());
    const std::string key(row.key());
    if (section.empty()) return root_.has(key);
    return root_.has(section) && root_[section].has(key);
  }

  void read(const pipeline::SettingRow& row, const pipeline::SettingRef& ref) override {
    const YamlNode v = node(row);
    std::visit(
        [&](auto* p) {
          using T = std::remove_pointer_t<decltype(p)>;
          if constexpr (std::is_same_v<T, std::string>) {
            *p = v.asString();
          } else if constexpr (std::is_same_v<T, bool>) {
            *p = v.asBool();
          } else if constexpr (std::is_same_v<T, double>) {
            *p = v.asDouble();
          } else if constexpr (std::is_same_v<T, int>) {
            *p = v.asInt();
          } else if constexpr (std::is_same_v<T, pipeline::NameList>) {
            *p = v.asStringList();
          } else {
            *p = v.asUint64();
          }
        },
        ref);
  }

  [[noreturn]] void fail(std::string_view path, const std::string& what) const override {
    const std::size_t dot = path.find('.');
    const std::string section(path.substr(0, dot));
    if (dot == std::string_view::npos) {
      if (root_.has(section)) root_[section].fail(what);
      root_.fail(std::string(path) + ": " + what);
    }
    if (!root_.has(section)) root_.fail(std::string(path) + ": " + what);
    root_[section][std::string(path.substr(dot + 1))].fail(what);
  }

 private:
  YamlNode node(const pipeline::SettingRow& row) const {
    const std::string key(row.key());
    return row.section().empty() ? root_[key] : root_[std::string(row.section())][key];
  }

  const YamlNode& root_;
};

// `mission:` (docs/scenario-format.md): where the base starts, whether it returns, the objective
// and the leg planner's budgets.
void readMission(const YamlNode& root, Scenario& s) {
  if (!root.has("mission")) return;
  const YamlNode m = root["mission"];
  if (!m.isMap()) m.fail("expected a mapping (start, return, objective, ...)");
  m.allowOnly({"start", "return", "objective", "leg_time_limit", "leg_max_samples"});
  mission::MissionSpec& spec = s.mission;
  spec.given = true;
  if (m.has("start")) {
    spec.has_start = true;
    spec.start = readPlanarPose(m["start"]);
  }
  spec.return_to_start = m.getBool("return", false);
  if (spec.return_to_start && !spec.has_start) {
    m["return"].fail("is true but 'start' is missing (the base returns to the start)");
  }
  spec.objective = m.getString("objective", "placements");
  if (spec.objective != "placements" && spec.objective != "time") {
    m["objective"].fail("unknown objective '" + spec.objective + "' (expected placements | time)");
  }
  spec.leg_time_limit = m.getDoubleIn("leg_time_limit", spec.leg_time_limit,
                                      {0.0, limits::kMaxEdgeTimeLimit, true, "s"});
  if (m.has("leg_max_samples")) {
    spec.leg_max_samples = m["leg_max_samples"].asUint64();
    if (spec.leg_max_samples > limits::kMaxEdgeSamples) {
      m["leg_max_samples"].fail("expected at most " + std::to_string(limits::kMaxEdgeSamples));
    }
  }
}

void readSettings(const YamlNode& root, Scenario& s) {
  for (const char* name : {"task", "algorithm", "reachability"}) {
    if (!root.has(name)) continue;
    std::vector<std::string> keys = pipeline::sectionKeys(name);
    if (std::string_view(name) == "reachability") keys.emplace_back("path");  // io's own key
    root[name].allowOnly(keys);
  }
  YamlSettings reader(root);
  pipeline::applySettings(s.config, reader, s.given);
  const auto& exempt = s.config.task.clearance_exempt_links;
  if (exempt) {
    const YamlNode list = root["task"]["clearance_exempt_links"];
    for (std::size_t i = 0; i < exempt->size(); ++i) {
      const std::string& link = (*exempt)[i];
      if (s.robot->linkIndex(link) < 0) {
        list.at(i).fail("robot '" + s.robot->name() + "' has no link '" + link + "'");
      }
    }
  }
  if (root.has("reachability") && root["reachability"].has("path")) {
    const YamlNode r = root["reachability"];
    s.map_path = r.dir() / r["path"].asString();
    std::error_code ec;
    // A missing map is reported when it is loaded; anything else that is not a regular file
    // of at most limits::kMaxMapFileBytes is refused now.
    if (std::filesystem::exists(s.map_path, ec)) {
      try {
        limits::checkInputFile(s.map_path, limits::kMaxMapFileBytes, "the map file");
      } catch (const ParseError& e) {
        r["path"].fail(e.what());
      }
    }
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
                  "algorithm", "reachability", "mission"});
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
  readMission(root, s);
  return s;
}

}  // namespace placecover::io
