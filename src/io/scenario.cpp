#include "placecover/io/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "placecover/core/error.hpp"
#include "placecover/geometry/se3.hpp"
#include "placecover/io/robot_config.hpp"
#include "placecover/io/yaml_util.hpp"

namespace placecover::io {

namespace {

Eigen::Isometry3d readPose(const YamlNode& n) {
  return geometry::poseFromXyzRpy(n.getVector3("xyz", Eigen::Vector3d::Zero()), n.getRpy("rpy"));
}

double positive(const YamlNode& n, const std::string& key, double fallback) {
  const double v = n.getDouble(key, fallback);
  if (!(v > 0.0)) n[key].fail("must be > 0, got " + std::to_string(v));
  return v;
}

int atLeast(const YamlNode& n, const std::string& key, int fallback, int lo) {
  const int v = n.getInt(key, fallback);
  if (v < lo) n[key].fail("must be >= " + std::to_string(lo) + ", got " + std::to_string(v));
  return v;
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
    const Eigen::Vector3d size = b["size"].asVector3();
    if ((size.array() <= 0.0).any()) b["size"].fail("every extent must be > 0");
    mesh = geometry::makeBox(size);
  } else if (n.has("mesh")) {
    const auto file = n.dir() / n["mesh"].asString();
    mesh = geometry::loadMesh(file, n.getVector3("scale", Eigen::Vector3d::Ones()));
  } else {
    if (!allow_rectangle) n.fail("'rectangle' is only allowed for targets");
    const YamlNode r = n["rectangle"];
    r.allowOnly({"size"});
    const Eigen::Vector2d size = r["size"].asVector2();
    if ((size.array() <= 0.0).any()) r["size"].fail("both extents must be > 0");
    const double hx = size.x() / 2;
    const double hy = size.y() / 2;
    mesh.vertices = {{-hx, -hy, 0}, {hx, -hy, 0}, {hx, hy, 0}, {-hx, hy, 0}};
    mesh.triangles = {{0, 1, 2}, {0, 2, 3}};  // normal +z of the rectangle frame
  }
  mesh.transform(readPose(n));
  return mesh;
}

void readEnvironment(const YamlNode& root, Scenario& s) {
  if (!root.has("environment")) return;
  const YamlNode env = root["environment"];
  if (!env.isSequence()) env.fail("expected a list");
  for (std::size_t i = 0; i < env.size(); ++i) {
    const YamlNode e = env.at(i);
    e.allowOnly({"name", "box", "mesh", "scale", "xyz", "rpy"});
    collision::EnvironmentMesh m;
    m.name = e.getString("name", "environment_" + std::to_string(i));
    m.mesh = readShape(e, false);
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

void readPlacements(const YamlNode& root, Scenario& s) {
  const YamlNode p = root["placements"];
  p.allowOnly({"poses", "grid"});
  if (p.has("poses")) {
    const YamlNode poses = p["poses"];
    if (!poses.isSequence()) poses.fail("expected a list of [x, y, yaw]");
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const Eigen::Vector3d v = poses.at(i).asVector3();
      poses.at(i).warnIfDegrees(v.z());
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
      r.min = g["min"].asVector2();
      r.max = g["max"].asVector2();
      if ((r.max.array() < r.min.array()).any()) g["max"].fail("must be >= min on both axes");
      r.spacing = positive(g, "spacing", 1.0);
      r.yaw_count = atLeast(g, "yaw_count", 8, 1);
      r.yaw_offset = g.getDouble("yaw_offset", 0.0);
      if (g.has("yaw_offset")) g["yaw_offset"].warnIfDegrees(r.yaw_offset);
      s.regions.push_back(r);
    }
  }
  if (s.explicit_poses.empty() && s.regions.empty()) {
    p.fail("needs 'poses' or 'grid' with at least one placement");
  }
}

std::string oneOf(const YamlNode& n, const std::string& key, const std::string& fallback,
                  const std::vector<std::string>& names) {
  std::string v = n.getString(key, fallback);
  if (std::find(names.begin(), names.end(), v) == names.end()) {
    std::string list;
    for (const auto& name : names) list += (list.empty() ? "" : " | ") + name;
    n[key].fail("unknown name '" + v + "' (expected " + list + ")");
  }
  return v;
}

// mode, selector, relation and the verified relation's settings (docs/scenario-format.md).
void readStrategy(const YamlNode& a, AlgorithmSettings& al) {
  al.mode = oneOf(a, "mode", al.mode, {"paper", "best"});
  const bool paper = al.mode == "paper";
  al.selector = oneOf(a, "selector", paper ? "greedy" : "lazy", {"greedy", "lazy", "ilp"});
  const std::string map_relation = al.orientation_aware ? "map_oriented" : "map";
  al.relation =
      oneOf(a, "relation", paper ? map_relation : "verified", {"map", "map_oriented", "verified"});
  if (a.has("orientation_aware") && al.relation != "verified" && al.relation != map_relation) {
    a["relation"].fail("contradicts orientation_aware");
  }
  if (paper && (al.selector != "greedy" || al.relation == "verified")) {
    a["mode"].fail("paper uses selector greedy with relation map or map_oriented");
  }
  if (al.selector != "greedy" && al.relation != "verified") {
    a["selector"].fail(al.selector + " needs relation verified, got " + al.relation);
  }
  al.improve = oneOf(a, "improve", paper ? "none" : al.improve, {"none", "ilp"});
  if (al.improve != "none" && al.relation != "verified") {
    a["improve"].fail(al.improve + " needs relation verified, got " + al.relation);
  }
  al.edges = oneOf(a, "edges", paper ? "birrt_eager" : al.edges, {"birrt_eager", "birrt_lazy"});
  al.tour = oneOf(a, "tour", paper ? "mst" : al.tour, {"mst", "exact_2opt"});
  al.shortcut_cost =
      oneOf(a, "shortcut_cost", paper ? "joint" : al.shortcut_cost, {"joint", "tool"});
  if (paper && al.shortcut_cost != "joint") {
    a["shortcut_cost"].fail("mode paper shortcuts by joint-space length (joint)");
  }
  al.prune_guards = a.getBool("prune_guards", !paper && al.prune_guards);
  if (paper && (al.edges != "birrt_eager" || al.tour != "mst" || al.prune_guards)) {
    a["mode"].fail("paper uses edges birrt_eager, tour mst and no guard pruning");
  }
  al.reach_dilation = atLeast(a, "reach_dilation", al.reach_dilation, 0);
  if (al.reach_dilation > 8) a["reach_dilation"].fail("must be <= 8");
  al.verify_ik_attempts = atLeast(a, "verify_ik_attempts", al.verify_ik_attempts, 1);
  if (al.verify_ik_attempts > 1000) a["verify_ik_attempts"].fail("must be <= 1000");
  al.prune_redundant = a.getBool("prune_redundant", !paper && al.prune_redundant);
  if (paper && al.prune_redundant) a["prune_redundant"].fail("mode paper does not prune");
  al.ilp_time_limit = positive(a, "ilp_time_limit", al.ilp_time_limit);
}

void readSettings(const YamlNode& root, Scenario& s) {
  if (root.has("task")) {
    const YamlNode t = root["task"];
    t.allowOnly({"coverage_radius", "normal_tolerance", "standoff", "clearance"});
    s.task.coverage_radius = positive(t, "coverage_radius", s.task.coverage_radius);
    s.task.normal_tolerance = positive(t, "normal_tolerance", s.task.normal_tolerance);
    if (s.task.normal_tolerance > std::numbers::pi) {
      t["normal_tolerance"].fail("must be <= pi");
    }
    s.task.standoff = t.getDouble("standoff", s.task.standoff);
    if (s.task.standoff < 0) t["standoff"].fail("must be >= 0");
    s.clearance_given = t.has("clearance");
    s.task.clearance = t.getDouble("clearance", s.task.clearance);  // finite (asDouble)
    if (!(s.task.clearance >= 0.0)) {
      t["clearance"].fail("must be >= 0, got " + std::to_string(s.task.clearance));
    }
  }
  if (root.has("algorithm")) {
    const YamlNode a = root["algorithm"];
    a.allowOnly({"target_points",
                 "lambda",
                 "orientation_aware",
                 "n_guards",
                 "f_max",
                 "edge_time_limit",
                 "simplification_steps",
                 "max_placements",
                 "coverage_target",
                 "edge_max_samples",
                 "edge_check_step",
                 "mode",
                 "selector",
                 "relation",
                 "improve",
                 "edges",
                 "tour",
                 "shortcut_cost",
                 "prune_guards",
                 "reach_dilation",
                 "verify_ik_attempts",
                 "prune_redundant",
                 "ilp_time_limit"});
    auto& al = s.algorithm;
    al.target_points = atLeast(a, "target_points", al.target_points, 1);
    al.lambda = a.getDouble("lambda", al.lambda);
    if (al.lambda < 0.0 || al.lambda >= 1.0) a["lambda"].fail("must be in [0, 1)");
    al.orientation_aware = a.getBool("orientation_aware", al.orientation_aware);
    al.n_guards = atLeast(a, "n_guards", al.n_guards, 1);
    al.f_max = atLeast(a, "f_max", al.f_max, 1);
    al.edge_time_limit = positive(a, "edge_time_limit", al.edge_time_limit);
    al.simplification_steps = atLeast(a, "simplification_steps", al.simplification_steps, 0);
    al.max_placements = atLeast(a, "max_placements", al.max_placements, 0);
    al.coverage_target = a.getDouble("coverage_target", al.coverage_target);
    if (!(al.coverage_target > 0.0 && al.coverage_target <= 1.0)) {
      a["coverage_target"].fail("must be in (0, 1]");
    }
    if (a.has("edge_max_samples")) al.edge_max_samples = a["edge_max_samples"].asUint64();
    al.edge_check_step = positive(a, "edge_check_step", al.edge_check_step);
    readStrategy(a, al);
  }
  if (root.has("reachability")) {
    const YamlNode r = root["reachability"];
    r.allowOnly({"path", "resolution", "samples", "directions", "seed"});
    auto& rs = s.reachability;
    if (r.has("path")) rs.path = r.dir() / r["path"].asString();
    rs.resolution = positive(r, "resolution", rs.resolution);
    if (r.has("samples")) rs.samples = r["samples"].asUint64();
    rs.directions = atLeast(r, "directions", rs.directions, 1);
    if (r.has("seed")) rs.seed = r["seed"].asUint64();
    rs.resolution_given = r.has("resolution");
    rs.samples_given = r.has("samples");
    rs.directions_given = r.has("directions");
    rs.seed_given = r.has("seed");
  }
  if (root.has("seed")) s.seed = root["seed"].asUint64();
}

}  // namespace

Scenario loadScenario(const std::filesystem::path& path) {
  const YamlNode root = YamlNode::loadFile(path);
  root.allowOnly({"name", "robot", "seed", "environment", "targets", "placements", "task",
                  "algorithm", "reachability"});
  Scenario s;
  s.file = path;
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
