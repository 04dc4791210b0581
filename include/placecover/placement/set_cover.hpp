#pragma once
/// @file
/// Minimum set cover (which placements cover the target points with the fewest of them) as an
/// integer programme solved by COIN-OR CBC, with an LP lower bound when the time limit is hit.

#include <cstddef>
#include <vector>

#include "placecover/placement/bitset.hpp"

namespace placecover::placement {

/// Settings of solveSetCover.
struct SetCoverSettings {
  double time_limit_s = 60.0;  ///< CBC wall-clock limit (s); the best bound so far is reported
  /// Fraction in (0, 1] of the coverable elements (those in at least one set) that the chosen
  /// sets must cover; 1: every coverable element.
  double coverage = 1.0;
};

/// How solveSetCover ended.
enum class SetCoverStatus {
  kOptimal,    ///< `chosen` is a proven minimum
  kTimeLimit,  ///< `chosen` is the best integer solution found; `lower_bound` <= the optimum
  kEmpty,      ///< no element is coverable (every set is empty): nothing to choose
};

/// Lower-case name of @p s ("optimal", "time limit", "empty").
const char* toString(SetCoverStatus s);

/// Result of solveSetCover.
struct SetCoverResult {
  SetCoverStatus status = SetCoverStatus::kEmpty;
  std::vector<int> chosen;    ///< indices into the input sets, ascending
  int lower_bound = 0;        ///< ceil of CBC's best bound: no cover has fewer sets
  std::size_t coverable = 0;  ///< elements in at least one set
  std::size_t required = 0;   ///< elements the chosen sets had to cover (coverage * coverable)
  std::size_t covered = 0;    ///< elements the chosen sets cover
  double runtime_s = 0.0;     ///< wall time of the solve
  int greedy_count = 0;       ///< sets of the greedy cover used as CBC's first incumbent
};

/// Solves min sum x_s subject to covering at least `required` coverable elements, x_s binary
/// (the partial-coverage form adds continuous y_e <= sum_{s ∋ e} x_s, sum y_e >= required).
/// Deterministic: single-threaded CBC with fixed seeds, so the same input gives the same result.
/// @param sets one bitset per candidate, all of size @p universe
/// @throws InvalidArgument when a set's size differs from @p universe, or coverage is not in
/// (0, 1] or the time limit is not > 0
SetCoverResult solveSetCover(const std::vector<Bitset>& sets, std::size_t universe,
                             const SetCoverSettings& settings = {});

/// Greedy cover of the same problem (most new elements first, ties to the lowest index), stopping
/// once `required` elements are covered; indices in pick order.
std::vector<int> greedySetCover(const std::vector<Bitset>& sets, std::size_t universe,
                                std::size_t required);

}  // namespace placecover::placement
