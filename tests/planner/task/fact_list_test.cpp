// FactList: the small-buffer fact lists of GroundOperator behave like std::vector<FactId>,
// inline (up to FactList::kInline facts) and on the heap, through copies and moves.

#include <gtest/gtest.h>

#include <numeric>
#include <span>
#include <utility>
#include <vector>

#include "lookahead/planner/fact_list.hpp"

namespace lookahead::planner {
namespace {

std::vector<FactId> iota(std::size_t n, FactId first = 0) {
  std::vector<FactId> v(n);
  std::iota(v.begin(), v.end(), first);
  return v;
}

std::vector<FactId> contents(const FactList& list) {
  return {list.begin(), list.end()};
}

TEST(FactList, PushBackAcrossTheInlineLimitKeepsEveryFact) {
  FactList list;
  EXPECT_TRUE(list.empty());
  for (FactId f = 0; f < 3 * FactList::kInline + 1; ++f) {
    list.push_back(10 + f);
    ASSERT_EQ(list.size(), f + 1);
    ASSERT_EQ(contents(list), iota(f + 1, 10));
  }
  EXPECT_EQ(list.front(), 10u);
  EXPECT_EQ(list.back(), 10 + 3 * FactList::kInline);
  EXPECT_GT(list.capacity(), FactList::kInline);
}

TEST(FactList, CopiesAndMovesAreDeepForInlineAndHeapLists) {
  for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{FactList::kInline},
                        std::size_t{FactList::kInline + 1}, std::size_t{40}}) {
    SCOPED_TRACE(n);
    const std::vector<FactId> expected = iota(n, 7);
    FactList original = expected;
    FactList copy = original;
    ASSERT_EQ(contents(copy), expected);
    if (n > 0) {
      copy[0] = 999;  // the copy owns its facts
      EXPECT_EQ(original[0], 7u);
    }
    FactList moved = std::move(original);
    EXPECT_EQ(contents(moved), expected);
    EXPECT_TRUE(original.empty());  // moved-from lists are defined empty
    original.push_back(3);          // a moved-from list is usable
    EXPECT_EQ(contents(original), (std::vector<FactId>{3}));

    FactList target = iota(FactList::kInline + 3, 100);  // heap storage, replaced below
    target = moved;
    EXPECT_EQ(contents(target), expected);
    FactList other = iota(2, 50);
    target = std::move(other);
    EXPECT_EQ(contents(target), iota(2, 50));
    const FactList& self = target;
    target = self;
    EXPECT_EQ(contents(target), iota(2, 50));
  }
}

TEST(FactList, ResizeComparisonAndSpanView) {
  FactList list = {5, 6, 7, 8, 9, 10};
  list.resize(2);
  EXPECT_EQ(list, (std::vector<FactId>{5, 6}));
  EXPECT_FALSE(list == (std::vector<FactId>{5, 6, 7}));
  list.resize(4);
  EXPECT_EQ(list, (std::vector<FactId>{5, 6, 0, 0}));
  EXPECT_EQ(list, (FactList{5, 6, 0, 0}));
  list.clear();
  EXPECT_TRUE(list.empty());
  list = {4, 2};
  const std::span<const FactId> view = list;
  ASSERT_EQ(view.size(), 2u);
  EXPECT_EQ(view[0], 4u);
  EXPECT_EQ(view[1], 2u);
  list.reserve(100);  // moves the facts to the heap
  EXPECT_EQ(list, (std::vector<FactId>{4, 2}));
  EXPECT_GE(list.capacity(), 100u);
}

}  // namespace
}  // namespace lookahead::planner
