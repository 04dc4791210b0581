#pragma once
/// @file
/// Algorithm 1 on the verified relation (mode best): the next placement is chosen by a selector
/// over lazily verified coverable sets (lazy greedy, eager greedy, or the set-cover ILP), guard
/// sampling starts from the verified points and their IK solutions, and redundant partial
/// solutions are dropped at the end.

#include "placecover/placement/combined_planner.hpp"
#include "placecover/placement/verified_relation.hpp"

namespace placecover::placement {

/// How the next placement is chosen from the verified relation.
enum class SelectorKind {
  kGreedy,  ///< eager greedy: verify every pair first, then the paper's rule on exact counts
  kLazy,    ///< CELF lazy greedy: the same picks, verifying only the pairs that can matter
  kIlp,     ///< verify every pair, solve the minimum set cover (CBC), plan its placements
};

/// "greedy" | "lazy" | "ilp".
const char* toString(SelectorKind k);

/// What improves the greedy cover before any placement is planned.
enum class ImproveKind {
  kNone,  ///< plan the greedy cover as it is
  kIlp,   ///< minimum set cover (CBC, greedy as first incumbent) over the poses verified so far
};

/// "none" | "ilp".
const char* toString(ImproveKind k);

/// Settings of planVerified.
struct VerifiedPlanSettings {
  SelectorKind selector = SelectorKind::kLazy;
  ImproveKind improve = ImproveKind::kIlp;  ///< for selectors greedy and lazy
  VerifySettings verify;
  bool prune_redundant = true;     ///< drop partial solutions whose points the others cover
  double ilp_time_limit_s = 10.0;  ///< CBC time limit of selector ilp (s)
};

/// Algorithm 1 with the verified relation. First the placements are chosen as a set cover of the
/// verified relation (see SelectorKind, ImproveKind); they are planned in that order, each for
/// its coverable points not yet covered (guard sampling seeded with the verified
/// configurations); points that planning missed are then picked up by the lazy greedy rule over
/// the other poses, until no pose covers a remaining point. Deterministic in settings.seed at
/// any thread count.
Solution planVerified(const CombinedProblem& problem, const CombinedSettings& settings,
                      const VerifiedPlanSettings& verified,
                      const coverage::CoveragePlanners& planners,
                      const CombinedProgress& progress = {});

/// Drops partial solutions whose covered points all lie within the coverage radius of a guard
/// of another kept partial solution (smallest first); their points are handed to the guards
/// that cover them, so no covered point is lost. Returns the number dropped.
int pruneRedundantPartials(Solution& solution, const coverage::TargetPoints& targets,
                           double coverage_radius);

}  // namespace placecover::placement
