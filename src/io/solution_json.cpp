#include "placecover/io/solution_json.hpp"

#include <cmath>

#include "placecover/core/atomic_file.hpp"

namespace placecover::io {

namespace {
nlohmann::json vec(const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}
nlohmann::json vec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json pose(const Eigen::Isometry3d& X) {
  const double yaw = std::atan2(X.linear()(1, 0), X.linear()(0, 0));
  const Eigen::Quaterniond q(X.linear());
  return {{"x", X.translation().x()},
          {"y", X.translation().y()},
          {"z", X.translation().z()},
          {"yaw", yaw},
          {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}
}  // namespace

nlohmann::json configToJson(const Scenario& s) {
  const auto& a = s.algorithm;
  const auto& r = s.reachability;
  nlohmann::json task = {{"coverage_radius", s.task.coverage_radius},
                         {"normal_tolerance", s.task.normal_tolerance},
                         {"standoff", s.task.standoff}};
  // Only when set: solutions without a clearance stay byte-identical to earlier versions.
  if (s.task.clearance > 0.0) task["clearance"] = s.task.clearance;
  return {{"seed", s.seed},
          {"task", std::move(task)},
          {"algorithm",
           {{"mode", a.mode},
            {"selector", a.selector},
            {"relation", a.relation},
            {"improve", a.improve},
            {"edges", a.edges},
            {"tour", a.tour},
            {"shortcut_cost", a.shortcut_cost},
            {"prune_guards", a.prune_guards},
            {"target_points", a.target_points},
            {"lambda", a.lambda},
            {"orientation_aware", a.orientation_aware},
            {"n_guards", a.n_guards},
            {"f_max", a.f_max},
            {"edge_time_limit", a.edge_time_limit},
            {"simplification_steps", a.simplification_steps},
            {"max_placements", a.max_placements},
            {"coverage_target", a.coverage_target},
            {"edge_max_samples", a.edge_max_samples},
            {"edge_check_step", a.edge_check_step},
            {"reach_dilation", a.reach_dilation},
            {"verify_ik_attempts", a.verify_ik_attempts},
            {"prune_redundant", a.prune_redundant},
            {"ilp_time_limit", a.ilp_time_limit}}},
          {"reachability",
           {{"path", r.path.string()},
            {"resolution", r.resolution},
            {"samples", r.samples},
            {"directions", r.directions},
            {"seed", r.seed}}}};
}

nlohmann::json solutionToJson(const PreparedScenario& p, const placement::Solution& sol) {
  const auto& model = *p.scenario.robot;
  nlohmann::json doc;
  doc["format"] = "placecover-solution";
  doc["version"] = 1;
  doc["scenario"] = {{"name", p.scenario.name},
                     {"file", p.scenario.file.string()},
                     {"robot", model.name()},
                     {"robot_file", p.scenario.robot_file.string()},
                     {"seed", p.seed}};
  doc["metrics"] = {{"partial_solutions", sol.partials.size()},
                    {"guards", sol.guardCount()},
                    {"path_length_m", sol.pathLength()},
                    {"coverage", sol.coverage()},
                    {"target_points", sol.target_count},
                    {"covered_points", sol.covered.size()},
                    {"candidate_poses", p.G.size()},
                    {"candidate_poses_total", p.candidates_total},
                    {"poses_considered", sol.poses_considered},
                    {"runtime_s",
                     {{"total", sol.total_s},
                      {"reachability", sol.reachability_s},
                      {"guard_sampling", sol.guard_sampling_s},
                      {"trajectory_planning", sol.trajectory_planning_s},
                      {"tsp", sol.tsp_s},
                      {"map_load_or_build", p.map_seconds},
                      {"setup", p.prepare_seconds}}}};
  doc["config"] = configToJson(p.scenario);
  const auto& sel = sol.selection;
  doc["metrics"]["selection"] = {{"relation", sel.relation},
                                 {"selector", sel.selector},
                                 {"bound_pairs", sel.bound_pairs},
                                 {"pairs_checked", sel.pairs_checked},
                                 {"pairs_coverable", sel.pairs_coverable},
                                 {"poses_touched", sel.poses_touched},
                                 {"improve", sel.improve},
                                 {"greedy_placements", sel.greedy_placements},
                                 {"pruned_placements", sel.pruned_placements}};
  if (sel.ilp_placements >= 0) {
    doc["metrics"]["selection"]["ilp"] = {{"placements", sel.ilp_placements},
                                          {"lower_bound", sel.ilp_lower_bound},
                                          {"status", sel.ilp_status}};
  }
  doc["metrics"]["runtime_s"]["verification"] = sel.verification_s;
  doc["metrics"]["runtime_s"]["selection"] = sel.selection_s;
  doc["joint_names"] = model.planningJointNames();
  doc["transport"] = vec(model.transport());
  nlohmann::json parts = nlohmann::json::array();
  for (std::size_t k = 0; k < sol.partials.size(); ++k) {
    const auto& part = sol.partials[k];
    nlohmann::json gs = nlohmann::json::array();
    for (const auto& g : part.plan.guards) {
      gs.push_back({{"joints", vec(g.q)}, {"end_effector", vec3(g.p_W)}, {"covered", g.covered}});
    }
    nlohmann::json wps = nlohmann::json::array();
    for (const auto& q : part.plan.trajectory) wps.push_back(vec(q));
    parts.push_back({{"index", k},
                     {"pose_index", part.pose_index},
                     {"base_pose", pose(part.X_WB)},
                     {"reachable_points", part.reachable_points},
                     {"selected_guards", part.plan.selected_guards},
                     {"guards", gs},
                     {"trajectory",
                      {{"joint_names", model.planningJointNames()},
                       {"waypoints", wps},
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
                       {"tsp", part.plan.tsp_seconds}}}});
  }
  doc["partial_solutions"] = parts;
  nlohmann::json targets = nlohmann::json::array();
  for (std::size_t i = 0; i < p.targets->size(); ++i) {
    targets.push_back({{"p", vec3(p.targets->p_W[i])}, {"n", vec3(p.targets->n_W[i])}});
  }
  doc["target_points"] = targets;
  nlohmann::json cands = nlohmann::json::array();
  for (std::size_t i = 0; i < p.G.size(); ++i) {
    const auto& X = p.G[i];
    cands.push_back({X.translation().x(), X.translation().y(),
                     std::atan2(X.linear()(1, 0), X.linear()(0, 0)),
                     sol.initial_counts.empty() ? 0 : sol.initial_counts[i]});
  }
  doc["candidate_poses"] = {{"columns", {"x", "y", "yaw", "initial_reachable"}}, {"rows", cands}};
  return doc;
}

void writeJson(const std::filesystem::path& path, const nlohmann::json& doc) {
  writeFileAtomic(path, doc.dump(1) + "\n");
}

}  // namespace placecover::io
