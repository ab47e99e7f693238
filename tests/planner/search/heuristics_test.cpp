#include "lookahead/planner/search/heuristic.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "task_builder.hpp"

namespace lookahead::planner {
namespace {

using testing::TaskBuilder;

// a -> b (1), a -> c (2), b,c -> g (3), a -> g (10). Optimal cost 6.
GroundTask diamond() {
  return TaskBuilder()
      .op("ab", {"a"}, {"b"}, {}, 1)
      .op("ac", {"a"}, {"c"}, {}, 2)
      .op("bcg", {"b", "c"}, {"g"}, {}, 3)
      .op("ag", {"a"}, {"g"}, {}, 10)
      .init({"a"})
      .goal({"g"})
      .build();
}

Cost h_of(HeuristicKind kind, const GroundTask& task, const testing::ExplicitState& s,
          std::vector<OperatorId>* preferred = nullptr) {
  auto h = make_heuristic(kind, task);
  const auto bits = testing::bits_of(task, s);
  return h->evaluate(bits.data(), preferred);
}

TEST(Heuristics, ExactValuesOnDiamond) {
  const GroundTask task = diamond();
  const auto init = testing::initial(task);
  EXPECT_EQ(h_of(HeuristicKind::Blind, task, init), 1);
  EXPECT_EQ(h_of(HeuristicKind::GoalCount, task, init), 1);
  EXPECT_EQ(h_of(HeuristicKind::HMax, task, init), 5);
  EXPECT_EQ(h_of(HeuristicKind::HAdd, task, init), 6);
  std::vector<OperatorId> preferred;
  EXPECT_EQ(h_of(HeuristicKind::FF, task, init, &preferred), 6);
  std::sort(preferred.begin(), preferred.end());
  EXPECT_EQ(preferred, (std::vector<OperatorId>{0, 1}));  // ab and ac; bcg is not applicable
  EXPECT_EQ(h_of(HeuristicKind::LmCut, task, init), 6);   // three cuts: 3 + 2 + 1

  auto goal_state = init;
  goal_state[task.goal[0]] = true;
  for (auto kind : {HeuristicKind::Blind, HeuristicKind::GoalCount, HeuristicKind::HMax,
                    HeuristicKind::HAdd, HeuristicKind::FF, HeuristicKind::LmCut})
    EXPECT_EQ(h_of(kind, task, goal_state), 0) << to_string(kind);
}

TEST(Heuristics, HAddCountsSharedSubgoalsTwiceFFOnce) {
  // Two goals both need `k`, which costs 5 to get; each goal then costs 1 more.
  const GroundTask task = TaskBuilder()
                              .op("get-k", {"s"}, {"k"}, {}, 5)
                              .op("g1", {"k"}, {"x"}, {}, 1)
                              .op("g2", {"k"}, {"y"}, {}, 1)
                              .init({"s"})
                              .goal({"x", "y"})
                              .build();
  const auto init = testing::initial(task);
  EXPECT_EQ(h_of(HeuristicKind::HMax, task, init), 6);
  EXPECT_EQ(h_of(HeuristicKind::HAdd, task, init), 12);
  EXPECT_EQ(h_of(HeuristicKind::FF, task, init), 7);
  EXPECT_EQ(h_of(HeuristicKind::LmCut, task, init), 7);
  EXPECT_EQ(h_of(HeuristicKind::GoalCount, task, init), 2);
}

TEST(Heuristics, UnreachableGoalIsADeadEndForRelaxations) {
  const GroundTask task =
      TaskBuilder().op("ab", {"a"}, {"b"}, {}).init({"a"}).goal({"b", "never"}).build();
  const auto init = testing::initial(task);
  for (auto kind :
       {HeuristicKind::HMax, HeuristicKind::HAdd, HeuristicKind::FF, HeuristicKind::LmCut})
    EXPECT_EQ(h_of(kind, task, init), kDeadEnd) << to_string(kind);
  EXPECT_EQ(h_of(HeuristicKind::Blind, task, init), 1);
  EXPECT_EQ(h_of(HeuristicKind::GoalCount, task, init), 2);
}

TEST(Heuristics, NegativePreconditionsAreIgnoredByRelaxations) {
  // move needs "not locked"; the relaxation ignores it, so hmax = 1 < optimal 2.
  const GroundTask task = TaskBuilder()
                              .op("unlock", {"at-a"}, {}, {"locked"})
                              .op("move", {"at-a"}, {"at-b"}, {"at-a"}, 1, {"locked"})
                              .init({"at-a", "locked"})
                              .goal({"at-b"})
                              .build();
  const auto init = testing::initial(task);
  EXPECT_EQ(h_of(HeuristicKind::HMax, task, init), 1);
  EXPECT_EQ(h_of(HeuristicKind::LmCut, task, init), 1);
  std::vector<OperatorId> preferred;
  EXPECT_EQ(h_of(HeuristicKind::FF, task, init, &preferred), 1);
  // The relaxed plan is {move}, which is not applicable (locked): no helpful action.
  EXPECT_TRUE(preferred.empty());
}

TEST(Heuristics, ZeroCostOperatorsAndCostsRespected) {
  const GroundTask task = TaskBuilder()
                              .op("free", {"a"}, {"b"}, {}, 0)
                              .op("paid", {"b"}, {"c"}, {}, 7)
                              .init({"a"})
                              .goal({"c"})
                              .build();
  const auto init = testing::initial(task);
  EXPECT_EQ(h_of(HeuristicKind::Blind, task, init), 0);  // cheapest operator costs 0
  EXPECT_EQ(h_of(HeuristicKind::HMax, task, init), 7);
  EXPECT_EQ(h_of(HeuristicKind::HAdd, task, init), 7);
  EXPECT_EQ(h_of(HeuristicKind::FF, task, init), 7);
  EXPECT_EQ(h_of(HeuristicKind::LmCut, task, init), 7);
}

TEST(Heuristics, OrderingPropertiesOnRandomTasks) {
  std::mt19937 rng(99);
  int solvable = 0;
  for (int round = 0; round < 150; ++round) {
    const std::size_t ops = 3 + rng() % 14;  // before facts, as always drawn
    const std::size_t facts = 4 + rng() % 6;
    GroundTask task = testing::random_task(rng, facts, ops, round % 2 ? 4 : 1);
    auto hmax = make_heuristic(HeuristicKind::HMax, task);
    auto hadd = make_heuristic(HeuristicKind::HAdd, task);
    auto ff = make_heuristic(HeuristicKind::FF, task);
    auto lmcut = make_heuristic(HeuristicKind::LmCut, task);
    const auto s = testing::initial(task);
    const auto bits = testing::bits_of(task, s);
    const Cost opt = testing::optimal_cost(task, s);
    const Cost vmax = hmax->evaluate(bits.data());
    const Cost vadd = hadd->evaluate(bits.data());
    const Cost vff = ff->evaluate(bits.data());
    const Cost vlm = lmcut->evaluate(bits.data());
    // All relaxations agree on dead ends.
    ASSERT_EQ(vmax == kDeadEnd, vadd == kDeadEnd);
    ASSERT_EQ(vmax == kDeadEnd, vff == kDeadEnd);
    ASSERT_EQ(vmax == kDeadEnd, vlm == kDeadEnd);
    if (vmax == kDeadEnd) {
      EXPECT_EQ(opt, -1) << "relaxation says dead end but the task is solvable";
      continue;
    }
    EXPECT_LE(vmax, vadd);
    EXPECT_LE(vmax, vff);
    EXPECT_LE(vff, vadd);
    EXPECT_GE(vlm, vmax) << "round " << round;
    if (opt >= 0) {
      ++solvable;
      EXPECT_LE(vlm, opt) << "LM-cut inadmissible in round " << round;
      EXPECT_LE(vmax, opt);
    }
  }
  EXPECT_GT(solvable, 20);
}

}  // namespace
}  // namespace lookahead::planner
