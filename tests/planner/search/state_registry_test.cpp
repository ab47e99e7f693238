#include "lookahead/planner/search/state_registry.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>

#include "task_builder.hpp"

namespace lookahead::planner {
namespace {

using testing::TaskBuilder;

GroundTask blocks_like_task() {
  // Three "positions" per block (on-table, on-other, held) as one mutex group each.
  TaskBuilder b;
  b.init({"a-table", "b-table", "clear-a", "clear-b", "hand-empty"})
      .goal({"a-on-b"})
      .mutex({"a-table", "a-on-b", "a-held"})
      .mutex({"b-table", "b-on-a", "b-held"});
  b.fact("clear-a");
  b.fact("clear-b");
  b.fact("hand-empty");
  return b.build();
}

TEST(StateRegistry, DeduplicatesAndHandsOutDenseIds) {
  GroundTask task = TaskBuilder().init({"p"}).goal({"q"}).build();
  TaskBuilder extra;
  for (int i = 0; i < 130; ++i) task.fact_names.push_back(testing::numbered("x", i));
  StatePacker packer(task);
  StateRegistry registry(packer);
  std::vector<std::uint64_t> bits(fact_words(task), 0);
  std::vector<StateId> ids;
  for (FactId f = 0; f < task.num_facts(); ++f) {
    std::fill(bits.begin(), bits.end(), 0);
    set_fact(bits.data(), f);
    const auto [id, is_new] = registry.insert(bits.data());
    EXPECT_TRUE(is_new);
    EXPECT_EQ(id, f);
  }
  for (FactId f = 0; f < task.num_facts(); ++f) {
    std::fill(bits.begin(), bits.end(), 0);
    set_fact(bits.data(), f);
    const auto [id, is_new] = registry.insert(bits.data());
    EXPECT_FALSE(is_new);
    EXPECT_EQ(id, f);
    std::vector<std::uint64_t> out(bits.size(), ~std::uint64_t{0});
    registry.unpack(id, out.data());
    EXPECT_EQ(out, bits);
  }
  EXPECT_EQ(registry.size(), task.num_facts());
  // 132 facts: stored as five 32-bit units.
  EXPECT_EQ(registry.bytes_per_state(), 20u);
}

TEST(StateRegistry, ManyRandomStatesSurviveTableGrowth) {
  GroundTask task;
  for (int i = 0; i < 100; ++i) task.fact_names.push_back(testing::numbered("f", i));
  StatePacker packer(task);
  StateRegistry registry(packer);
  std::mt19937 rng(42);
  std::set<std::vector<std::uint64_t>> distinct;
  std::vector<std::vector<std::uint64_t>> inserted;
  for (int i = 0; i < 50000; ++i) {
    std::vector<std::uint64_t> bits(2);
    bits[0] = rng() % 64;  // many duplicates
    bits[1] = (std::uint64_t{rng()} & 0xfffffffffull) % 1000;
    const auto [id, is_new] = registry.insert(bits.data());
    EXPECT_EQ(is_new, distinct.insert(bits).second);
    if (is_new) {
      EXPECT_EQ(id, inserted.size());
      inserted.push_back(bits);
    }
  }
  EXPECT_EQ(registry.size(), distinct.size());
  std::vector<std::uint64_t> out(2);
  for (StateId id = 0; id < inserted.size(); ++id) {
    registry.unpack(id, out.data());
    ASSERT_EQ(out, inserted[id]);
  }
}

TEST(StateRegistry, StagedBatchesGiveTheSameIdsAsSingleInserts) {
  // Batches as an expansion makes them: duplicates inside a batch, across batches, table
  // growth in the middle of a batch; packed (mutex groups) and identity layouts.
  for (bool grouped : {false, true}) {
    GroundTask task = grouped ? blocks_like_task() : GroundTask{};
    for (int i = 0; i < 90; ++i) task.fact_names.push_back(testing::numbered("g", i));
    const StatePacker packer(task);
    StateRegistry single(packer), staged(packer);
    std::mt19937 rng(7);
    const std::size_t words = fact_words(task);
    std::vector<FactState> batch;
    for (int round = 0; round < 3000; ++round) {
      const std::size_t n = 1 + rng() % 12;
      batch.assign(n, FactState(words));
      staged.clear_staged();
      for (std::size_t i = 0; i < n; ++i) {
        FactState& state = batch[i];
        if (grouped) state.set(rng() % 3);  // at most one fact of the first group
        for (int k = 0; k < 3; ++k) state.set(static_cast<FactId>(10 + rng() % 20));  // g* facts
        staged.stage(state.bits());
      }
      for (std::size_t i = 0; i < n; ++i) {
        const auto expected = single.insert(batch[i].bits());
        const auto got = staged.insert_staged(i);
        ASSERT_EQ(got, expected) << "round " << round << " item " << i;
      }
    }
    EXPECT_GT(single.size(), 1000u);  // the table grew several times
    ASSERT_EQ(staged.size(), single.size());
    FactState a(words), b(words);
    for (StateId id = 0; id < single.size(); ++id) {
      single.unpack(id, a.bits());
      staged.unpack(id, b.bits());
      ASSERT_EQ(a, b) << id;
    }
  }
}

TEST(StatePacker, MutexGroupsShrinkStatesAndRoundTrip) {
  GroundTask task = blocks_like_task();
  // Pad with facts so that the plain bitset needs two words.
  for (int i = 0; i < 60; ++i) task.fact_names.push_back(testing::numbered("pad", i));
  // Make the padding one big mutex group: 60 facts + none -> 6 bits.
  std::vector<FactId> group;
  for (FactId f = task.num_facts() - 60; f < task.num_facts(); ++f) group.push_back(f);
  task.mutex_groups.push_back(group);
  StatePacker plain(task, false);
  StatePacker packed(task, true);
  EXPECT_EQ(plain.packed_words(), 2u);
  EXPECT_EQ(packed.packed_words(), 1u);
  EXPECT_FALSE(packed.is_identity());

  // Every state that respects the groups round-trips.
  std::mt19937 rng(7);
  StateRegistry registry(packed);
  std::set<std::vector<std::uint64_t>> seen;
  for (int i = 0; i < 2000; ++i) {
    std::vector<std::uint64_t> bits(packed.fact_words(), 0);
    for (const auto& g : task.mutex_groups) {
      const std::size_t pick = rng() % (g.size() + 1);
      if (pick < g.size()) set_fact(bits.data(), g[pick]);
    }
    for (FactId f : {FactId{2}, FactId{3}, FactId{4}})  // clear-a, clear-b, hand-empty
      if (rng() % 2) set_fact(bits.data(), f);
    const auto [id, is_new] = registry.insert(bits.data());
    EXPECT_EQ(is_new, seen.insert(bits).second);
    std::vector<std::uint64_t> out(bits.size(), 0);
    registry.unpack(id, out.data());
    ASSERT_EQ(out, bits);
  }
  // 2 + 2 + 6 bits for the groups, 3 single bits: one 32-bit unit.
  EXPECT_EQ(packed.packed_bits(), 13u);
  EXPECT_EQ(registry.bytes_per_state(), 4u);
}

TEST(StatePacker, RejectsOverlappingGroupsAndViolatingInitialState) {
  GroundTask overlap =
      TaskBuilder().init({"a"}).goal({"b"}).mutex({"a", "b"}).mutex({"b", "c"}).build();
  EXPECT_THROW(StatePacker{overlap}, std::invalid_argument);
  GroundTask violating = TaskBuilder().init({"a", "b"}).goal({"b"}).mutex({"a", "b"}).build();
  EXPECT_THROW(StatePacker{violating}, std::invalid_argument);
}

}  // namespace
}  // namespace lookahead::planner
