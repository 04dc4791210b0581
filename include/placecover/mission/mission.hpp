#pragma once
/// @file
/// The mission: the placements in an order that minimises base travel time (an asymmetric tour
/// over the placements, from an optional start and back to it on request), the collision-free
/// base legs between them, setup and arm time. Plain data plus planMission().

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "placecover/constraints/state_validator.hpp"
#include "placecover/mission/base_path.hpp"
#include "placecover/robot/base_model.hpp"

namespace placecover::mission {

/// The scenario's `mission:` section (docs/scenario-format.md).
struct MissionSpec {
  bool given = false;      ///< the scenario has a `mission:` section
  bool has_start = false;  ///< `start` given
  Pose2 start = Pose2::Zero();
  bool return_to_start = false;  ///< `return: true` (needs a start)
  /// placements (the plan's cover as it is) | time (pipeline::improveMissionTime: local search
  /// over the cover on setup + travel + arm time)
  std::string objective = "placements";
  /// s per leg search (BasePlannerSettings::time_limit): a safety net; the sample budget is
  /// meant to end a search first, so that legs do not depend on the machine's speed
  double leg_time_limit = 10.0;
  std::uint64_t leg_max_samples = 5000;  ///< samples per leg search (0: only the time limit)
};

/// One leg of the mission.
struct MissionLeg {
  int from = -1;  ///< partial solution index, -1: the start
  int to = -1;    ///< partial solution index, -1: the start (return leg)
  BaseLeg leg;
};

/// A planned mission (Solution::mission).
struct Mission {
  bool planned = false;  ///< planMission ran (a base model and placements were there)
  std::string objective = "placements";
  std::string motion;  ///< robot::toString(base motion)
  bool has_start = false;
  Pose2 start = Pose2::Zero();
  bool return_to_start = false;
  std::vector<int> order;  ///< partial solution indices in visiting order
  std::vector<MissionLeg> legs;
  bool complete = true;             ///< every leg was found
  double setup_time_s = 0.0;        ///< setup_time x placements
  double base_travel_time_s = 0.0;  ///< sum of the found legs' times
  double arm_time_s = 0.0;          ///< sum of the partials' execution times
  double total_time_s = 0.0;        ///< setup + travel + arm
  std::size_t pairs_planned =
      0;                        ///< legs planned (a pair and its reverse count once when symmetric)
  std::size_t pairs_total = 0;  ///< legs an eager planner would plan (same counting)
  int tour_rounds = 0;          ///< lazy rounds (tour on bounds, plan its legs)
  double lower_bound_s = 0.0;   ///< tour cost with unplanned legs at their lower bounds
  double planning_s = 0.0;      ///< wall time of planMission (s)
  /// objective time: the local search over the cover (pipeline::improveMissionTime).
  int search_moves = 0;     ///< candidate moves evaluated (coverage planned, mission re-solved)
  int search_accepted = 0;  ///< moves that lowered the total and were kept
  /// The best total time (s) the search saw per number of placements (ascending placements),
  /// each entry a cover of the same points: the (placements, mission time) trade-off.
  std::vector<std::pair<int, double>> pareto;
};

/// Legs planned by earlier planMission calls, keyed by their endpoints (exact pose values), so
/// that re-solving the tour over a changed set of placements plans only the new pairs. A leg
/// depends only on its endpoints, the planner settings and the seed, so a cached leg is the one
/// planMission would plan again. Not thread-safe (planMission fills it between its parallel
/// rounds); use it with one validator, base, settings and seed only.
struct LegCache {
  std::map<std::array<double, 6>, BaseLeg> legs;
};

/// Settings of planMission beyond the spec.
struct MissionSettings {
  BasePlannerSettings planner;    ///< time_limit / max_samples overwritten from the spec
  int max_exact_placements = 13;  ///< Held-Karp up to this many placements, 2-opt + Or-opt above
  /// Legs planned per lazy round: of the tour's unplanned legs those with the largest lower
  /// bounds (0: all of them). Fixed, so that the mission does not depend on the thread count.
  int legs_per_round = 2;
  LegCache* cache = nullptr;  ///< legs to reuse and extend (null: plan every leg afresh)
};

/// The order of @p n placements (nodes 1..n of @p cost, node 0 the start) on the (n+1)^2 cost
/// matrix (a very large cost: no leg): a tour from node 0 through every node, back to 0 only when
/// @p closed (else the return costs nothing). With @p has_start false node 0 is a free start
/// (its row must be 0). Exact up to @p max_exact placements. Returns the placements (1..n).
std::vector<int> orderPlacements(const Eigen::MatrixXd& cost, bool closed, int max_exact = 13);

/// Cost of visiting @p order (nodes 1..n) from node 0 on @p cost, back to 0 when @p closed.
double orderCost(const Eigen::MatrixXd& cost, const std::vector<int>& order, bool closed);

/// The region the legs' searches sample (BasePlannerSettings::bounds): the box of @p poses
/// (x, y) grown by @p margin, for a car by at least two turning radii (room for its turns).
Eigen::AlignedBox2d samplingBounds(const std::vector<Pose2>& poses, const robot::BaseModel& base,
                                   double margin = 2.0);

/// Plans the mission over the base poses @p placements (world; in partial solution order) with
/// arm times @p arm_times (s, one per placement): order by lazy tour on travel time, legs planned
/// only for the pairs the tour uses, legs in parallel (TBB), deterministic from @p seed at any
/// thread count. @throws InvalidArgument as MotionModel / BasePlanner, or a return without start
Mission planMission(std::shared_ptr<const constraints::StateValidator> validator,
                    const robot::BaseModel& base, const std::vector<Eigen::Isometry3d>& placements,
                    const std::vector<double>& arm_times, const MissionSpec& spec,
                    std::uint64_t seed, MissionSettings settings = {});

}  // namespace placecover::mission
