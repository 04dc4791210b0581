#include "placecover/placement/bitset.hpp"

#include <gtest/gtest.h>

namespace placecover::placement {
namespace {

TEST(Bitset, SubtractCountAndIds) {
  Bitset a(130);
  Bitset b(130);
  for (int i : {0, 63, 64, 129}) a.set(static_cast<std::size_t>(i));
  b.set(64);
  a.subtract(b);
  EXPECT_EQ(a.count(), 3U);
  EXPECT_EQ(a.ids(), (std::vector<int>{0, 63, 129}));
  EXPECT_FALSE(a.none());
}

}  // namespace
}  // namespace placecover::placement
