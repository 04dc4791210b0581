// solution.json's stored trajectories -> JointTrajectory-style YAML / JSON, or CSV
// (docs/export.md). Parsing and formatting only.
#include "placecover/io/trajectory_export.hpp"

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

pipeline::StoredTrajectory readPartial(const JsonReader& p, std::size_t joints) {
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

}  // namespace

StoredSolution readStoredSolution(const std::filesystem::path& file) {
  return storedSolutionOf(report_detail::readJsonFile(file), file.string());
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
    out.partials.push_back(readPartial(partials.at(i), out.joint_names.size()));
  }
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
