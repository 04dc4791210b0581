#pragma once
/// @file
/// The combined placement and coverage planner (the paper's Algorithm 1) and its Solution.

#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>

#include "placecover/coverage/coverage_planner.hpp"
#include "placecover/coverage/raster.hpp"
#include "placecover/coverage/swept_coverage.hpp"
#include "placecover/mission/mission.hpp"
#include "placecover/motion/time_parameterization.hpp"
#include "placecover/placement/reachability_relation.hpp"

namespace placecover::placement {

/// Picks the next placement from the current relation.
class PlacementSelector {
 public:
  virtual ~PlacementSelector() = default;
  /// Index into R.pose / R.sets of the pose to plan next (R is non-empty).
  virtual std::size_t select(const ReachabilityRelation& R) const = 0;
};

/// The paper's greedy choice: most remaining reachable points; ties to the lowest pose index.
class GreedyPlacementSelector : public PlacementSelector {
 public:
  std::size_t select(const ReachabilityRelation& R) const override;
};

/// Everything the combined planner needs.
struct CombinedProblem {
  std::shared_ptr<const constraints::StateValidator> validator;
  const coverage::TargetPoints* targets = nullptr;
  std::vector<Eigen::Isometry3d> G;  ///< candidate base poses (world)
  const reachability::ReachabilityMap* map = nullptr;
};

/// Settings of Algorithm 1.
struct CombinedSettings {
  coverage::TaskSettings task;
  RelationSettings relation;
  std::uint64_t seed = 1;
  int max_placements = 0;  ///< stop after this many partial solutions (0: no limit)
  /// Stop once this fraction of the target points is covered (1: all that can be covered).
  double coverage_target = 1.0;
};

/// The context of planning candidate @p pose_index of @p problem (its stream is the pose index).
coverage::PlacementContext placementContext(const CombinedProblem& problem,
                                            const CombinedSettings& settings, int pose_index);

/// True when @p covered of @p points meet settings.coverage_target (always false at 1).
bool targetReached(const CombinedSettings& settings, std::size_t covered, std::size_t points);

/// One base placement and its coverage trajectory.
/// The timing step's check of a timed trajectory (pipeline/timing.hpp): its samples every dt_s
/// under the state validator, and what the repair changed (mode best).
struct SampleCheck {
  double dt_s = 0.0;        ///< s between checked samples (0: not checked)
  std::size_t samples = 0;  ///< samples of the final timed trajectory checked
  std::size_t invalid = 0;  ///< of those, invalid under the state validator
  int blends_shrunk = 0;    ///< blend shrinks the repair made
  int detours = 0;          ///< detours the repair inserted on straight segments
  int timings = 0;          ///< parameterisations made (1: the first was valid or not repaired)
};

struct PartialSolution {
  int pose_index = -1;  ///< into CombinedProblem::G
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  int reachable_points = 0;  ///< |R(p)| when the pose was chosen
  coverage::CoveragePlan plan;
  double elapsed_s = 0.0;         ///< planner wall time when this partial solution was done
  std::size_t covered_total = 0;  ///< points covered by this and all earlier partial solutions
  /// The time parameterisation of plan.trajectory (set after planning by the pipeline's timing
  /// step, pipeline/timing.hpp; method empty: not timed).
  motion::TrajectoryTiming timing;
  /// The check of the timed trajectory's samples (dt_s 0: not checked).
  SampleCheck sample_check;
  /// The area this partial solution's tool footprint covers (pipeline::plan after the timing
  /// step; total_area_m2 0: not computed, no target surface; hits left empty).
  coverage::SweptCoverage swept;
  /// The raster of task.process raster (pipeline/raster.hpp, after timing; empty in points
  /// mode): process segments in order, joined by transitions from and to transport.
  coverage::RasterPlan raster;
};

/// What the verified relation and its selector did (mode best).
struct SelectionReport {
  bool verified = false;            ///< the verified relation was used
  std::string selector = "greedy";  ///< greedy | lazy | ilp
  std::string relation = "map";     ///< map | map_oriented | verified
  std::size_t bound_pairs = 0;      ///< pose x point pairs allowed by the reach bound
  std::size_t pairs_checked = 0;    ///< pairs checked with IK + validator
  std::size_t pairs_coverable = 0;  ///< of those, coverable
  std::size_t poses_touched = 0;    ///< poses with at least one checked pair
  int greedy_placements = -1;       ///< size of the greedy cover of the verified relation
  std::string improve = "none";     ///< none | ilp
  double selection_s = 0.0;         ///< wall time of choosing the placements (s, incl. the
                                    ///< verification it triggered and CBC)
  double verification_s = 0.0;      ///< wall time of the pair checks (s)
  int pruned_placements = 0;        ///< redundant partial solutions dropped after planning
  int ilp_placements = -1;          ///< placements of the ILP cover (selector ilp; -1: not run)
  int ilp_lower_bound = -1;         ///< its lower bound
  std::string ilp_status;           ///< "optimal" | "time limit" | "empty"
};

/// The planner's result.
struct Solution {
  std::vector<PartialSolution> partials;
  std::vector<int> covered;  ///< all covered target ids, ascending
  std::size_t target_count = 0;
  std::vector<int> initial_counts;   ///< |R(p)| for every candidate of G before planning
  std::size_t poses_considered = 0;  ///< greedy iterations (including ones covering nothing)
  /// Totals over every coverage planning call, also those that covered nothing (to tell which
  /// phase came up empty).
  std::size_t poses_planned = 0;  ///< planCoverage calls
  std::size_t guards_found = 0;   ///< sum of CoveragePlan::selected_guards
  std::size_t edges_solved = 0;   ///< sum of CoveragePlan::edges_solved
  double reachability_s = 0.0;
  double guard_sampling_s = 0.0;
  double trajectory_planning_s = 0.0;
  double tsp_s = 0.0;
  double total_s = 0.0;
  double timing_s = 0.0;  ///< wall time of timing and re-validating the trajectories (s)
  /// The mission over the partial solutions (pipeline::plan, after timing; planned = false
  /// when the robot has no base model or mode paper without a scenario `mission:` section).
  mission::Mission mission;
  /// The area all partial solutions' tool footprints cover (hits per cell of the prepared
  /// problem's surface cells; total_area_m2 0: not computed), with the footprint width (m) and
  /// the wall time of computing it (s).
  coverage::SweptCoverage swept;
  double swept_width_m = 0.0;
  double swept_s = 0.0;
  double raster_s = 0.0;  ///< wall time of the raster step (s; task.process raster)
  SelectionReport selection;
  /// The run was stopped early (CombinedProgress::should_stop): the partial solutions are the
  /// ones finished before the stop.
  bool interrupted = false;
  /// Guards over all partial solutions.
  std::size_t guardCount() const {
    std::size_t n = 0;
    for (const auto& p : partials) n += p.plan.guards.size();
    return n;
  }
  /// Tool path length over all partial solutions (m).
  double pathLength() const {
    double l = 0.0;
    for (const auto& p : partials) l += p.plan.path_length_m;
    return l;
  }
  /// Execution time over all partial solutions' timed trajectories (s).
  double executionTime() const {
    double t = 0.0;
    for (const auto& p : partials) t += p.timing.duration_s;
    return t;
  }
  /// Invalid samples over all partial solutions' checked timed trajectories.
  std::size_t invalidSamples() const {
    std::size_t n = 0;
    for (const auto& p : partials) n += p.sample_check.invalid;
    return n;
  }
  double coverage() const {
    return target_count == 0 ? 0.0 : static_cast<double>(covered.size()) / target_count;
  }
};

/// Progress reporting and cancellation of a planner run.
struct CombinedProgress {
  /// Called after each partial solution (may be empty).
  std::function<void(const Solution&)> on_partial;
  /// Polled between partial solutions and inside the long loops (verification); returning true
  /// makes the planner stop soon: the partial solution being planned is finished, no further
  /// one is started, and Solution::interrupted is set. Called from worker threads too, so it
  /// must be thread-safe and cheap (e.g. reading a std::atomic<bool>); it never changes what is
  /// planned while it returns false. May be empty (never stop).
  std::function<bool()> should_stop;

  CombinedProgress() = default;
  /// Progress reporting only (implicit, so a plain callback can be passed).
  template <class F, class = std::enable_if_t<std::is_invocable_v<F&, const Solution&> &&
                                              !std::is_same_v<std::decay_t<F>, CombinedProgress>>>
  CombinedProgress(F callback)  // NOLINT(google-explicit-constructor)
      : on_partial(std::move(callback)) {}

  /// True when should_stop is set and returns true.
  bool stopRequested() const { return should_stop && should_stop(); }
};

/// Appends @p part (which covered something) to @p sol: adds its points to @p covered, stamps
/// covered_total and elapsed_s (@p elapsed_s, planner wall time), updates sol.covered and
/// sol.total_s, and reports it to progress.on_partial.
void recordPartial(Solution& sol, PartialSolution part, Bitset& covered, double elapsed_s,
                   const CombinedProgress& progress);

/// Algorithm 1: R from the map (Alg. 2), then repeatedly plan the selected pose (Alg. 3/4),
/// subtract the actually covered points from every R(p'), drop empty entries, until all points
/// are covered or R is empty. Partial solutions that cover nothing are not recorded. When
/// progress.stopRequested() before a placement is planned, the loop ends and the solution is
/// marked interrupted.
Solution planCombined(const CombinedProblem& problem, const CombinedSettings& settings,
                      const coverage::CoveragePlanners& planners,
                      const PlacementSelector& selector = GreedyPlacementSelector(),
                      const CombinedProgress& progress = {});

}  // namespace placecover::placement
