// The relaxed task's compressions are exact. Merging task operators that have the same
// precondition set and cost into one relaxed operator, skipping offers to a shared effect set
// that cannot be cheaper than an earlier one, and packing operator states into 8 bytes leave
// every fact cost (hadd and hmax, full and goal-stopped explorations) as in the plain
// relaxation, huge costs included; and every fact's credited achiever really adds it at that
// cost. (LM-cut's incremental hmax with effect sets: lmcut_test.cpp.)

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

// The relaxation is internal to the search library; the tests reach it by path.
#include "../../../planner/src/search/relaxed_exploration.hpp"
#include "task_builder.hpp"

namespace lookahead::planner {
namespace {

using detail::Combine;
using detail::RelaxedExploration;
using detail::RelaxedTask;

// The credited achiever of every reached fact adds it, and the fact's cost is the achiever's
// cost plus the sum (Add) or maximum (Max) of its preconditions' costs.
template <Combine C>
void expect_sound_achievers(const GroundTask& task, const RelaxedTask& relaxed,
                            const RelaxedExploration& x) {
  for (std::uint32_t f = 0; f < relaxed.task_facts; ++f) {
    const Cost c = x.fact_cost(f);
    const std::uint32_t op = x.reached_by(f);
    if (c >= detail::kInfiniteCost || op == detail::kNone) continue;
    ASSERT_LT(op, task.operators.size());
    const auto& o = task.operators[op];
    ASSERT_TRUE(std::find(o.add_effects.begin(), o.add_effects.end(), f) != o.add_effects.end());
    Cost pre = 0;
    for (FactId p : o.preconditions)
      pre = C == Combine::Add ? pre + x.fact_cost(p) : std::max(pre, x.fact_cost(p));
    ASSERT_EQ(c, pre + o.cost) << "fact " << f << " achiever " << o.name;
  }
}

template <Combine C>
void compare_variants(const GroundTask& task, bool stop_at_goal, int& compared) {
  RelaxedTask plain(task, false);
  plain.use_effect_sets = false;
  std::vector<RelaxedTask> variants;  // complete before the explorations refer to them
  for (bool merge : {false, true})
    for (bool sets : {false, true}) {
      variants.emplace_back(task, merge);
      variants.back().use_effect_sets = sets;
    }
  RelaxedExploration reference(plain);
  reference.allow_packing(false);  // the 16-byte operator states; the variants pack
  std::vector<RelaxedExploration> explorations;
  explorations.reserve(variants.size());
  for (const auto& v : variants) explorations.emplace_back(v);
  for (const auto& state : testing::reachable_states(task, 40)) {
    const auto bits = testing::bits_of(task, state);
    reference.explore<C>(bits.data(), plain.cost.data(), stop_at_goal);
    for (std::size_t i = 0; i < variants.size(); ++i) {
      explorations[i].explore<C>(bits.data(), variants[i].cost.data(), stop_at_goal);
      const bool goal_reached = reference.op_fired(plain.goal_op);
      ASSERT_EQ(explorations[i].op_fired(variants[i].goal_op), goal_reached);
      if (goal_reached) {
        ASSERT_EQ(explorations[i].op_total(variants[i].goal_op), reference.op_total(plain.goal_op));
      }
      if (!stop_at_goal) {
        for (std::uint32_t f = 0; f < plain.num_facts; ++f)
          ASSERT_EQ(explorations[i].fact_cost(f), reference.fact_cost(f)) << "variant " << i;
        expect_sound_achievers<C>(task, variants[i], explorations[i]);
      }
      ++compared;
    }
  }
}

TEST(RelaxedTask, MergingAndEffectSetsKeepEveryFactCost) {
  std::mt19937 rng(424242);
  int compared = 0;
  for (int round = 0; round < 150; ++round) {
    const GroundTask task = testing::random_task_with_twins(rng, round % 3 == 0 ? 1 : 5);
    compare_variants<Combine::Add>(task, false, compared);
    compare_variants<Combine::Max>(task, false, compared);
    compare_variants<Combine::Add>(task, true, compared);
    compare_variants<Combine::Max>(task, true, compared);
  }
  EXPECT_GT(compared, 10000);
}

TEST(RelaxedTask, HugeCostsFallBackFromPackedStatesExactly) {
  // Costs near 2^43: sums leave the packed layout's range, and explore() must redo the
  // exploration with full-width states, giving the same costs as never packing.
  std::mt19937 rng(5150);
  int compared = 0;
  for (int round = 0; round < 100; ++round) {
    GroundTask task = testing::random_task_with_twins(rng, 3);
    for (auto& o : task.operators) o.cost = (o.cost + 1) * (Cost{1} << 43);
    const RelaxedTask relaxed(task, true);
    RelaxedExploration packed(relaxed), wide(relaxed);
    wide.allow_packing(false);
    for (const auto& state : testing::reachable_states(task, 20)) {
      const auto bits = testing::bits_of(task, state);
      packed.explore<Combine::Add>(bits.data(), relaxed.cost.data(), false);
      wide.explore<Combine::Add>(bits.data(), relaxed.cost.data(), false);
      for (std::uint32_t f = 0; f < relaxed.num_facts; ++f)
        ASSERT_EQ(packed.fact_cost(f), wide.fact_cost(f));
      ASSERT_EQ(packed.op_fired(relaxed.goal_op), wide.op_fired(relaxed.goal_op));
      if (wide.op_fired(relaxed.goal_op)) {
        ASSERT_EQ(packed.op_total(relaxed.goal_op), wide.op_total(relaxed.goal_op));
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 50);
}

TEST(RelaxedTask, MergedOperatorsShareOneRelaxedOperator) {
  GroundTask t;
  t.fact_names = {"a", "b", "c", "d"};
  auto op = [&](std::vector<FactId> pre, std::vector<FactId> add, Cost cost) {
    GroundOperator o;
    o.name = testing::numbered("o", static_cast<long long>(t.operators.size()));
    o.preconditions = pre;
    o.add_effects = add;
    o.cost = cost;
    t.operators.push_back(o);
  };
  op({0}, {1}, 1);     // 0
  op({0}, {2}, 1);     // 1: same preconditions and cost as 0
  op({0}, {2, 3}, 2);  // 2: same preconditions, other cost
  op({1}, {2}, 1);     // 3
  op({0}, {1, 2}, 1);  // 4: merges with 0 and 1
  t.initial_state = {0};
  t.goal = {3};
  const RelaxedTask merged(t, true);
  EXPECT_EQ(merged.num_ops, 4u);  // {0,1,4}, {2}, {3}, goal
  EXPECT_EQ(merged.relaxed_of[0], merged.relaxed_of[1]);
  EXPECT_EQ(merged.relaxed_of[0], merged.relaxed_of[4]);
  EXPECT_NE(merged.relaxed_of[0], merged.relaxed_of[2]);
  const std::uint32_t r = merged.relaxed_of[0];
  // Union of the members' effects, each credited to the first member adding it.
  ASSERT_EQ(merged.eff_begin[r + 1] - merged.eff_begin[r], 2u);
  EXPECT_EQ(merged.eff[merged.eff_begin[r]], 1u);
  EXPECT_EQ(merged.eff_op[merged.eff_begin[r]], 0u);
  EXPECT_EQ(merged.eff[merged.eff_begin[r] + 1], 2u);
  EXPECT_EQ(merged.eff_op[merged.eff_begin[r] + 1], 1u);
  // {2} is the effect set of operator 3 and of no merged operator, {1, 2} of the merged one.
  EXPECT_NE(merged.eff_set[r], merged.eff_set[merged.relaxed_of[3]]);
  const RelaxedTask plain(t, false);
  EXPECT_EQ(plain.num_ops, 6u);
  EXPECT_EQ(plain.eff_set[1], plain.eff_set[3]);  // both add exactly {c}
}

TEST(RelaxedTask, SatelliteLikeTurningShrinks) {
  // turn(to, from): pre pointing(from), add pointing(to), the IPC satellite domain's turn_to
  // with to == from allowed. D^2 operators, D precondition sets, one effect set.
  constexpr FactId kDirections = 12;
  GroundTask t;
  for (FactId d = 0; d < kDirections; ++d)
    t.fact_names.push_back(testing::numbered("pointing-d", d));
  for (FactId from = 0; from < kDirections; ++from)
    for (FactId to = 0; to < kDirections; ++to) {
      GroundOperator o;
      o.name = testing::numbered("turn-", from * kDirections + to);
      o.preconditions = {from};
      o.add_effects = {to};
      if (to != from) o.delete_effects = {from};
      t.operators.push_back(o);
    }
  t.initial_state = {0};
  t.goal = {kDirections - 1};
  const RelaxedTask merged(t, true);
  EXPECT_EQ(merged.num_ops, kDirections + 1);  // one per direction turned from, and the goal
  EXPECT_EQ(merged.num_sets, 2u);              // all directions, and the goal fact
  EXPECT_TRUE(merged.use_effect_sets);
  RelaxedExploration x(merged);
  const auto bits = testing::bits_of(t, testing::initial(t));
  x.explore<Combine::Add>(bits.data(), merged.cost.data(), false);
  for (FactId d = 1; d < kDirections; ++d) {
    EXPECT_EQ(x.fact_cost(d), 1);
    EXPECT_EQ(x.reached_by(d), d);  // turn(d, d0): operator 0 * kDirections + d
  }
  // Without merging nothing shares preconditions, but each single effect is a shared set.
  const RelaxedTask plain(t, false);
  EXPECT_EQ(plain.num_ops, kDirections * kDirections + 1);
  EXPECT_EQ(plain.num_sets, kDirections + 1);
  EXPECT_TRUE(plain.use_effect_sets);
  // A task whose operators share nothing keeps one relaxed operator each and no sets in use.
  GroundTask chain;
  for (FactId f = 0; f < 6; ++f) chain.fact_names.push_back(testing::numbered("f", f));
  for (FactId f = 0; f + 1 < 6; ++f) {
    GroundOperator o;
    o.name = testing::numbered("step", f);
    o.preconditions = {f};
    o.add_effects = {f + 1};
    chain.operators.push_back(o);
  }
  chain.initial_state = {0};
  chain.goal = {5};
  const RelaxedTask unshared(chain, true);
  EXPECT_EQ(unshared.num_ops, chain.operators.size() + 1);
  EXPECT_FALSE(unshared.use_effect_sets);
}

}  // namespace
}  // namespace lookahead::planner
