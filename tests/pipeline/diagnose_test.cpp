// pipeline/diagnose: why a plan covers nothing.
#include "placecover/pipeline/diagnose.hpp"

#include <gtest/gtest.h>

namespace placecover::pipeline {
namespace {

// A prepared problem with a few candidate poses.
PreparedProblem fakePrepared() {
  PreparedProblem p;
  p.G.resize(7, Eigen::Isometry3d::Identity());
  return p;
}

std::string reason(const PreparedProblem& p, const placement::Solution& sol) {
  PlannerConfig config;
  config.algorithm.lambda = 0.05;
  return noCoverageReason(p, config, sol, {"hood"});
}

TEST(NoCoverageReason, NamesThePhaseThatCameUpEmpty) {
  const PreparedProblem p = fakePrepared();
  placement::Solution sol;
  sol.target_count = 10;
  sol.selection.relation = "map";
  EXPECT_EQ(reason(p, sol),
            "phase 'reachability relation': no target point is reachable from any of the 7 valid "
            "candidate poses according to the map relation (map, algorithm.lambda 0.05); likely "
            "cause: the placements are too far from the targets (placements) or the map is too "
            "sparse or coarse (reachability.samples, reachability.resolution), or lambda is too "
            "high");
  sol.poses_planned = 2;
  EXPECT_EQ(reason(p, sol),
            "phase 'guard sampling': the map relation finds target points reachable from 2 "
            "placements, but IK + the state validator found no guard at any of them; likely "
            "cause: the tool cannot face the surface within task.normal_tolerance at "
            "task.standoff, or every such configuration collides or is unstable; the targets "
            "'hood' are obstacles: a tool reaching into them collides (task.standoff, or "
            "obstacle: false) (relation map is by position only: try algorithm.orientation_aware "
            "or mode best)");
  sol.guards_found = 5;
  sol.edges_solved = 3;
  EXPECT_EQ(reason(p, sol),
            "phase 'trajectory planning': 5 guards found at 2 placements, but no edge connected "
            "any of them to the transport configuration (3 edges solved in all); likely cause: "
            "the transport configuration is boxed in by obstacles or the edge budget is too small "
            "(algorithm.edge_time_limit, algorithm.edge_max_samples)");
  sol.covered = {1};
  EXPECT_EQ(reason(p, sol), "");

  placement::Solution best;
  best.selection.verified = true;
  best.selection.relation = "verified";
  const auto startsWith = [](const std::string& text, const std::string& prefix) {
    return text.rfind(prefix, 0) == 0;
  };
  EXPECT_TRUE(startsWith(reason(p, best),
                         "phase 'reachability relation': no target point lies in the map's reach "
                         "bound (position and tool direction) of any of the 7 valid candidate "
                         "poses; likely cause: "))
      << reason(p, best);
  best.selection.bound_pairs = 40;
  best.selection.pairs_checked = 12;
  EXPECT_TRUE(startsWith(reason(p, best),
                         "phase 'verification': the map's reach bound allows 40 pose x point "
                         "pairs, but IK + the state validator found no valid configuration "
                         "covering any of the 12 checked; likely cause: "))
      << reason(p, best);
}

}  // namespace
}  // namespace placecover::pipeline
