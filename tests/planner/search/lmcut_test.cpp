// LM-cut's incremental hmax against the full recomputation: reduce_max after random cost
// reductions leaves the same fact costs and supporters as exploring again, and on every
// reachable state of small random tasks both LM-cut variants give the same value (they use
// the same canonical supporter rule), admissible against explicit-state Dijkstra and at
// least hmax.

#include <gtest/gtest.h>

#include <map>
#include <queue>
#include <random>

// The heuristic class is internal to the search library; the tests reach it by path.
#include "../../../planner/src/search/lmcut.hpp"
#include "../../../planner/src/search/relaxed_exploration.hpp"
#include "task_builder.hpp"

namespace lookahead::planner {
namespace {

TEST(LmCut, ReduceMaxEqualsExploringAgain) {
  std::mt19937 rng(7);
  int reductions = 0;
  for (int round = 0; round < 600; ++round) {
    // Every third round: operators sharing effect sets, and the sets used (an offer that
    // cannot beat the set's lowest is skipped, in reduce_max too).
    const bool shared = round % 3 == 2;
    const auto plain_task = [&] {
      const std::size_t ops = 8 + rng() % 16;  // before facts, as always drawn
      const std::size_t facts = 6 + rng() % 6;
      return testing::random_task(rng, facts, ops, round % 2 ? 4 : 1);
    };
    const GroundTask task = shared ? testing::random_task_with_twins(rng, 4) : plain_task();
    detail::RelaxedTask relaxed(task);
    if (shared) relaxed.use_effect_sets = true;
    detail::RelaxedExploration incremental(relaxed), full(relaxed);
    const auto bits = testing::bits_of(task, testing::initial(task));
    std::vector<Cost> cost = relaxed.cost;
    incremental.explore<detail::Combine::Max, true>(bits.data(), cost.data(), false);
    // Three successive reductions of random fired operators, like three LM-cut rounds.
    for (int step = 0; step < 3; ++step) {
      std::vector<std::uint32_t> ops;
      for (std::uint32_t op = 0; op < relaxed.num_ops; ++op)
        if (incremental.op_fired(op) && cost[op] > 0 && rng() % 3 == 0) ops.push_back(op);
      for (std::uint32_t op : ops) cost[op] -= 1 + static_cast<Cost>(rng() % cost[op]);
      incremental.reduce_max(ops, cost.data());
      full.explore<detail::Combine::Max, true>(bits.data(), cost.data(), false);
      ++reductions;
      for (std::uint32_t f = 0; f < relaxed.num_facts; ++f)
        ASSERT_EQ(incremental.fact_cost(f), full.fact_cost(f)) << "round " << round;
      for (std::uint32_t op = 0; op < relaxed.num_ops; ++op) {
        ASSERT_EQ(incremental.op_fired(op), full.op_fired(op));
        if (!full.op_fired(op)) continue;
        ASSERT_EQ(incremental.supporter(op), full.supporter(op)) << "round " << round;
        ASSERT_EQ(incremental.op_total(op), full.op_total(op)) << "round " << round;
      }
      // The supported-operator lists hold exactly the operators with that supporter.
      std::size_t listed = 0, fired = 0;
      for (std::uint32_t f = 0; f < relaxed.num_facts; ++f)
        for (std::uint32_t op = incremental.first_supported(f); op != detail::kNone;
             op = incremental.next_supported(op)) {
          ASSERT_EQ(incremental.supporter(op), f);
          ++listed;
        }
      for (std::uint32_t op = 0; op < relaxed.num_ops; ++op) fired += incremental.op_fired(op);
      ASSERT_EQ(listed, fired);
    }
  }
  EXPECT_EQ(reductions, 1800);
}

TEST(LmCut, IncrementalEqualsFullRecomputationOnRandomTasks) {
  std::mt19937 rng(2009);
  int compared = 0, nontrivial = 0;
  for (int round = 0; round < 200; ++round) {
    // Unit costs give many hmax ties (where supporter choice matters); costs 0-4 give
    // zero-cost operators (goal zones larger than one fact).
    const std::size_t ops = 8 + rng() % 16;  // before facts, as always drawn
    const std::size_t facts = 6 + rng() % 6;
    GroundTask task = testing::random_task(rng, facts, ops, round % 2 ? 4 : 1);
    detail::LmCutHeuristic incremental(task, true);
    detail::LmCutHeuristic full(task, false);
    auto hmax = make_heuristic(HeuristicKind::HMax, task);
    for (const auto& s : testing::reachable_states(task, 64)) {
      const auto bits = testing::bits_of(task, s);
      const Cost vi = incremental.evaluate(bits.data(), nullptr);
      const Cost vf = full.evaluate(bits.data(), nullptr);
      const Cost vmax = hmax->evaluate(bits.data());
      ASSERT_EQ(vi, vf) << "round " << round;
      ++compared;
      if (vi == kDeadEnd) {
        EXPECT_EQ(vmax, kDeadEnd);
        EXPECT_EQ(testing::optimal_cost(task, s), -1) << "round " << round;
        continue;
      }
      EXPECT_GE(vi, vmax) << "round " << round;
      if (vi > vmax) ++nontrivial;
      const Cost opt = testing::optimal_cost(task, s);
      if (opt >= 0) {
        EXPECT_LE(vi, opt) << "LM-cut inadmissible in round " << round;
      }
    }
  }
  EXPECT_GT(compared, 1000);
  EXPECT_GT(nontrivial, 50);  // many states need more than one cut
}

TEST(LmCut, TiedSupportersGiveTheSameCutsBothWays) {
  // Two ways to each of two goals, all unit cost, so every operator with two preconditions
  // has tied candidates for its supporter; the optimal cost is 4 (a->b, a->c, bc->x, bc->y).
  const GroundTask task = testing::TaskBuilder()
                              .op("ab", {"a"}, {"b"}, {})
                              .op("ac", {"a"}, {"c"}, {})
                              .op("bcx", {"b", "c"}, {"x"}, {})
                              .op("cby", {"c", "b"}, {"y"}, {})
                              .op("bx", {"b"}, {"x", "c"}, {}, 3)
                              .init({"a"})
                              .goal({"x", "y"})
                              .build();
  detail::LmCutHeuristic incremental(task, true);
  detail::LmCutHeuristic full(task, false);
  for (const auto& s : testing::reachable_states(task, 100)) {
    const auto bits = testing::bits_of(task, s);
    const Cost v = incremental.evaluate(bits.data(), nullptr);
    EXPECT_EQ(v, full.evaluate(bits.data(), nullptr));
    EXPECT_LE(v, testing::optimal_cost(task, s));
  }
  const auto bits = testing::bits_of(task, testing::initial(task));
  EXPECT_EQ(incremental.evaluate(bits.data(), nullptr), 4);
}

}  // namespace
}  // namespace lookahead::planner
