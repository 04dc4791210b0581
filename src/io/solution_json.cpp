#include "placecover/io/solution_json.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "placecover/core/atomic_file.hpp"
#include "placecover/core/hash.hpp"
#include "placecover/core/log.hpp"
#include "placecover/core/version.hpp"
#include "placecover/io/config_json.hpp"

namespace placecover::io {

namespace {
nlohmann::json vec(const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}
nlohmann::json vec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
// One row per configuration (trajectory waypoints, process segments, transitions).
nlohmann::json rows(const std::vector<Eigen::VectorXd>& qs) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& q : qs) a.push_back(vec(q));
  return a;
}

nlohmann::json pose(const Eigen::Isometry3d& X) {
  const double yaw = std::atan2(X.linear()(1, 0), X.linear()(0, 0));
  const Eigen::Quaterniond q(X.linear());
  return {{"x", X.translation().x()},
          {"y", X.translation().y()},
          {"z", X.translation().z()},
          {"yaw", yaw},
          {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}

std::string hex16(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::filesystem::path normalised(const std::filesystem::path& p) {
  std::error_code ec;
  const std::filesystem::path a = std::filesystem::absolute(p, ec);
  return (ec ? p : a).lexically_normal();
}

// The `mesh` names of the environment and target items of a scenario's YAML, in file order.
std::vector<std::string> meshNames(std::string_view scenario_text) {
  std::vector<std::string> names;
  YAML::Node root;
  try {
    root = YAML::Load(std::string(scenario_text));
  } catch (const YAML::Exception&) {
    return names;
  }
  if (!root.IsMap()) return names;
  for (const char* list : {"environment", "targets"}) {
    const YAML::Node items = root[list];
    if (!items.IsSequence()) continue;
    for (const auto& item : items) {
      if (item.IsMap() && item["mesh"] && item["mesh"].IsScalar()) {
        names.push_back(item["mesh"].as<std::string>());
      }
    }
  }
  return names;
}

}  // namespace

std::string contentHash(std::string_view bytes) {
  Hasher h;
  h.bytes(bytes.data(), bytes.size());
  return hex16(h.digest());
}

std::optional<std::string> tryReadFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return std::move(s).str();
}

std::optional<FileDigest> digestFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  Hasher h;
  FileDigest d;
  std::vector<char> buf(1 << 16);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    const auto n = static_cast<std::size_t>(in.gcount());
    h.bytes(buf.data(), n);
    d.bytes += n;
  }
  if (in.bad()) return std::nullopt;
  d.hash = hex16(h.digest());
  return d;
}

std::vector<InputFile> scenarioInputFiles(const Scenario& s, std::string_view scenario_text) {
  std::vector<InputFile> files{{"scenario", normalised(s.file)},
                               {"robot_config", normalised(s.robot_file)}};
  try {
    const YAML::Node config = YAML::LoadFile(s.robot_file.string());
    const auto dir = normalised(s.robot_file).parent_path();
    for (const char* role : {"urdf", "srdf"}) {
      if (config.IsMap() && config[role] && config[role].IsScalar()) {
        files.push_back({role, (dir / config[role].as<std::string>()).lexically_normal()});
      }
    }
  } catch (const YAML::Exception&) {
    // Unreadable now: the URDF and SRDF are left out.
  }
  const auto dir = normalised(s.file).parent_path();
  std::vector<std::filesystem::path> meshes;
  for (const auto& name : meshNames(scenario_text)) {
    const auto p = (dir / name).lexically_normal();
    if (std::find(meshes.begin(), meshes.end(), p) == meshes.end()) meshes.push_back(p);
  }
  for (auto& p : meshes) files.push_back({"mesh", std::move(p)});
  return files;
}

nlohmann::json inputsToJson(const Scenario& s, const std::string& scenario_text,
                            bool with_scenario_text) {
  nlohmann::json inputs = {{"hash_algorithm", kInputHashAlgorithm}};
  nlohmann::json meshes = nlohmann::json::array();
  for (const auto& f : scenarioInputFiles(s, scenario_text)) {
    if (f.role == "scenario") {
      inputs["scenario"] = {{"path", f.path.string()},
                            {"bytes", scenario_text.size()},
                            {"hash", contentHash(scenario_text)}};
      if (with_scenario_text) inputs["scenario"]["text"] = scenario_text;
      continue;
    }
    const auto digest = digestFile(f.path);
    if (!digest) {
      log::warn("solution inputs: cannot read " + f.role + " '" + f.path.string() + "'");
      continue;
    }
    nlohmann::json entry = {
        {"path", f.path.string()}, {"bytes", digest->bytes}, {"hash", digest->hash}};
    if (f.role == "mesh") {
      meshes.push_back(std::move(entry));
    } else {
      inputs[f.role] = std::move(entry);
    }
  }
  inputs["meshes"] = std::move(meshes);
  return inputs;
}

nlohmann::json inputsToJson(const Scenario& s, bool with_scenario_text) {
  // The text the scenario was loaded from (a later edit of the file does not leak in).
  const auto text = s.text.empty() ? tryReadFile(s.file) : std::optional<std::string>(s.text);
  nlohmann::json inputs = inputsToJson(s, text.value_or(""), with_scenario_text);
  if (!text) {
    log::warn("solution inputs: cannot read scenario '" + s.file.string() + "'");
    inputs.erase("scenario");
  }
  return inputs;
}

nlohmann::json configToJson(const Scenario& s) {
  nlohmann::json doc = plannerConfigToJson(s.config);
  doc["reachability"]["path"] = s.map_path.string();
  return doc;
}

nlohmann::json metricsToJson(const pipeline::PreparedProblem& p, const placement::Solution& sol,
                             double map_seconds, double setup_seconds) {
  const auto& sel = sol.selection;
  nlohmann::json m = {{"partial_solutions", sol.partials.size()},
                      {"guards", sol.guardCount()},
                      {"path_length_m", sol.pathLength()},
                      {"coverage", sol.coverage()},
                      {"target_points", sol.target_count},
                      {"covered_points", sol.covered.size()},
                      {"candidate_poses", p.G.size()},
                      {"candidate_poses_total", p.candidates_total},
                      {"poses_considered", sol.poses_considered},
                      {"execution_time_s", sol.executionTime()},
                      {"runtime_s",
                       {{"total", sol.total_s},
                        {"reachability", sol.reachability_s},
                        {"guard_sampling", sol.guard_sampling_s},
                        {"trajectory_planning", sol.trajectory_planning_s},
                        {"tsp", sol.tsp_s},
                        {"timing", sol.timing_s},
                        {"map_load_or_build", map_seconds},
                        {"setup", setup_seconds},
                        {"verification", sel.verification_s},
                        {"selection", sel.selection_s}}}};
  if (std::any_of(sol.partials.begin(), sol.partials.end(),
                  [](const auto& part) { return part.sample_check.dt_s > 0.0; })) {
    m["invalid_samples"] = sol.invalidSamples();
  }
  m["selection"] = {{"relation", sel.relation},
                    {"selector", sel.selector},
                    {"bound_pairs", sel.bound_pairs},
                    {"pairs_checked", sel.pairs_checked},
                    {"pairs_coverable", sel.pairs_coverable},
                    {"poses_touched", sel.poses_touched},
                    {"improve", sel.improve},
                    {"greedy_placements", sel.greedy_placements},
                    {"pruned_placements", sel.pruned_placements}};
  if (sel.ilp_placements >= 0) {
    m["selection"]["ilp"] = {{"placements", sel.ilp_placements},
                             {"lower_bound", sel.ilp_lower_bound},
                             {"status", sel.ilp_status}};
  }
  return m;
}

namespace {
nlohmann::json partialToJson(const robot::RobotModel& model, const placement::PartialSolution& part,
                             std::size_t k) {
  nlohmann::json gs = nlohmann::json::array();
  for (const auto& g : part.plan.guards) {
    gs.push_back({{"joints", vec(g.q)}, {"end_effector", vec3(g.p_W)}, {"covered", g.covered}});
  }
  nlohmann::json out = {{"index", k},
                        {"pose_index", part.pose_index},
                        {"base_pose", pose(part.X_WB)},
                        {"reachable_points", part.reachable_points},
                        {"selected_guards", part.plan.selected_guards},
                        {"guards", gs},
                        {"trajectory",
                         {{"joint_names", model.planningJointNames()},
                          {"waypoints", rows(part.plan.trajectory)},
                          {"waypoint_guard", part.plan.waypoint_guard}}},
                        {"path_length_m", part.plan.path_length_m},
                        {"covered_points", part.plan.covered},
                        {"covered_total", part.covered_total},
                        {"elapsed_s", part.elapsed_s},
                        {"edges_planned", part.plan.edges_planned},
                        {"edges_solved", part.plan.edges_solved},
                        {"edges_all_pairs", part.plan.edges_all_pairs},
                        {"guards_pruned", part.plan.guards_pruned},
                        {"runtime_s",
                         {{"guard_sampling", part.plan.guard_seconds},
                          {"trajectory_planning", part.plan.trajectory_seconds},
                          {"tsp", part.plan.tsp_seconds}}}};
  const motion::TrajectoryTiming& t = part.timing;
  if (!t.method.empty()) {
    std::vector<bool> continuous = t.limits.continuous;
    continuous.resize(static_cast<std::size_t>(t.limits.max_velocity.size()), false);
    out["trajectory"]["timing"] = {{"method", t.method},
                                   {"duration_s", t.duration_s},
                                   {"waypoint_time_s", t.waypoint_time_s},
                                   {"blend_deviation", t.blend_deviation},
                                   {"max_velocity", vec(t.limits.max_velocity)},
                                   {"max_acceleration", vec(t.limits.max_acceleration)},
                                   {"continuous", continuous}};
    out["execution_time_s"] = t.duration_s;
  }
  const placement::SampleCheck& c = part.sample_check;
  if (c.dt_s > 0.0) {
    out["sample_check"] = {{"dt_s", c.dt_s},
                           {"samples", c.samples},
                           {"invalid_samples", c.invalid},
                           {"blends_shrunk", c.blends_shrunk},
                           {"detours", c.detours},
                           {"timings", c.timings}};
  }
  const coverage::RasterPlan& r = part.raster;
  if (r.lines > 0 || !r.segments.empty()) {
    // task.process raster (issue 25): the process motion, docs/solution-format.md.
    nlohmann::json segs = nlohmann::json::array();
    for (const auto& seg : r.segments) {
      nlohmann::json poses = nlohmann::json::array();
      for (const auto& X : seg.tool_poses) {
        const Eigen::Quaterniond o(X.linear());
        poses.push_back({X.translation().x(), X.translation().y(), X.translation().z(), o.x(),
                         o.y(), o.z(), o.w()});
      }
      segs.push_back({{"line", seg.line},
                      {"waypoints", rows(seg.waypoints)},
                      {"tool_poses", poses},
                      {"length_m", seg.length_m}});
    }
    nlohmann::json trans = nlohmann::json::array();
    for (const auto& tr : r.transitions) {
      trans.push_back(
          {{"from", tr.from < 0 ? nlohmann::json("transport") : nlohmann::json(tr.from)},
           {"to", tr.to < 0 ? nlohmann::json("transport") : nlohmann::json(tr.to)},
           {"waypoints", rows(tr.path.waypoints)},
           {"length_m", tr.path.length_m}});
    }
    out["process_segments"] = std::move(segs);
    out["transitions"] = std::move(trans);
    out["raster"] = {{"lines", r.lines},
                     {"line_length_m", r.line_length_m},
                     {"fill_lines", r.fill_lines},
                     {"fill_line_length_m", r.fill_line_length_m},
                     {"process_length_m", r.process_length_m},
                     {"transition_length_m", r.transition_length_m},
                     {"unfollowed_m", r.unfollowed_m},
                     {"splits", r.splits},
                     {"unconnected", r.unconnected},
                     {"process_time_s", r.process_time_s},
                     {"runtime_s", r.seconds}};
  }
  if (part.swept.total_area_m2 > 0.0) {
    out["swept_coverage"] = part.swept.fraction();
    out["overlap"] = part.swept.overlap();
    out["uncovered_area_m2"] = part.swept.uncoveredArea();
  }
  return out;
}
}  // namespace

namespace {
nlohmann::json pose2(const mission::Pose2& p) { return {p.x(), p.y(), p.z()}; }

nlohmann::json missionToJson(const mission::Mission& m) {
  nlohmann::json legs = nlohmann::json::array();
  for (const auto& l : m.legs) {
    nlohmann::json path = nlohmann::json::array();
    for (const auto& q : l.leg.path) path.push_back(pose2(q));
    nlohmann::json leg = {{"from", l.from},
                          {"to", l.to},
                          {"motion", m.motion},
                          {"status", mission::toString(l.leg.status)},
                          {"path", std::move(path)},
                          {"path_time_s", l.leg.path_time_s},
                          {"length_m", l.leg.length_m},
                          {"time_s", l.leg.time_s}};
    if (!l.leg.found()) leg["time_s"] = nullptr;
    legs.push_back(std::move(leg));
  }
  nlohmann::json out = {{"objective", m.objective},
                        {"motion", m.motion},
                        {"start", m.has_start ? pose2(m.start) : nlohmann::json(nullptr)},
                        {"return", m.return_to_start},
                        {"order", m.order},
                        {"legs", std::move(legs)},
                        {"complete", m.complete},
                        {"setup_time_s", m.setup_time_s},
                        {"base_travel_time_s", m.base_travel_time_s},
                        {"arm_time_s", m.arm_time_s},
                        {"total_time_s", m.total_time_s},
                        {"travel_lower_bound_s", m.lower_bound_s},
                        {"pairs_planned", m.pairs_planned},
                        {"pairs_total", m.pairs_total},
                        {"tour_rounds", m.tour_rounds}};
  if (m.objective == "time") {
    nlohmann::json pareto = nlohmann::json::array();
    for (const auto& [placements, total] : m.pareto) {
      pareto.push_back({{"placements", placements}, {"total_time_s", total}});
    }
    out["search"] = {
        {"moves", m.search_moves}, {"accepted", m.search_accepted}, {"pareto", std::move(pareto)}};
  }
  return out;
}
}  // namespace

nlohmann::json planToJson(const pipeline::PreparedProblem& p, const placement::Solution& sol,
                          double map_seconds, double setup_seconds) {
  const auto& model = *p.robot;
  nlohmann::json doc;
  doc["format"] = "placecover-solution";
  doc["version"] = 1;
  doc["placecover_version"] = kVersion;
  doc["interrupted"] = sol.interrupted;  // stopped by a signal: the partial solutions done
  doc["metrics"] = metricsToJson(p, sol, map_seconds, setup_seconds);
  doc["joint_names"] = model.planningJointNames();
  doc["transport"] = vec(model.transport());
  nlohmann::json parts = nlohmann::json::array();
  for (std::size_t k = 0; k < sol.partials.size(); ++k) {
    parts.push_back(partialToJson(model, sol.partials[k], k));
  }
  doc["partial_solutions"] = std::move(parts);
  if (sol.mission.planned) {
    doc["mission"] = missionToJson(sol.mission);
    // With the other wall times (never part of the plan): runtime_s.total does not include it.
    doc["metrics"]["runtime_s"]["mission"] = sol.mission.planning_s;
  }
  if (sol.swept.total_area_m2 > 0.0 && p.surface_cells) {
    // Swept coverage (issue 25): a footprint disc stamped at every guard, or swept along every
    // process segment in raster mode.
    doc["metrics"]["swept_coverage"] = sol.swept.fraction();
    doc["metrics"]["overlap"] = sol.swept.overlap();
    doc["metrics"]["uncovered_area_m2"] = sol.swept.uncoveredArea();
    doc["metrics"]["target_area_m2"] = sol.swept.total_area_m2;
    doc["metrics"]["runtime_s"]["swept"] = sol.swept_s;
    bool raster = false;
    double length = 0.0;
    double unfollowed = 0.0;
    for (const auto& part : sol.partials) {
      raster = raster || part.raster.lines > 0;
      length += part.raster.process_length_m;
      unfollowed += part.raster.unfollowed_m;
    }
    if (raster) {
      doc["metrics"]["process_length_m"] = length;
      doc["metrics"]["unfollowed_m"] = unfollowed;
      doc["metrics"]["runtime_s"]["raster"] = sol.raster_s;
    }
    doc["coverage_map"] = {
        {"footprint", raster ? "segments" : "guards"},   {"width_m", sol.swept_width_m},
        {"cell_edge_m", p.surface_cells->max_edge},      {"cells", p.surface_cells->size()},
        {"subdivisions", p.surface_cells->subdivisions}, {"hits", sol.swept.hits}};
  }
  nlohmann::json targets = nlohmann::json::array();
  for (std::size_t i = 0; i < p.targets->size(); ++i) {
    targets.push_back({{"p", vec3(p.targets->p_W[i])}, {"n", vec3(p.targets->n_W[i])}});
  }
  doc["target_points"] = std::move(targets);
  nlohmann::json cands = nlohmann::json::array();
  for (std::size_t i = 0; i < p.G.size(); ++i) {
    const auto& X = p.G[i];
    cands.push_back({X.translation().x(), X.translation().y(),
                     std::atan2(X.linear()(1, 0), X.linear()(0, 0)),
                     i < sol.initial_counts.size() ? sol.initial_counts[i] : 0});
  }
  doc["candidate_poses"] = {{"columns", {"x", "y", "yaw", "initial_reachable"}}, {"rows", cands}};
  return doc;
}

nlohmann::json solutionToJson(const PreparedScenario& p, const placement::Solution& sol) {
  nlohmann::json doc = planToJson(p, sol, p.map_seconds, p.prepare_seconds);
  doc["scenario"] = {{"name", p.scenario.name},
                     {"file", p.scenario.file.string()},
                     {"robot", p.scenario.robot->name()},
                     {"robot_file", p.scenario.robot_file.string()},
                     {"seed", p.seed}};
  doc["config"] = configToJson(p.scenario);
  doc["inputs"] = inputsToJson(p.scenario, true);
  return doc;
}

void writeJson(const std::filesystem::path& path, const nlohmann::json& doc) {
  writeFileAtomic(path, doc.dump(1) + "\n");
}

}  // namespace placecover::io
