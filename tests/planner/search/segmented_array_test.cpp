// SegmentedArray: indices across block boundaries, stable storage, clear() reusing blocks.

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

// Internal to the search library; the tests reach it by path.
#include "../../../planner/src/search/segmented_array.hpp"

namespace lookahead::planner {
namespace {

TEST(SegmentedArray, BehavesLikeAVectorAcrossBlocks) {
  detail::SegmentedArray<std::uint64_t> a;
  std::vector<std::uint64_t> v;
  std::mt19937 rng(3);
  for (int step = 0; step < 20000; ++step) {
    if (v.empty() || rng() % 4 != 0) {
      const std::uint64_t x = rng();
      a.push_back(x);
      v.push_back(x);
    } else {
      ASSERT_EQ(a.back(), v.back());
      a.pop_back();
      v.pop_back();
    }
    ASSERT_EQ(a.size(), v.size());
  }
  for (std::size_t i = 0; i < v.size(); ++i) ASSERT_EQ(a[i], v[i]) << i;
  a[v.size() / 2] = 7;
  EXPECT_EQ(a[v.size() / 2], 7u);
}

TEST(SegmentedArray, StorageNeverMovesAndClearKeepsBlocks) {
  detail::SegmentedArray<std::uint32_t> a;
  a.push_back(1);
  const std::uint32_t* first = &a[0];
  for (std::uint32_t i = 0; i < 5000; ++i) a.push_back(i);
  EXPECT_EQ(&a[0], first);  // a vector would have moved it many times
  EXPECT_EQ(a[0], 1u);
  EXPECT_EQ(a[5000], 4999u);
  // Blocks of 16, 32, ...: 5001 entries need blocks up to 4096, 8176 entries in all.
  EXPECT_EQ(a.capacity(), 8176u);
  a.clear();
  EXPECT_TRUE(a.empty());
  EXPECT_EQ(a.capacity(), 8176u);
  a.push_back(42);
  EXPECT_EQ(&a[0], first);
  EXPECT_EQ(a[0], 42u);
}

}  // namespace
}  // namespace lookahead::planner
