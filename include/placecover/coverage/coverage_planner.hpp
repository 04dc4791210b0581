#pragma once
/// @file
/// Per-placement coverage planning (the paper's Algorithm 3): guards, guard graph, tour.

#include <memory>

#include "placecover/coverage/guard_sampler.hpp"
#include "placecover/coverage/tour_solver.hpp"

namespace placecover::coverage {

/// A joint-space connection between two configurations.
struct EdgePath {
  bool ok = false;
  std::vector<Eigen::VectorXd> waypoints;  ///< from .. to, densely valid
  double length_m = 0.0;                   ///< tool path length in the workspace
};

/// Connects two configurations at a placement (collision-free, stable, within limits).
class EdgeSolver {
 public:
  virtual ~EdgeSolver() = default;
  /// Thread-safe; @p seed determines every random choice.
  virtual EdgePath connect(const PlacementContext& ctx, const Eigen::VectorXd& from,
                           const Eigen::VectorXd& to, std::uint64_t seed) const = 0;
};

/// The swappable pieces of Algorithm 3.
struct CoveragePlanners {
  std::shared_ptr<const GuardSampler> guards;
  std::shared_ptr<const EdgeSolver> edges;
  std::shared_ptr<const TourSolver> tour;
};

/// Algorithm 3: select guards for @p targets, connect every pair of {transport, guards} with the
/// edge solver (in parallel, per-edge seeds), drop guards not connected to the transport
/// configuration, order them with the tour solver over the graph's metric closure, and
/// concatenate the edge paths into one trajectory transport -> ... -> transport.
CoveragePlan planCoverage(const PlacementContext& ctx, const std::vector<int>& targets,
                          const CoveragePlanners& planners);

}  // namespace placecover::coverage
