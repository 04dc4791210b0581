#include "placecover/io/report.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "placecover/core/atomic_file.hpp"
#include "placecover/core/error.hpp"
#include "placecover/core/limits.hpp"
#include "placecover/core/log.hpp"
#include "placecover/io/solution_json.hpp"
#include "report_internal.hpp"

namespace placecover::io {

namespace fs = std::filesystem;
using nlohmann::json;
using report_detail::JsonReader;
using report_detail::readJsonFile;
using report_detail::rounded;

namespace {

Eigen::Isometry3d readPose(const JsonReader& j) {
  const auto q = j["quaternion_wxyz"].numbers();
  if (q.size() != 4) j["quaternion_wxyz"].fail("expected 4 numbers");
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(j["x"].number(), j["y"].number(), j["z"].number());
  return X;
}

json poseJson(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  return {
      {"position",
       {rounded(X.translation().x()), rounded(X.translation().y()), rounded(X.translation().z())}},
      {"quaternion_xyzw",
       {rounded(q.x(), 1e-9), rounded(q.y(), 1e-9), rounded(q.z(), 1e-9), rounded(q.w(), 1e-9)}}};
}

// The scenario a report shows and the YAML it was built from.
struct ReportScenario {
  Scenario scenario;
  std::string text;
  bool recorded = false;  ///< text is the solution's inputs.scenario.text
  fs::path disk;          ///< the scenario file on disk now (empty: none found)
};

bool hasRecordedText(const JsonReader& doc) {
  return doc.has("inputs") && doc["inputs"].has("scenario") &&
         doc["inputs"]["scenario"].has("text");
}

// scenario.file as given (relative to the working folder), else relative to the solution's
// folder, else the absolute inputs.scenario.path; empty when none exists.
fs::path locateScenario(const JsonReader& doc, const fs::path& file) {
  const fs::path named = doc["scenario"]["file"].string();
  std::vector<fs::path> candidates{named};
  if (named.is_relative()) candidates.push_back(file.parent_path() / named);
  if (doc.has("inputs") && doc["inputs"].has("scenario")) {
    candidates.emplace_back(doc["inputs"]["scenario"]["path"].string());
  }
  std::error_code ec;
  for (const auto& c : candidates) {
    if (fs::exists(c, ec)) return c;
  }
  return {};
}

ReportScenario loadScenarioOf(const JsonReader& doc, const fs::path& file,
                              const ReportOptions& opt) {
  ReportScenario out;
  out.recorded = opt.scenario.empty() && hasRecordedText(doc);
  out.disk = opt.scenario.empty() ? locateScenario(doc, file) : opt.scenario;
  if (out.disk.empty() && !out.recorded) {
    doc["scenario"]["file"].fail("scenario file '" + doc["scenario"]["file"].string() +
                                 "' not found (pass --scenario FILE)");
  }
  try {
    if (out.recorded) {
      out.text = doc["inputs"]["scenario"]["text"].string();
      const fs::path origin =
          out.disk.empty() ? fs::path(doc["inputs"]["scenario"]["path"].string()) : out.disk;
      out.scenario = loadScenarioText(out.text, origin);
    } else {
      out.scenario = loadScenario(out.disk);
      out.text = tryReadFile(out.disk).value_or("");
    }
  } catch (const ParseError& e) {
    throw ParseError(file.string(), std::string("cannot load its scenario: ") + e.what());
  }
  return out;
}

// @p p relative to the working folder when it lies inside it.
std::string shownPath(const fs::path& p) {
  std::error_code ec;
  const fs::path cwd = fs::current_path(ec);
  if (ec || p.is_relative()) return p.string();
  const fs::path rel = p.lexically_proximate(cwd);
  return rel.empty() || *rel.begin() == ".." ? p.string() : rel.string();
}

// One line per recorded input file that is missing or whose content differs now.
std::vector<std::string> inputWarnings(const JsonReader& doc, const ReportScenario& rs) {
  std::vector<std::string> lines;
  if (!doc.has("inputs")) return lines;
  const JsonReader in = doc["inputs"];
  const std::string algorithm = in["hash_algorithm"].string();
  if (algorithm != kInputHashAlgorithm) {
    lines.push_back("warning: cannot check the plan's input files: unknown hash algorithm '" +
                    algorithm + "' (expected " + kInputHashAlgorithm + ")");
    return lines;
  }
  const std::vector<InputFile> now = scenarioInputFiles(rs.scenario, rs.text);
  // The file of @p role (the @p nth of it) the report reads now, else the recorded one.
  const auto current = [&](const std::string& role, std::size_t nth, const fs::path& recorded) {
    if (role == "scenario") return rs.disk.empty() ? recorded : rs.disk;
    for (const auto& f : now) {
      if (f.role == role && nth-- == 0) return f.path;
    }
    return recorded;
  };
  const auto check = [&](const JsonReader& entry, const std::string& role, std::size_t nth) {
    const std::string recorded = entry["hash"].string();
    const fs::path path = current(role, nth, fs::path(entry["path"].string()));
    std::string use;
    if (role == "scenario") {
      use = rs.recorded ? "the report uses the plan's scenario text"
                        : "the report uses this file, not the plan's scenario";
    } else {
      use = std::string(rs.recorded ? "the report uses the plan's scenario text but "
                                    : "the report uses ") +
            (role == "mesh" ? "the current mesh file" : "the current robot files");
    }
    const std::string shown = shownPath(path);
    const auto digest = digestFile(path);
    if (!digest) {
      lines.push_back("warning: " + shown + " is missing (recorded hash " + recorded + "); " + use);
    } else if (const std::string& hash = digest->hash; hash != recorded) {
      const bool other = role == "scenario" && !rs.recorded;
      lines.push_back("warning: " + shown +
                      (other ? " differs from the plan's scenario" : " changed since the plan") +
                      " (recorded hash " + recorded + ", now " + hash + "); " + use);
    }
  };
  for (const char* role : {"scenario", "robot_config", "urdf", "srdf"}) {
    if (in.has(role)) check(in[role], role, 0);
  }
  if (in.has("meshes")) {
    const JsonReader meshes = in["meshes"];
    for (std::size_t i = 0; i < meshes.size(); ++i) check(meshes.at(i), "mesh", i);
  }
  return lines;
}

// The task settings the plan used: its `config`, else the scenario's.
coverage::TaskSettings planTask(const JsonReader& doc, const Scenario& sc) {
  coverage::TaskSettings task = sc.config.task;
  if (!doc.has("config") || !doc["config"].has("task")) return task;
  const JsonReader t = doc["config"]["task"];
  if (t.has("coverage_radius")) task.coverage_radius = t["coverage_radius"].number();
  if (t.has("standoff")) task.standoff = t["standoff"].number();
  return task;
}

json metricsJson(const JsonReader& m) {
  json out = json::object();
  for (const char* key : {"partial_solutions", "guards", "path_length_m", "coverage",
                          "target_points", "covered_points"}) {
    out[key] = m[key].number();
  }
  json rt = json::object();
  const JsonReader r = m["runtime_s"];
  for (const char* key :
       {"total", "reachability", "guard_sampling", "trajectory_planning", "tsp"}) {
    rt[key] = r[key].number();
  }
  for (const char* key : {"map_load_or_build", "setup", "verification", "timing"}) {
    if (r.has(key)) rt[key] = r[key].number();
  }
  out["runtime_s"] = rt;
  for (const char* key :
       {"candidate_poses", "candidate_poses_total", "poses_considered", "execution_time_s"}) {
    if (m.has(key)) out[key] = m[key].number();
  }
  return out;
}

// The solution's swept-coverage map (docs/solution-format.md "Swept coverage") for the report:
// null when the solution has none. Its cells must fit the scenario's target surfaces (the cell
// grid of every triangle is rebuilt from them in the viewer), else the solution belongs to another
// scenario.
json coverageMapJson(const JsonReader& doc, const Scenario& sc) {
  if (!doc.has("coverage_map")) return nullptr;
  const JsonReader c = doc["coverage_map"];
  const JsonReader subs = c["subdivisions"];
  std::size_t triangles = 0;
  for (const auto& t : sc.targets) triangles += t.mesh.size();
  if (subs.size() != triangles) {
    subs.fail("expected one entry per target-surface triangle (" + std::to_string(triangles) +
              "), got " + std::to_string(subs.size()));
  }
  std::vector<std::int64_t> n(subs.size());
  std::size_t cells = 0;
  for (std::size_t i = 0; i < n.size(); ++i) {
    n[i] = subs.at(i).integer();
    if (n[i] < 1 || n[i] > 4096) subs.at(i).fail("expected an integer in [1, 4096]");
    cells += static_cast<std::size_t>(n[i] * n[i]);
  }
  const JsonReader h = c["hits"];
  if (h.size() != cells) {
    h.fail("expected one entry per cell (" + std::to_string(cells) + "), got " +
           std::to_string(h.size()));
  }
  std::vector<std::int64_t> hits(cells);
  for (std::size_t i = 0; i < cells; ++i) {
    // Up to 200 000 cells: the reader (and its key path) only for what is not a plain integer.
    const json& v = h.raw()[i];
    hits[i] = v.is_number_integer() ? v.get<std::int64_t>() : h.at(i).integer();
    if (hits[i] < 0) h.at(i).fail("expected a count >= 0");
  }
  const JsonReader m = doc["metrics"];
  json out = {{"footprint", c["footprint"].string()},
              {"width_m", c["width_m"].number()},
              {"subdivisions", n},
              {"hits", hits}};
  for (const char* key : {"swept_coverage", "overlap", "uncovered_area_m2", "target_area_m2"}) {
    out[key] = m.has(key) ? json(m[key].number()) : json(nullptr);
  }
  return out;
}

json targetsJson(const JsonReader& pts, std::vector<int>& cover) {
  json p = json::array(), n = json::array();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto pi = pts.at(i)["p"].numbers(), ni = pts.at(i)["n"].numbers();
    if (pi.size() != 3 || ni.size() != 3) pts.at(i).fail("expected p and n of 3 numbers");
    for (int k = 0; k < 3; ++k) {
      p.push_back(rounded(pi[static_cast<std::size_t>(k)]));
      n.push_back(rounded(ni[static_cast<std::size_t>(k)], 1e-4));
    }
  }
  cover.assign(pts.size(), -1);
  return {{"count", pts.size()}, {"positions", p}, {"normals", n}};
}

json candidatesJson(const JsonReader& c) {
  const JsonReader cols = c["columns"];
  std::vector<std::string> names;
  for (std::size_t i = 0; i < cols.size(); ++i) names.push_back(cols.at(i).string());
  const auto col = [&](const std::string& name) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == name) return i;
    }
    cols.fail("has no column '" + name + "'");
  };
  const std::size_t ix = col("x"), iy = col("y"), iyaw = col("yaw"), ir = col("initial_reachable");
  json x = json::array(), y = json::array(), yaw = json::array(), reach = json::array();
  const JsonReader rows = c["rows"];
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto r = rows.at(i).numbers();
    if (r.size() != names.size()) rows.at(i).fail("expected one value per column");
    x.push_back(rounded(r[ix], 1e-4));
    y.push_back(rounded(r[iy], 1e-4));
    yaw.push_back(rounded(r[iyaw], 1e-5));
    reach.push_back(r[ir]);
  }
  return {{"count", rows.size()}, {"x", x}, {"y", y}, {"yaw", yaw}, {"reach", reach}};
}

json placementJson(const JsonReader& part, std::size_t k, const robot::RobotModel& model,
                   double standoff, std::vector<int>& cover, double target_count,
                   const ReportOptions& opt) {
  const Eigen::Isometry3d X_WB = readPose(part["base_pose"]);
  json guards = json::array();
  const JsonReader gs = part["guards"];
  for (std::size_t g = 0; g < gs.size(); ++g) {
    const auto p = gs.at(g)["end_effector"].numbers();
    if (p.size() != 3) gs.at(g)["end_effector"].fail("expected 3 numbers");
    for (double v : p) guards.push_back(rounded(v));
  }
  std::size_t fresh = 0;
  const JsonReader cov = part["covered_points"];
  for (std::size_t i = 0; i < cov.size(); ++i) {
    const std::int64_t id = cov.at(i).integer();
    if (id < 0 || id >= static_cast<std::int64_t>(cover.size())) cov.at(i).fail("no such target");
    int& c = cover[static_cast<std::size_t>(id)];
    if (c < 0) {
      c = static_cast<int>(k);
      ++fresh;
    }
  }
  const JsonReader wps = part["trajectory"]["waypoints"];
  std::vector<Eigen::VectorXd> q(wps.size());
  for (std::size_t i = 0; i < q.size(); ++i) {
    const auto v = wps.at(i).numbers();
    if (v.size() != static_cast<std::size_t>(model.numPlanning())) {
      wps.at(i).fail("expected " + std::to_string(model.numPlanning()) + " joint values, got " +
                     std::to_string(v.size()));
    }
    q[i] = Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  }
  const JsonReader bp = part["base_pose"], rt = part["runtime_s"];
  const double covered_total = part["covered_total"].number();
  std::vector<double> times;  // the timed trajectory's, for playback in real time
  if (part["trajectory"].has("timing")) {
    times = part["trajectory"]["timing"]["waypoint_time_s"].numbers();
  }
  json out = report_detail::motionData(model, X_WB, q, standoff, times);
  out.update(json{{"index", k},
                  {"pose_index", part["pose_index"].integer()},
                  {"pose",
                   {{"x", bp["x"].number()},
                    {"y", bp["y"].number()},
                    {"z", bp["z"].number()},
                    {"yaw", bp["yaw"].number()}}},
                  {"root", poseJson(X_WB * model.X_BR())},
                  {"reachable_points", part["reachable_points"].number()},
                  {"guard_count", gs.size()},
                  {"guards", guards},
                  {"covered_points", cov.size()},
                  {"covered_new", fresh},
                  {"covered_total", covered_total},
                  {"coverage_after", target_count > 0 ? covered_total / target_count : 0.0},
                  {"path_length_m", part["path_length_m"].number()},
                  {"elapsed_s", part["elapsed_s"].number()},
                  {"runtime_s",
                   {{"guard_sampling", rt["guard_sampling"].number()},
                    {"trajectory_planning", rt["trajectory_planning"].number()},
                    {"tsp", rt["tsp"].number()}}}});
  if (part.has("execution_time_s")) out["execution_time_s"] = part["execution_time_s"].number();
  if (part.has("process_segments")) {
    // task.process raster: the tool focus along each process segment (tool pose + standoff along
    // the tool axis), for the report's raster layer.
    json paths = json::array();
    const JsonReader segs = part["process_segments"];
    for (std::size_t i = 0; i < segs.size(); ++i) {
      const JsonReader poses = segs.at(i)["tool_poses"];
      json flat = json::array();
      for (std::size_t j = 0; j < poses.size(); ++j) {
        const std::vector<double> x = poses.at(j).numbers();
        const Eigen::Quaterniond o(x.size() == 7 ? x[6] : 0.0, x.size() == 7 ? x[3] : 0.0,
                                   x.size() == 7 ? x[4] : 0.0, x.size() == 7 ? x[5] : 0.0);
        if (x.size() != 7 || o.norm() < 1e-9) {
          poses.at(j).fail("expected [x, y, z, qx, qy, qz, qw] with a non-zero quaternion");
        }
        const Eigen::Vector3d f =
            Eigen::Vector3d(x[0], x[1], x[2]) + standoff * (o.normalized() * model.tool().axis_T);
        for (int d = 0; d < 3; ++d) flat.push_back(rounded(f[d]));
      }
      paths.push_back(std::move(flat));
    }
    out["process_paths"] = std::move(paths);
  }
  if (opt.speed_chart && part["trajectory"].has("timing")) {
    json chart = opt.speed_chart(
        report_detail::storedTrajectoryOf(part, static_cast<std::size_t>(model.numPlanning())));
    for (auto& t : chart["t"]) t = rounded(t.get<double>(), 1e-4);
    for (auto& joint : chart["ratio"]) {
      for (auto& r : joint) r = rounded(r.get<double>(), 1e-4);
    }
    out["speed"] = std::move(chart);
  }
  return out;
}

// The mission block (docs/report.md): order, legs with their timed paths, the times; null
// without a mission.
json missionJson(const JsonReader& doc, const json& placements, const robot::RobotModel& model) {
  if (!doc.has("mission") || doc["mission"].raw().is_null()) return nullptr;
  const JsonReader m = doc["mission"];
  const auto n = static_cast<std::int64_t>(placements.size());
  json order = json::array();
  const JsonReader o = m["order"];
  for (std::size_t i = 0; i < o.size(); ++i) {
    const std::int64_t k = o.at(i).integer();
    if (k < 0 || k >= n) o.at(i).fail("no such partial solution");
    order.push_back(k);
  }
  json legs = json::array();
  const JsonReader ls = m["legs"];
  for (std::size_t i = 0; i < ls.size(); ++i) {
    const JsonReader l = ls.at(i);
    const std::int64_t from = l["from"].integer(), to = l["to"].integer();
    for (const auto& [key, k] : {std::pair{"from", from}, std::pair{"to", to}}) {
      if (k < -1 || k >= n) l[key].fail("no such partial solution");
    }
    const std::int64_t placed = to >= 0 ? to : from;
    json leg = {
        {"from", from},
        {"to", to},
        {"status", l["status"].string()},
        {"length_m", l["length_m"].number()},
        {"time_s", l["time_s"].raw().is_null() ? json(nullptr) : json(l["time_s"].number())},
        {"z", placed >= 0 ? placements[static_cast<std::size_t>(placed)]["pose"]["z"] : json(0.0)}};
    json path = json::array(), times = json::array();
    const JsonReader ps = l["path"];
    for (std::size_t j = 0; j < ps.size(); ++j) {
      const auto p = ps.at(j).numbers();
      if (p.size() != 3) ps.at(j).fail("expected [x, y, yaw]");
      path.push_back(rounded(p[0]));
      path.push_back(rounded(p[1]));
      path.push_back(rounded(p[2], 1e-6));
    }
    if (l.has("path_time_s")) {
      const auto t = l["path_time_s"].numbers();
      if (t.size() != ps.size()) l["path_time_s"].fail("expected one time per path pose");
      for (double v : t) times.push_back(rounded(v, 1e-4));
    }
    leg["path"] = std::move(path);
    leg["times"] = std::move(times);
    legs.push_back(std::move(leg));
  }
  const auto opt = [&](const char* key) {
    return m.has(key) && !m[key].raw().is_null() ? json(m[key].number()) : json(nullptr);
  };
  return {{"objective", m["objective"].string()},
          {"motion", m["motion"].string()},
          {"order", order},
          {"legs", legs},
          {"complete", m.has("complete") ? m["complete"].raw() : json(true)},
          {"setup_time_s", m["setup_time_s"].number()},
          {"setup_per_placement_s",
           n > 0 ? json(m["setup_time_s"].number() / static_cast<double>(n)) : json(0.0)},
          {"base_travel_time_s", m["base_travel_time_s"].number()},
          {"arm_time_s", m["arm_time_s"].number()},
          {"total_time_s", m["total_time_s"].number()},
          {"travel_lower_bound_s", opt("travel_lower_bound_s")},
          {"base_to_root", poseJson(model.X_BR())}};
}

json seriesFromSolution(const json& placements) {
  json k = json::array(), mean = json::array(), points = json::array();
  for (const auto& p : placements) {
    k.push_back(p["index"].get<int>() + 1);
    mean.push_back(p["coverage_after"]);
    points.push_back({p["elapsed_s"], p["coverage_after"]});
  }
  return {{"fig7", {{"k", k}, {"mean", mean}, {"std", nullptr}, {"runs", 1}}},
          {"fig8", {{"points", points}, {"runs", 1}}}};
}

json evaluationData(const json& summary, const fs::path& file, const ReportOptions& opt) {
  const JsonReader doc(summary, file.string());
  const fs::path rel = doc["solution"].string();
  const fs::path solution_file = rel.is_absolute() ? rel : file.parent_path() / rel;
  json data = solutionReportData(readJsonFile(solution_file), solution_file, opt);
  json metrics = json::object();
  const JsonReader m = doc["metrics"];
  for (const auto& [key, value] : m.raw().items()) {
    if (value.is_object()) {
      metrics[key] = {{"mean", m[key]["mean"].number()}, {"std", m[key]["std"].number()}};
    }
  }
  const JsonReader f7 = doc["fig7"];
  const auto k = f7["k"].numbers(), mean = f7["mean"].numbers(), sd = f7["std"].numbers();
  if (mean.size() != k.size() || sd.size() != k.size()) f7.fail("k, mean, std differ in length");
  json pts = json::array();
  const JsonReader p8 = doc["fig8"]["points"];
  for (std::size_t i = 0; i < p8.size(); ++i) {
    const auto xy = p8.at(i).numbers();
    if (xy.size() != 2) p8.at(i).fail("expected [runtime_s, coverage]");
    pts.push_back({xy[0], xy[1]});
  }
  const auto runs = doc["runs"].integer();
  data["kind"] = "evaluation";
  data["source"] = file.string();
  data["evaluation"] = {{"runs", runs}, {"metrics", metrics}, {"solution", rel.string()}};
  data["charts"] = {{"fig7", {{"k", k}, {"mean", mean}, {"std", sd}, {"runs", runs}}},
                    {"fig8", {{"points", pts}, {"runs", runs}}},
                    {"run", data["charts"]}};
  return data;
}

void replaceAll(std::string& s, std::string_view from, std::string_view to) {
  for (auto pos = s.find(from); pos != std::string::npos; pos = s.find(from, pos + to.size())) {
    s.replace(pos, from.size(), to);
  }
}

}  // namespace

json solutionReportData(const json& solution, const fs::path& file, const ReportOptions& opt) {
  const JsonReader doc(solution, file.string());
  if (doc["format"].string() != "placecover-solution") {
    doc["format"].fail("expected \"placecover-solution\"");
  }
  const ReportScenario rs = loadScenarioOf(doc, file, opt);
  const Scenario& sc = rs.scenario;
  const coverage::TaskSettings task = planTask(doc, sc);
  const JsonReader names = doc["joint_names"];
  std::vector<std::string> joints;
  for (std::size_t i = 0; i < names.size(); ++i) joints.push_back(names.at(i).string());
  if (joints != sc.robot->planningJointNames()) {
    names.fail("do not match the planning joints of robot '" + sc.robot->name() + "'");
  }
  json data;
  data["format"] = kReportFormat;
  data["version"] = kReportVersion;
  data["kind"] = "solution";
  data["source"] = file.string();
  const JsonReader s = doc["scenario"];
  data["scenario"] = {{"name", s["name"].string()},
                      {"file", s["file"].string()},
                      {"robot", s["robot"].string()},
                      {"seed", s["seed"].number()}};
  data["task"] = {{"coverage_radius", task.coverage_radius}, {"standoff", task.standoff}};
  data["metrics"] = metricsJson(doc["metrics"]);
  if (doc.has("bound")) {
    const JsonReader b = doc["bound"];
    if (b["status"].string() == "optimal") {
      data["metrics"]["optimum_placements"] = b["best_placements"].number();
    }
    data["metrics"]["lower_bound"] = b["lower_bound"].number();
  }
  data["joint_names"] = joints;
  data["robot"] = report_detail::robotData(sc);
  json env = json::array(), surfaces = json::array();
  for (const auto& e : sc.environment) env.push_back(report_detail::meshData(e.name, e.mesh));
  for (const auto& t : sc.targets) surfaces.push_back(report_detail::meshData(t.name, t.mesh));
  data["environment"] = env;
  data["target_surfaces"] = surfaces;
  data["coverage_map"] = coverageMapJson(doc, sc);
  std::vector<int> cover;
  data["targets"] = targetsJson(doc["target_points"], cover);
  data["candidates"] = candidatesJson(doc["candidate_poses"]);
  json placements = json::array();
  const JsonReader parts = doc["partial_solutions"];
  const auto n_targets = static_cast<double>(cover.size());
  for (std::size_t k = 0; k < parts.size(); ++k) {
    placements.push_back(
        placementJson(parts.at(k), k, *sc.robot, task.standoff, cover, n_targets, opt));
  }
  data["targets"]["cover"] = cover;
  data["placements"] = placements;
  data["mission"] = missionJson(doc, placements, *sc.robot);
  data["charts"] = seriesFromSolution(placements);
  data["evaluation"] = nullptr;
  for (const auto& line : inputWarnings(doc, rs)) {
    if (opt.warn) {
      opt.warn(line);
    } else {
      log::warn(line);
    }
  }
  return data;
}

json loadReportData(const fs::path& input, const ReportOptions& opt) {
  const json doc = readJsonFile(input);
  const JsonReader r(doc, input.string());
  const std::string format = r["format"].string();
  if (format == "placecover-solution") return solutionReportData(doc, input, opt);
  if (format == "placecover-evaluation") return evaluationData(doc, input, opt);
  r["format"].fail(R"(expected "placecover-solution" or "placecover-evaluation", got ")" + format +
                   "\"");
}

std::string renderReportHtml(const json& data, std::string_view bundle_js) {
  std::string payload = data.dump(-1, ' ', false, json::error_handler_t::replace);
  replaceAll(payload, "<", "\\u003c");
  std::string script(bundle_js);
  replaceAll(script, "</script", "<\\/script");
  replaceAll(script, "</SCRIPT", "<\\/SCRIPT");
  std::string title = "placecover report";
  if (data.contains("scenario") && data["scenario"].contains("name")) {
    std::string name = data["scenario"]["name"].get<std::string>();
    replaceAll(name, "&", "&amp;");
    replaceAll(name, "<", "&lt;");
    title += ": " + name;
  }
  std::string html;
  html.reserve(payload.size() + script.size() + 1024);
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<title>" + title + "</title>\n</head>\n<body>\n";
  html += "<div id=\"placecover-app\"></div>\n";
  html += R"(<script id="placecover-data" type="application/json">)" + payload + "</script>\n";
  html += "<script>\n" + script + "\n</script>\n</body>\n</html>\n";
  return html;
}

std::string base64Encode(std::string_view bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0U);
    }
    for (std::size_t k = 0; k < 4; ++k) {
      out += k <= n ? kAlphabet[(v >> (18 - 6 * k)) & 0x3F] : '=';
    }
  }
  return out;
}

void writeReport(const fs::path& input, const fs::path& out, const fs::path& bundle,
                 const ReportOptions& opt) {
  const json data = loadReportData(input, opt);
  std::ifstream in(bundle, std::ios::binary);
  if (!in) {
    throw Error("viewer bundle '" + bundle.string() +
                "' not found: run scripts/setup.sh (it installs the viewer's npm packages and "
                "builds viewer/dist/bundle.js)");
  }
  std::ostringstream js;
  js << in.rdbuf();
  writeFileAtomic(out, renderReportHtml(data, js.str()));
}

}  // namespace placecover::io
