#pragma once
/// @file
/// Lazy greedy placement choice (CELF, Leskovec et al. 2007) over the verified relation: poses sit
/// in a max-heap keyed by an upper bound of their coverable remaining points, which only falls as
/// points get covered. A popped key that is stale is refreshed and pushed back: first the cheap
/// reach-bound count, then, once a fresh bound is on top, the verified count (the pose is
/// verified then, once). A freshly verified count on top is the greedy choice. It picks exactly
/// what the eager greedy rule picks on the verified relation, while verifying only the poses that
/// can matter.

#include <cstdint>
#include <vector>

#include "placecover/placement/verified_relation.hpp"

namespace placecover::placement {

/// CELF lazy greedy selector (stateful: each pose is picked at most once).
class LazyGreedy {
 public:
  /// Keys every pose of @p relation by |bound(p) ∩ remaining|; poses with key 0 are left out.
  LazyGreedy(VerifiedRelation& relation, const Bitset& remaining);
  /// The not yet picked pose with the most coverable points of @p remaining (ties to the lowest
  /// pose index), or -1 when no pose covers any. @p remaining may only shrink between calls.
  int next(const Bitset& remaining);
  /// Never picks @p pose (e.g. one planned already).
  void exclude(int pose);

 private:
  struct Entry {
    std::size_t value = 0;
    int pose = -1;
    std::uint64_t stamp = 0;  ///< round the value was computed in
    bool verified = false;    ///< value counts verified points (else reach-bound points)
  };
  static bool below(const Entry& a, const Entry& b);
  VerifiedRelation& relation_;
  std::vector<Entry> heap_;
  std::vector<char> excluded_;
  std::uint64_t round_ = 0;
};

/// The greedy cover of @p remaining by lazy greedy: picks poses (and subtracts their coverable
/// points) until no pose covers a remaining point, or until at most @p stop_at points remain;
/// pose indices in pick order.
std::vector<int> lazyGreedyCover(VerifiedRelation& relation, Bitset remaining,
                                 std::size_t stop_at = 0);

}  // namespace placecover::placement
