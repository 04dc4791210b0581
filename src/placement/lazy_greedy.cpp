#include "placecover/placement/lazy_greedy.hpp"

#include <algorithm>

namespace placecover::placement {

bool LazyGreedy::below(const Entry& a, const Entry& b) {
  return a.value < b.value || (a.value == b.value && a.pose > b.pose);
}

LazyGreedy::LazyGreedy(VerifiedRelation& relation, const Bitset& remaining)
    : relation_(relation), excluded_(relation.size(), 0) {
  for (std::size_t g = 0; g < relation.size(); ++g) {
    const std::size_t v = relation.bound(g).countAnd(remaining);
    if (v > 0) heap_.push_back({v, static_cast<int>(g), 0, false});
  }
  std::make_heap(heap_.begin(), heap_.end(), below);
}

int LazyGreedy::next(const Bitset& remaining) {
  ++round_;
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), below);
    Entry top = heap_.back();
    heap_.pop_back();
    const auto g = static_cast<std::size_t>(top.pose);
    if (excluded_[g]) continue;
    if (top.verified && top.stamp == round_) return top.pose;
    if (top.verified) {
      top.value = relation_.coverable(g).countAnd(remaining);
    } else if (top.stamp != round_) {
      top.value = relation_.bound(g).countAnd(remaining);
    } else {
      top.value = relation_.verify(g).countAnd(remaining);
      top.verified = true;
    }
    top.stamp = round_;
    if (top.value == 0) continue;
    heap_.push_back(top);
    std::push_heap(heap_.begin(), heap_.end(), below);
  }
  return -1;
}

void LazyGreedy::exclude(int pose) { excluded_[static_cast<std::size_t>(pose)] = 1; }

std::vector<int> lazyGreedyCover(VerifiedRelation& relation, Bitset remaining,
                                 std::size_t stop_at) {
  LazyGreedy lazy(relation, remaining);
  std::vector<int> picks;
  for (int g = remaining.count() > stop_at ? lazy.next(remaining) : -1; g >= 0;
       g = remaining.count() > stop_at ? lazy.next(remaining) : -1) {
    picks.push_back(g);
    remaining.subtract(relation.coverable(static_cast<std::size_t>(g)));
  }
  return picks;
}

}  // namespace placecover::placement
