// RunBucketList: an expansion's successors pushed as one run come out in exactly the order of
// BucketOpenList over the same (parent, operator) pairs, whatever the keys and however pushes
// and pops interleave, with two lists sharing one arena as the lazy searches use them.

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

// Internal to the search library; the tests reach it by path.
#include "../../../planner/src/search/open_list.hpp"
#include "../../../planner/src/search/successor_runs.hpp"

namespace lookahead::planner {
namespace {

using detail::BucketOpenList;
using detail::OperatorArena;
using detail::PendingSuccessor;
using detail::RunBucketList;

TEST(SuccessorRuns, PopInTheOrderOfAFifoOfPairs) {
  std::mt19937 rng(11);
  OperatorArena arena;
  RunBucketList all(arena), some(arena);
  BucketOpenList<PendingSuccessor> all_pairs, some_pairs;
  StateId next_state = 0;
  std::size_t popped = 0;
  for (int step = 0; step < 5000; ++step) {
    if (all.empty() || rng() % 3 != 0) {
      // An expansion: up to 40 operators (sometimes none), a key shared by all of them, and
      // every third of them also in the second list.
      const StateId parent = next_state++;
      const Cost key = static_cast<Cost>(rng() % 12), secondary = static_cast<Cost>(rng() % 2);
      const std::uint32_t n = rng() % 41;
      const std::uint64_t begin = arena.size();
      std::vector<OperatorId> chosen;
      for (std::uint32_t i = 0; i < n; ++i) {
        const auto op = static_cast<OperatorId>(rng() % 1000);
        arena.push_back(op);
        all_pairs.push(key, secondary, PendingSuccessor{parent, op});
        if (i % 3 == 0) chosen.push_back(op);
      }
      all.push(key, secondary, parent, begin, n);
      const std::uint64_t chosen_begin = arena.size();
      for (OperatorId op : chosen) {
        arena.push_back(op);
        some_pairs.push(key, secondary, PendingSuccessor{parent, op});
      }
      some.push(key, secondary, parent, chosen_begin, static_cast<std::uint32_t>(chosen.size()));
    } else {
      const bool from_some = !some.empty() && rng() % 2 == 0;
      RunBucketList& runs = from_some ? some : all;
      BucketOpenList<PendingSuccessor>& pairs = from_some ? some_pairs : all_pairs;
      const PendingSuccessor got = runs.pop();
      const PendingSuccessor want = pairs.pop();
      ASSERT_EQ(got.parent, want.parent) << "pop " << popped;
      ASSERT_EQ(got.op, want.op) << "pop " << popped;
      ++popped;
    }
    ASSERT_EQ(all.size(), all_pairs.size());
    ASSERT_EQ(some.size(), some_pairs.size());
  }
  EXPECT_GT(popped, 1000u);
  while (!all.empty()) {
    const PendingSuccessor got = all.pop(), want = all_pairs.pop();
    ASSERT_EQ(got.parent, want.parent);
    ASSERT_EQ(got.op, want.op);
  }
  EXPECT_TRUE(all_pairs.empty());
}

}  // namespace
}  // namespace lookahead::planner
