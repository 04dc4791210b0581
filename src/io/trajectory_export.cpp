// solution.json's stored trajectories -> JointTrajectory-style YAML / JSON, or CSV
// (docs/export.md). Parsing and formatting only.
#include "placecover/io/trajectory_export.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>

#include "placecover/core/error.hpp"
#include "report_internal.hpp"

namespace placecover::io {

using nlohmann::json;
using report_detail::JsonReader;

namespace {

Eigen::VectorXd vectorOf(const JsonReader& r, std::size_t n) {
  const std::vector<double> v = r.numbers();
  if (v.size() != n) {
    r.fail("expected " + std::to_string(n) + " values (one per joint), got " +
           std::to_string(v.size()));
  }
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// Shortest text that reads back as the same double, with a '.' before any exponent: YAML 1.1
// readers (PyYAML, and ROS tools built on it) read "1e-04" as a string.
std::string num(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  std::string s(buf, r.ptr);
  const auto e = s.find('e');
  if (e != std::string::npos && s.find('.') == std::string::npos) s.insert(e, ".0");
  return s;
}

std::string list(const Eigen::VectorXd& v) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i > 0 ? ", " : "") + num(v[i]);
  return s + "]";
}

// time_from_start as builtin_interfaces/Duration: whole seconds and nanoseconds.
std::pair<std::int64_t, std::int64_t> duration(double t) {
  const std::int64_t total = std::llround(t * 1e9);
  return {total / 1'000'000'000, total % 1'000'000'000};
}

json jointTrajectoryJson(const std::vector<std::string>& names,
                         const pipeline::SampledTrajectory& s) {
  const auto vec = [](const Eigen::VectorXd& v) {
    return std::vector<double>(v.data(), v.data() + v.size());
  };
  json points = json::array();
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    const auto [sec, nsec] = duration(s.t[i]);
    points.push_back({{"positions", vec(s.q[i])},
                      {"velocities", vec(s.qd[i])},
                      {"accelerations", vec(s.qdd[i])},
                      {"effort", json::array()},
                      {"time_from_start", {{"sec", sec}, {"nanosec", nsec}}}});
  }
  const Eigen::Vector3d p = s.X_WB.translation();
  const Eigen::Quaterniond r(s.X_WB.linear());
  json transform = {{"translation", {{"x", p.x()}, {"y", p.y()}, {"z", p.z()}}},
                    {"rotation", {{"x", r.x()}, {"y", r.y()}, {"z", r.z()}, {"w", r.w()}}}};
  return {{"format", "placecover-trajectory"},
          {"version", 1},
          {"partial_index", s.index},
          {"pose_index", s.pose_index},
          {"duration_s", s.duration_s},
          {"joint_trajectory",
           {{"header", {{"frame_id", ""}}}, {"joint_names", names}, {"points", points}}},
          {"multi_dof_joint_trajectory",
           {{"header", {{"frame_id", "world"}}},
            {"joint_names", {"base"}},
            {"points",
             {{{"transforms", {transform}},
               {"velocities", json::array()},
               {"accelerations", json::array()},
               {"time_from_start", {{"sec", 0}, {"nanosec", 0}}}}}}}}};
}

std::string jointTrajectoryYaml(const std::vector<std::string>& names,
                                const pipeline::SampledTrajectory& s) {
  std::string out = "---\nformat: placecover-trajectory\nversion: 1\n";
  out += "partial_index: " + std::to_string(s.index) + "\n";
  out += "pose_index: " + std::to_string(s.pose_index) + "\n";
  out += "duration_s: " + num(s.duration_s) + "\n";
  out += "joint_trajectory:\n  header: {frame_id: \"\"}\n  joint_names: [";
  for (std::size_t j = 0; j < names.size(); ++j) {
    out += (j > 0 ? ", " : "") + json(names[j]).dump();  // a JSON string is a YAML scalar
  }
  out += "]\n  points:\n";
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    const auto [sec, nsec] = duration(s.t[i]);
    out += "    - positions: " + list(s.q[i]) + "\n      velocities: " + list(s.qd[i]) +
           "\n      accelerations: " + list(s.qdd[i]) + "\n      effort: []\n" +
           "      time_from_start: {sec: " + std::to_string(sec) +
           ", nanosec: " + std::to_string(nsec) + "}\n";
  }
  const Eigen::Vector3d p = s.X_WB.translation();
  const Eigen::Quaterniond r(s.X_WB.linear());
  out += "multi_dof_joint_trajectory:\n  header: {frame_id: world}\n  joint_names: [base]\n";
  out += "  points:\n    - transforms:\n        - translation: {x: " + num(p.x()) +
         ", y: " + num(p.y()) + ", z: " + num(p.z()) + "}\n          rotation: {x: " + num(r.x()) +
         ", y: " + num(r.y()) + ", z: " + num(r.z()) + ", w: " + num(r.w()) +
         "}\n      velocities: []\n      accelerations: []\n"
         "      time_from_start: {sec: 0, nanosec: 0}\n";
  return out;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string csv(const std::vector<std::string>& names,
                const std::vector<pipeline::SampledTrajectory>& trajectories) {
  std::string out = "partial,t";
  for (const char* kind : {"position", "velocity", "acceleration"}) {
    for (const auto& n : names) out += "," + csvField(n + "_" + kind);
  }
  out += "\n";
  for (const auto& s : trajectories) {
    for (std::size_t i = 0; i < s.t.size(); ++i) {
      out += std::to_string(s.index) + "," + num(s.t[i]);
      for (const Eigen::VectorXd* v : {&s.q[i], &s.qd[i], &s.qdd[i]}) {
        for (Eigen::Index j = 0; j < v->size(); ++j) out += "," + num((*v)[j]);
      }
      out += "\n";
    }
  }
  return out;
}

Eigen::Vector3d planar(const Eigen::Isometry3d& X);

json transformJson(const Eigen::Isometry3d& X) {
  const Eigen::Vector3d p = X.translation();
  const Eigen::Quaterniond r(X.linear());
  return {{"translation", {{"x", p.x()}, {"y", p.y()}, {"z", p.z()}}},
          {"rotation", {{"x", r.x()}, {"y", r.y()}, {"z", r.z()}, {"w", r.w()}}}};
}

std::string transformYaml(const Eigen::Isometry3d& X) {
  const Eigen::Vector3d p = X.translation();
  const Eigen::Quaterniond r(X.linear());
  return "{translation: {x: " + num(p.x()) + ", y: " + num(p.y()) + ", z: " + num(p.z()) +
         "}, rotation: {x: " + num(r.x()) + ", y: " + num(r.y()) + ", z: " + num(r.z()) +
         ", w: " + num(r.w()) + "}}";
}

// A base leg: a MultiDOFJointTrajectory of the joint `base` in frame world.
json legJson(const pipeline::SampledLeg& l) {
  json points = json::array();
  for (std::size_t i = 0; i < l.t.size(); ++i) {
    const auto [sec, nsec] = duration(l.t[i]);
    points.push_back({{"transforms", {transformJson(l.X_WB[i])}},
                      {"velocities", json::array()},
                      {"accelerations", json::array()},
                      {"time_from_start", {{"sec", sec}, {"nanosec", nsec}}}});
  }
  return {{"format", "placecover-base-leg"},
          {"version", 1},
          {"leg_index", l.index},
          {"from", l.from},
          {"to", l.to},
          {"motion", l.motion},
          {"length_m", l.length_m},
          {"duration_s", l.duration_s},
          {"multi_dof_joint_trajectory",
           {{"header", {{"frame_id", "world"}}}, {"joint_names", {"base"}}, {"points", points}}}};
}

std::string legYaml(const pipeline::SampledLeg& l) {
  std::string out = "---\nformat: placecover-base-leg\nversion: 1\n";
  out += "leg_index: " + std::to_string(l.index) + "\nfrom: " + std::to_string(l.from) +
         "\nto: " + std::to_string(l.to) + "\nmotion: " + l.motion +
         "\nlength_m: " + num(l.length_m) + "\nduration_s: " + num(l.duration_s) + "\n";
  out += "multi_dof_joint_trajectory:\n  header: {frame_id: world}\n  joint_names: [base]\n";
  out += "  points:\n";
  for (std::size_t i = 0; i < l.t.size(); ++i) {
    const auto [sec, nsec] = duration(l.t[i]);
    out += "    - transforms: [" + transformYaml(l.X_WB[i]) +
           "]\n      velocities: []\n      accelerations: []\n      time_from_start: {sec: " +
           std::to_string(sec) + ", nanosec: " + std::to_string(nsec) + "}\n";
  }
  return out;
}

// One step of a mission: a partial solution's trajectory (leg < 0) or a leg (partial < 0).
struct Step {
  int partial = -1;
  int leg = -1;
};

// The mission in driving order: each leg before the partial solution it drives to, the legs
// that end elsewhere (the return) last.
std::vector<Step> missionSteps(const StoredSolution& sol,
                               const std::vector<pipeline::SampledLeg>& legs) {
  std::vector<Step> steps;
  std::size_t li = 0;
  for (int k : sol.order) {
    while (li < legs.size() && legs[li].to == k) steps.push_back({-1, static_cast<int>(li++)});
    steps.push_back({k, -1});
  }
  while (li < legs.size()) steps.push_back({-1, static_cast<int>(li++)});
  return steps;
}

std::string csvHeader(const std::vector<std::string>& names, bool base) {
  std::string out = "partial,t";
  for (const char* kind : {"position", "velocity", "acceleration"}) {
    for (const auto& n : names) out += "," + csvField(n + "_" + kind);
  }
  return out + (base ? ",leg,base_x,base_y,base_yaw\n" : "\n");
}

std::string csvPose(const Eigen::Isometry3d& X) {
  const Eigen::Vector3d p = planar(X);
  return num(p.x()) + "," + num(p.y()) + "," + num(p.z());
}

std::string missionCsv(const StoredSolution& sol,
                       const std::vector<pipeline::SampledTrajectory>& trajectories,
                       const std::vector<pipeline::SampledLeg>& legs) {
  std::string out = csvHeader(sol.joint_names, true);
  const std::vector<Step> steps = missionSteps(sol, legs);
  for (std::size_t k = 0; k < steps.size(); ++k) {
    if (steps[k].partial >= 0) {
      const auto& s = trajectories[static_cast<std::size_t>(steps[k].partial)];
      const std::string pose = csvPose(s.X_WB);
      for (std::size_t i = 0; i < s.t.size(); ++i) {
        out += std::to_string(s.index) + "," + num(s.t[i]);
        for (const Eigen::VectorXd* v : {&s.q[i], &s.qd[i], &s.qdd[i]}) {
          for (Eigen::Index j = 0; j < v->size(); ++j) out += "," + num((*v)[j]);
        }
        out += ",," + pose + "\n";
      }
      continue;
    }
    // The arm holds where the previous partial solution ended, or where the next one starts.
    const pipeline::SampledTrajectory* held = nullptr;
    for (std::size_t j = k; j-- > 0 && held == nullptr;) {
      if (steps[j].partial >= 0) held = &trajectories[static_cast<std::size_t>(steps[j].partial)];
    }
    const bool before = held == nullptr;
    for (std::size_t j = k + 1; j < steps.size() && held == nullptr; ++j) {
      if (steps[j].partial >= 0) held = &trajectories[static_cast<std::size_t>(steps[j].partial)];
    }
    std::string arm;
    if (held != nullptr) {
      const Eigen::VectorXd& q = before ? held->q.front() : held->q.back();
      for (Eigen::Index j = 0; j < q.size(); ++j) arm += "," + num(q[j]);
      for (int rep = 0; rep < 2; ++rep) {
        for (Eigen::Index j = 0; j < q.size(); ++j) arm += ",0";
      }
    } else {
      for (std::size_t j = 0; j < 3 * sol.joint_names.size(); ++j) arm += ",";
    }
    const auto& l = legs[static_cast<std::size_t>(steps[k].leg)];
    for (std::size_t i = 0; i < l.t.size(); ++i) {
      out +=
          "," + num(l.t[i]) + arm + "," + std::to_string(l.index) + "," + csvPose(l.X_WB[i]) + "\n";
    }
  }
  return out;
}

// The planar pose [x, y, yaw] of a base pose.
Eigen::Vector3d planar(const Eigen::Isometry3d& X) {
  return {X.translation().x(), X.translation().y(), std::atan2(X.linear()(1, 0), X.linear()(0, 0))};
}

bool samePlanar(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a.head<2>() - b.head<2>()).norm() <= 1e-6 &&
         std::abs(std::remainder(a.z() - b.z(), 2 * M_PI)) <= 1e-6;
}

pipeline::StoredLeg readLeg(const JsonReader& l, std::size_t index, const StoredSolution& sol,
                            const Eigen::Vector3d* start) {
  pipeline::StoredLeg leg;
  leg.index = static_cast<int>(index);
  const auto n = static_cast<std::int64_t>(sol.partials.size());
  const auto end = [&](const char* key) {
    const std::int64_t k = l[key].integer();
    if (k < -1 || k >= n || (k == -1 && start == nullptr)) {
      l[key].fail("expected a partial solution index" + std::string(start ? " or -1" : "") +
                  ", got " + std::to_string(k));
    }
    return static_cast<int>(k);
  };
  leg.from = end("from");
  leg.to = end("to");
  leg.motion = l["motion"].string();
  leg.status = l["status"].string();
  if (!leg.found()) return leg;
  const JsonReader path = l["path"];
  for (std::size_t i = 0; i < path.size(); ++i) {
    const std::vector<double> p = path.at(i).numbers();
    if (p.size() != 3) path.at(i).fail("expected [x, y, yaw]");
    leg.path.emplace_back(p[0], p[1], p[2]);
  }
  if (leg.path.empty()) path.fail("expected at least one pose");
  if (!l.has("path_time_s")) {
    l.fail(
        "has no 'path_time_s' (solution.json of a placecover that did not time the legs: "
        "plan again)");
  }
  leg.path_time_s = l["path_time_s"].numbers();
  leg.time_s = l["time_s"].number();
  leg.length_m = l["length_m"].number();
  const auto& t = leg.path_time_s;
  if (t.size() != leg.path.size()) {
    l["path_time_s"].fail("expected " + std::to_string(leg.path.size()) +
                          " times (one per path pose), got " + std::to_string(t.size()));
  }
  if (t.front() != 0.0 || !std::is_sorted(t.begin(), t.end()) ||
      !(std::abs(t.back() - leg.time_s) <= 1e-6)) {
    l["path_time_s"].fail("expected times from 0 to time_s that never decrease");
  }
  const auto pose = [&](int k) {
    return k < 0 ? *start : planar(sol.partials[static_cast<std::size_t>(k)].X_WB);
  };
  if (!samePlanar(leg.path.front(), pose(leg.from)) || !samePlanar(leg.path.back(), pose(leg.to))) {
    path.fail("does not run from the base pose of its 'from' to that of its 'to'");
  }
  const int placed = leg.to >= 0 ? leg.to : leg.from;
  leg.z = placed >= 0 ? sol.partials[static_cast<std::size_t>(placed)].X_WB.translation().z() : 0.0;
  return leg;
}

// solution.json's `mission` (order and legs), when it has one.
void readMission(const JsonReader& root, StoredSolution& out) {
  if (!root.has("mission") || root["mission"].raw().is_null()) return;
  const JsonReader m = root["mission"];
  out.has_mission = true;
  const JsonReader order = m["order"];
  std::vector<char> seen(out.partials.size(), 0);
  for (std::size_t i = 0; i < order.size(); ++i) {
    const std::int64_t k = order.at(i).integer();
    if (k < 0 || k >= static_cast<std::int64_t>(seen.size()) || seen[static_cast<std::size_t>(k)]) {
      order.at(i).fail("expected each partial solution index once");
    }
    seen[static_cast<std::size_t>(k)] = 1;
    out.order.push_back(static_cast<int>(k));
  }
  if (out.order.size() != out.partials.size()) order.fail("expected every partial solution once");
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  const bool has_start = m.has("start") && !m["start"].raw().is_null();
  if (has_start) {
    const std::vector<double> s = m["start"].numbers();
    if (s.size() != 3) m["start"].fail("expected [x, y, yaw] or null");
    start = Eigen::Vector3d(s[0], s[1], s[2]);
  }
  const JsonReader legs = m["legs"];
  for (std::size_t i = 0; i < legs.size(); ++i) {
    out.legs.push_back(readLeg(legs.at(i), i, out, has_start ? &start : nullptr));
  }
}

}  // namespace

StoredSolution readStoredSolution(const std::filesystem::path& file) {
  return storedSolutionOf(report_detail::readJsonFile(file), file.string());
}

pipeline::StoredTrajectory report_detail::storedTrajectoryOf(const JsonReader& p,
                                                             std::size_t joints) {
  pipeline::StoredTrajectory s;
  s.index = static_cast<int>(p["index"].integer());
  s.pose_index = static_cast<int>(p["pose_index"].integer());
  const JsonReader pose = p["base_pose"];
  s.X_WB.translation() =
      Eigen::Vector3d(pose["x"].number(), pose["y"].number(), pose["z"].number());
  const std::vector<double> wxyz = pose["quaternion_wxyz"].numbers();
  Eigen::Quaterniond rot(wxyz.size() == 4 ? wxyz[0] : 0.0, wxyz.size() == 4 ? wxyz[1] : 0.0,
                         wxyz.size() == 4 ? wxyz[2] : 0.0, wxyz.size() == 4 ? wxyz[3] : 0.0);
  if (wxyz.size() != 4 || rot.norm() < 1e-9) {
    pose["quaternion_wxyz"].fail("expected a non-zero quaternion [w, x, y, z]");
  }
  s.X_WB.linear() = rot.normalized().toRotationMatrix();
  const JsonReader traj = p["trajectory"];
  const JsonReader wps = traj["waypoints"];
  for (std::size_t i = 0; i < wps.size(); ++i) s.waypoints.push_back(vectorOf(wps.at(i), joints));
  if (s.waypoints.empty()) wps.fail("expected at least one waypoint");
  if (!traj.has("timing")) {
    traj.fail(
        "has no 'timing' (solution.json of a placecover without time parameterisation: "
        "plan again)");
  }
  const JsonReader t = traj["timing"];
  s.method = t["method"].string();
  s.duration_s = t["duration_s"].number();
  if (s.duration_s < 0) t["duration_s"].fail("expected a duration >= 0");
  s.max_velocity = vectorOf(t["max_velocity"], joints);
  s.max_acceleration = vectorOf(t["max_acceleration"], joints);
  for (const char* key : {"max_velocity", "max_acceleration"}) {
    const Eigen::VectorXd& v =
        std::string(key) == "max_velocity" ? s.max_velocity : s.max_acceleration;
    if (!(v.array() > 0.0).all()) t[key].fail("expected limits > 0");
  }
  if (t.has("blend_deviation")) {
    s.blend_deviation = t["blend_deviation"].numbers();
    if (s.blend_deviation.size() != s.waypoints.size()) {
      t["blend_deviation"].fail("expected " + std::to_string(s.waypoints.size()) +
                                " values (one per waypoint), got " +
                                std::to_string(s.blend_deviation.size()));
    }
  } else if (s.method == "totg") {
    t.fail("missing key 'blend_deviation'");
  }
  if (t.has("continuous")) {
    const JsonReader c = t["continuous"];
    if (c.size() != 0 && c.size() != joints) {
      c.fail("expected " + std::to_string(joints) + " flags (one per joint)");
    }
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (!c.at(i).raw().is_boolean()) c.at(i).fail("expected true or false");
      s.continuous.push_back(c.at(i).raw().get<bool>());
    }
  }
  return s;
}

StoredSolution storedSolutionOf(const json& doc, const std::string& source) {
  const JsonReader root(doc, source);
  if (!doc.is_object() || doc.value("format", "") != "placecover-solution") {
    root.fail("not a placecover solution.json (expected \"format\": \"placecover-solution\")");
  }
  StoredSolution out;
  const JsonReader names = root["joint_names"];
  for (std::size_t i = 0; i < names.size(); ++i) out.joint_names.push_back(names.at(i).string());
  if (out.joint_names.empty()) names.fail("expected at least one joint name");
  const JsonReader partials = root["partial_solutions"];
  for (std::size_t i = 0; i < partials.size(); ++i) {
    out.partials.push_back(
        report_detail::storedTrajectoryOf(partials.at(i), out.joint_names.size()));
  }
  readMission(root, out);
  return out;
}

ExportFormat exportFormat(const std::string& format, const std::string& encoding,
                          const std::filesystem::path& out) {
  if (format != "joint_trajectory" && format != "csv") {
    throw InvalidArgument("format must be joint_trajectory | csv, got '" + format + "'");
  }
  if (!encoding.empty() && encoding != "yaml" && encoding != "json") {
    throw InvalidArgument("encoding must be yaml | json, got '" + encoding + "'");
  }
  if (format == "csv") {
    if (!encoding.empty()) throw InvalidArgument("an encoding is only for joint_trajectory");
    return ExportFormat::kCsv;
  }
  std::string enc = encoding;
  if (enc.empty() && !out.empty()) {
    const std::string ext = out.extension().string();
    enc = ext == ".json" ? "json" : (ext == ".yaml" || ext == ".yml") ? "yaml" : "";
    if (enc.empty()) {
      throw InvalidArgument("cannot tell the encoding from '" + out.string() +
                            "' (use a .yaml, .yml or .json name, or the encoding yaml | json)");
    }
  }
  return enc == "json" ? ExportFormat::kJointTrajectoryJson : ExportFormat::kJointTrajectoryYaml;
}

std::string formatMission(const StoredSolution& stored,
                          const std::vector<pipeline::SampledTrajectory>& trajectories,
                          const std::vector<pipeline::SampledLeg>& legs, ExportFormat format) {
  if (!stored.has_mission) return formatTrajectories(stored.joint_names, trajectories, format);
  if (trajectories.size() != stored.partials.size()) {
    throw InvalidArgument("formatMission: expected one trajectory per partial solution");
  }
  if (format == ExportFormat::kCsv) return missionCsv(stored, trajectories, legs);
  json docs = json::array();
  std::string yaml;
  for (const Step& step : missionSteps(stored, legs)) {
    if (step.partial >= 0) {
      const auto& s = trajectories[static_cast<std::size_t>(step.partial)];
      if (format == ExportFormat::kJointTrajectoryJson) {
        docs.push_back(jointTrajectoryJson(stored.joint_names, s));
      } else {
        yaml += jointTrajectoryYaml(stored.joint_names, s);
      }
    } else {
      const auto& l = legs[static_cast<std::size_t>(step.leg)];
      if (format == ExportFormat::kJointTrajectoryJson) {
        docs.push_back(legJson(l));
      } else {
        yaml += legYaml(l);
      }
    }
  }
  return format == ExportFormat::kJointTrajectoryJson ? docs.dump(1) + "\n" : yaml;
}

std::string formatTrajectories(const std::vector<std::string>& joint_names,
                               const std::vector<pipeline::SampledTrajectory>& trajectories,
                               ExportFormat format) {
  switch (format) {
    case ExportFormat::kCsv:
      return csv(joint_names, trajectories);
    case ExportFormat::kJointTrajectoryJson: {
      json docs = json::array();
      for (const auto& s : trajectories) docs.push_back(jointTrajectoryJson(joint_names, s));
      return docs.dump(1) + "\n";
    }
    case ExportFormat::kJointTrajectoryYaml:
      break;
  }
  std::string out;
  for (const auto& s : trajectories) out += jointTrajectoryYaml(joint_names, s);
  return out;
}

}  // namespace placecover::io
