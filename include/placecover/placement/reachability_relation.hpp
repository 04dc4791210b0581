#pragma once
/// @file
/// The reachability relation R (the paper's Algorithm 2): for each candidate pose, the set of
/// target points the map says are probably reachable with the tool facing the surface.

#include <Eigen/Geometry>
#include <vector>

#include "placecover/coverage/coverage_types.hpp"
#include "placecover/placement/bitset.hpp"
#include "placecover/reachability/reachability_map.hpp"

namespace placecover::placement {

/// Settings of Algorithm 2.
struct RelationSettings {
  double lambda = 0.05;         ///< quality threshold in [0, 1): reachable when quality > lambda
  bool use_orientation = true;  ///< query the tool-axis bins within the normal tolerance
};

/// R restricted to the poses with at least one point.
struct ReachabilityRelation {
  std::vector<int> pose;           ///< index into the candidate list G
  std::vector<Bitset> sets;        ///< reachable target ids per kept pose
  std::vector<int> initial_count;  ///< |R(p)| per candidate in G (0 for dropped poses)
};

/// Algorithm 2 over G x T, in parallel over poses. The queried point is the tool origin for the
/// target (point + standoff * normal), the direction the inward normal.
ReachabilityRelation reachabilityRelation(const std::vector<Eigen::Isometry3d>& G,
                                          const coverage::TargetPoints& T,
                                          const reachability::ReachabilityMap& map,
                                          const coverage::TaskSettings& task,
                                          const RelationSettings& settings);

}  // namespace placecover::placement
