#include "placecover/pipeline/diagnose.hpp"

#include "placecover/core/format.hpp"

namespace placecover::pipeline {

namespace {

// "; the targets 'hood', 'roof' are obstacles (...)": a likely cause of invalid guards.
std::string solidTargetsHint(const std::vector<std::string>& solid) {
  std::string names;
  for (const auto& t : solid) names += (names.empty() ? "'" : ", '") + t + "'";
  if (names.empty()) return "";
  return "; the targets " + names +
         " are obstacles: a tool reaching into them collides (task.standoff, or obstacle: false)";
}
}  // namespace

std::string noCoverageReason(const PreparedProblem& p, const PlannerConfig& config,
                             const placement::Solution& sol,
                             const std::vector<std::string>& solid_targets) {
  if (!sol.covered.empty()) return "";
  const placement::SelectionReport& sel = sol.selection;
  const std::string poses = std::to_string(p.G.size()) + " valid candidate poses";
  const std::string far =
      "likely cause: the placements are too far from the targets (placements) or the map is too "
      "sparse or coarse (reachability.samples, reachability.resolution)";
  const std::string invalid =
      "likely cause: the tool cannot face the surface within task.normal_tolerance at "
      "task.standoff, or every such configuration collides or is unstable" +
      solidTargetsHint(solid_targets);
  if (sol.poses_planned == 0 && sel.verified && sel.bound_pairs == 0) {
    return "phase 'reachability relation': no target point lies in the map's reach bound "
           "(position and tool direction) of any of the " +
           poses + "; " + far + ", or " + invalid.substr(std::string("likely cause: ").size());
  }
  if (sol.poses_planned == 0 && sel.verified) {
    return "phase 'verification': the map's reach bound allows " + std::to_string(sel.bound_pairs) +
           " pose x point pairs, but IK + the state validator " +
           "found no valid configuration covering any of the " + std::to_string(sel.pairs_checked) +
           " checked; " + invalid;
  }
  if (sol.poses_planned == 0) {
    return "phase 'reachability relation': no target point is reachable from any of the " + poses +
           " according to the map relation (" + sel.relation + ", algorithm.lambda " +
           formatNumber(config.algorithm.lambda) + "); " + far + ", or lambda is too high";
  }
  const std::string planned =
      std::to_string(sol.poses_planned) + " placement" + (sol.poses_planned == 1 ? "" : "s");
  if (sol.guards_found == 0) {
    return "phase 'guard sampling': the " + sel.relation + " relation finds target points " +
           "reachable from " + planned + ", but IK + the state validator found no guard at any " +
           "of them; " + invalid +
           (sel.relation == "map" ? " (relation map is by position only: try "
                                    "algorithm.orientation_aware or mode best)"
                                  : "");
  }
  return "phase 'trajectory planning': " + std::to_string(sol.guards_found) + " guards found at " +
         planned + ", but no edge connected any of them to the transport configuration (" +
         std::to_string(sol.edges_solved) +
         " edges solved in all); likely cause: the transport configuration is boxed in by "
         "obstacles or the edge budget is too small (algorithm.edge_time_limit, "
         "algorithm.edge_max_samples)";
}

}  // namespace placecover::pipeline
