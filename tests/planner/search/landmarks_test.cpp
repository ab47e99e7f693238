// Landmark generation (RHW back-chaining with disjunctive landmarks and greedy-necessary
// orderings), the path-dependent landmark count, LAMA's first iteration and anytime search.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "../../../planner/src/search/landmark_count.hpp"
#include "../../../planner/src/search/landmark_graph.hpp"
#include "lookahead/planner/search.hpp"
#include "task_builder.hpp"

namespace lookahead::planner {
namespace {

using detail::LandmarkCount;
using detail::LandmarkGraph;
using testing::TaskBuilder;

// The landmark with exactly these facts, or -1.
std::int64_t find(const LandmarkGraph& g, const GroundTask& t, std::vector<std::string> names) {
  std::vector<FactId> facts;
  for (const auto& n : names)
    facts.push_back(static_cast<FactId>(
        std::find(t.fact_names.begin(), t.fact_names.end(), n) - t.fact_names.begin()));
  std::sort(facts.begin(), facts.end());
  for (std::size_t i = 0; i < g.size(); ++i)
    if (g.landmarks()[i].facts == facts) return static_cast<std::int64_t>(i);
  return -1;
}

bool ordered(const LandmarkGraph& g, std::int64_t before, std::int64_t after) {
  const auto& p = g.landmarks()[static_cast<std::size_t>(after)].parents;
  return std::find(p.begin(), p.end(), before) != p.end();
}

// a -> b -> c, plus a side fact d that only one of two achievers of c needs: not a landmark.
GroundTask chain_task() {
  return TaskBuilder()
      .op("ab", {"a"}, {"b"}, {"a"})
      .op("bc", {"b"}, {"c"}, {})
      .op("dc", {"b", "d"}, {"c"}, {})
      .op("get-d", {"a"}, {"d"}, {})
      .init({"a"})
      .goal({"c"})
      .build();
}

TEST(Landmarks, ChainGivesEveryStepWithGreedyNecessaryOrderings) {
  const GroundTask t = chain_task();
  const LandmarkGraph g(t);
  const auto a = find(g, t, {"a"}), b = find(g, t, {"b"}), c = find(g, t, {"c"});
  ASSERT_GE(a, 0);
  ASSERT_GE(b, 0);
  ASSERT_GE(c, 0);
  EXPECT_EQ(find(g, t, {"d"}), -1);
  EXPECT_EQ(g.size(), 3u);
  EXPECT_TRUE(g.landmarks()[static_cast<std::size_t>(c)].goal);
  EXPECT_TRUE(g.landmarks()[static_cast<std::size_t>(a)].initially_true);
  EXPECT_TRUE(ordered(g, b, c));
  EXPECT_TRUE(ordered(g, a, b));
  EXPECT_EQ(g.num_orderings(), 2u);
}

TEST(Landmarks, MutexGroupGivesADisjunctiveLandmark) {
  // The robot must be at x or at y to deliver; neither alone is a landmark, the disjunction
  // is, and "at-z" (where both moves start) is ordered before it.
  const GroundTask t = TaskBuilder()
                           .op("go-x", {"at-z"}, {"at-x"}, {"at-z"})
                           .op("go-y", {"at-z"}, {"at-y"}, {"at-z"})
                           .op("deliver-x", {"at-x"}, {"done"}, {})
                           .op("deliver-y", {"at-y"}, {"done"}, {})
                           .mutex({"at-x", "at-y", "at-z"})
                           .init({"at-z"})
                           .goal({"done"})
                           .build();
  const LandmarkGraph g(t);
  const auto done = find(g, t, {"done"}), xy = find(g, t, {"at-x", "at-y"});
  const auto z = find(g, t, {"at-z"});
  ASSERT_GE(xy, 0);
  ASSERT_GE(z, 0);
  EXPECT_TRUE(g.landmarks()[static_cast<std::size_t>(xy)].disjunctive());
  EXPECT_EQ(find(g, t, {"at-x"}), -1);
  EXPECT_EQ(find(g, t, {"at-y"}), -1);
  EXPECT_TRUE(ordered(g, xy, done));
  EXPECT_TRUE(ordered(g, z, xy));
  // Without the mutex group there is no disjunctive landmark.
  GroundTask plain = t;
  plain.mutex_groups.clear();
  EXPECT_EQ(find(LandmarkGraph(plain), plain, {"at-x", "at-y"}), -1);
}

// The robot goes from a through m to one of five rooms, each with a door to c. c's achievers
// share no precondition and their five rooms are too many for a disjunctive landmark, so
// back-chaining alone stops at c; at-m lies on every path to at-c in the group's domain
// transition graph. With `bypass` a door from a into room 1 goes round m.
GroundTask rooms_task(bool bypass) {
  TaskBuilder b;
  std::vector<std::string> group{"at-a", "at-m", "at-c"};
  b.op("a-m", {"at-a"}, {"at-m"}, {"at-a"});
  for (int i = 1; i <= 5; ++i) {
    const std::string room = "at-x" + std::to_string(i);
    b.op("m-x" + std::to_string(i), {"at-m"}, {room}, {"at-m"});
    b.op("x" + std::to_string(i) + "-c", {room}, {"at-c"}, {room});
    group.push_back(room);
  }
  if (bypass) b.op("a-x1", {"at-a"}, {"at-x1"}, {"at-a"});
  return b.mutex(group).init({"at-a"}).goal({"at-c"}).build();
}

TEST(Landmarks, AValueOnEveryTransitionPathIsALandmarkOrderedNaturally) {
  const GroundTask t = rooms_task(false);
  const LandmarkGraph g(t);
  const auto m = find(g, t, {"at-m"}), c = find(g, t, {"at-c"});
  ASSERT_GE(m, 0);
  ASSERT_GE(c, 0);
  EXPECT_EQ(g.size(), 3u);  // at-c, at-m and at-a (true initially, before at-m's achiever)
  const auto& natural = g.landmarks()[static_cast<std::size_t>(c)].natural_parents;
  EXPECT_EQ(natural, std::vector<std::uint32_t>{static_cast<std::uint32_t>(m)});
  EXPECT_FALSE(ordered(g, m, c));  // not greedy-necessary: a room comes between
  EXPECT_EQ(g.num_natural_orderings(), 1u);

  const GroundTask round = rooms_task(true);
  const LandmarkGraph h(round);
  EXPECT_EQ(find(h, round, {"at-m"}), -1);
  EXPECT_EQ(h.num_natural_orderings(), 0u);
}

TEST(Landmarks, ANaturalParentNotAcceptedKeepsItsChildFromBeingAccepted) {
  const GroundTask t = rooms_task(false);
  const LandmarkGraph g(t);
  const LandmarkCount count(t, g);
  const auto c = static_cast<std::uint32_t>(find(g, t, {"at-c"}));
  std::vector<std::uint64_t> acc(count.words()), next(count.words());
  const FactState init = FactState::initial(t);
  count.initial_accepted(init, acc.data());
  EXPECT_EQ(count.value(acc.data(), init), 2);  // at-m, at-c
  // A state with at-c whose parent never had at-m (as a shortcut the task lacks would give).
  FactState at_c = init;
  at_c.clear(t.initial_state[0]);
  at_c.set(static_cast<FactId>(std::find(t.fact_names.begin(), t.fact_names.end(), "at-c") -
                               t.fact_names.begin()));
  count.child_accepted(acc.data(), at_c, next.data());
  EXPECT_FALSE((next[c >> 6] >> (c & 63)) & 1u);
}

TEST(Landmarks, CountAlongAPathAcceptsAndRequiresAgain) {
  // Goal {a, c}; reaching b deletes a, so a becomes required again until "restore".
  const GroundTask t = TaskBuilder()
                           .op("ab", {"a"}, {"b"}, {"a"})
                           .op("bc", {"b"}, {"c"}, {})
                           .op("restore", {"c"}, {"a"}, {})
                           .init({"a"})
                           .goal({"a", "c"})
                           .build();
  const LandmarkGraph g(t);
  ASSERT_EQ(g.size(), 3u);  // a, b, c
  const LandmarkCount count(t, g);
  FactState s = FactState::initial(t);
  std::vector<std::uint64_t> acc(count.words()), next(count.words());
  count.initial_accepted(s, acc.data());
  EXPECT_EQ(count.value(acc.data(), s), 2);  // b and c not accepted
  const std::vector<std::pair<OperatorId, Cost>> path = {{0, 2}, {1, 1}, {2, 0}};
  for (const auto& [op, expected] : path) {
    FactState succ = s;
    for (FactId f : t.operators[op].delete_effects) succ.clear(f);
    for (FactId f : t.operators[op].add_effects) succ.set(f);
    count.child_accepted(acc.data(), succ, next.data());
    EXPECT_EQ(count.value(next.data(), succ), expected) << t.operators[op].name;
    s = succ;
    acc = next;
  }
  // Preferred operators in the initial state: "ab" achieves b, whose parent a is accepted.
  std::vector<std::uint64_t> init(count.words());
  count.initial_accepted(FactState::initial(t), init.data());
  std::vector<OperatorId> preferred;
  count.preferred(init.data(), FactState::initial(t), {0}, preferred);
  EXPECT_EQ(preferred, std::vector<OperatorId>{0});
}

TEST(Landmarks, CountWeightedByCostAddsTheCheapestAchieversPlusTheOffset) {
  // b has achievers of cost 3 and 5; c one of cost 0. With offset 1: 4 + 1.
  const GroundTask t = TaskBuilder()
                           .op("ab", {"a"}, {"b"}, {}, 3)
                           .op("ab-dear", {"a"}, {"b"}, {}, 5)
                           .op("bc", {"b"}, {"c"}, {}, 0)
                           .init({"a"})
                           .goal({"c"})
                           .build();
  const LandmarkGraph g(t);
  ASSERT_EQ(g.size(), 3u);  // a, b, c
  const FactState s = FactState::initial(t);
  const LandmarkCount count(t, g), sum(t, g, {true, 1});
  std::vector<std::uint64_t> acc(count.words());
  count.initial_accepted(s, acc.data());
  EXPECT_EQ(count.value(acc.data(), s), 2);
  EXPECT_EQ(sum.value(acc.data(), s), 4 + 1);
}

// "press" adds done only when lit: in the STRIPS view lit is a precondition of the effect,
// so lit is a landmark ordered before done, whose achiever is the task's "press".
TEST(Landmarks, AConditionalEffectsConditionIsALandmarkBeforeItsAdd) {
  GroundTask t = TaskBuilder()
                     .op("light", {"dark"}, {"lit"}, {"dark"})
                     .op("press", {}, {}, {})
                     .init({"dark"})
                     .goal({"done"})
                     .build();
  const FactId lit = 1, done = 2;
  ASSERT_EQ(t.fact_names[lit], "lit");
  ASSERT_EQ(t.fact_names[done], "done");
  GroundConditionalEffect effect;
  effect.conditions = {lit};
  effect.add_effects = {done};
  t.operators[1].conditional_effects.push_back(effect);
  ASSERT_TRUE(t.has_conditional_effects());
  const LandmarkGraph g(t);
  const auto l = find(g, t, {"lit"}), d = find(g, t, {"done"});
  ASSERT_GE(l, 0);
  ASSERT_GE(d, 0);
  EXPECT_TRUE(ordered(g, l, d));
  EXPECT_EQ(g.landmarks()[static_cast<std::size_t>(d)].achievers, std::vector<OperatorId>{1});
  EXPECT_EQ(g.landmarks()[static_cast<std::size_t>(l)].achievers, std::vector<OperatorId>{0});
  for (const char* alias : {"lama-first", "lama"}) {
    const SearchResult r = search(t, *named_configuration(alias));
    ASSERT_EQ(r.status, SearchStatus::Solved) << alias;
    EXPECT_EQ(r.plan, (std::vector<OperatorId>{0, 1})) << alias;
  }
}

// An axiom derives the goal: the derived landmark has no operator achiever but is no dead end.
TEST(Landmarks, ADerivedLandmarkWithoutOperatorAchieversIsNoDeadEnd) {
  const GroundTask t = TaskBuilder()
                           .op("make-a", {"s"}, {"a"}, {})
                           .axiom("d", {"a"})
                           .init({"s"})
                           .goal({"d"})
                           .build();
  const LandmarkGraph g(t);
  const auto d = find(g, t, {"d"}), a = find(g, t, {"a"});
  ASSERT_GE(d, 0);
  ASSERT_GE(a, 0);
  EXPECT_TRUE(g.landmarks()[static_cast<std::size_t>(d)].derived);
  EXPECT_TRUE(g.landmarks()[static_cast<std::size_t>(d)].achievers.empty());
  EXPECT_TRUE(ordered(g, a, d));
  const LandmarkCount count(t, g);
  const FactState s = FactState::initial(t);
  std::vector<std::uint64_t> acc(count.words());
  count.initial_accepted(s, acc.data());
  EXPECT_EQ(count.value(acc.data(), s), 2);  // a and d
  const SearchResult r = search(t, *named_configuration("lama-first"));
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_EQ(r.plan, std::vector<OperatorId>{0});
}

// Three blocks on the table, goal a on b on c. Stacking b on c clears b, undoing "a on b":
// "b on c" is reasonably ordered before "a on b", not the other way, and a tower built from
// the top (a on b first) does not count "a on b" as accepted until "b on c" is.
GroundTask three_blocks() {
  TaskBuilder b;
  const std::vector<std::string> blocks = {"a", "b", "c"};
  for (const auto& x : blocks) {
    b.op("pick-up " + x, {"clear " + x, "table " + x, "hand-empty"}, {"holding " + x},
         {"clear " + x, "table " + x, "hand-empty"});
    b.op("put-down " + x, {"holding " + x}, {"clear " + x, "table " + x, "hand-empty"},
         {"holding " + x});
    std::vector<std::string> where = {"table " + x, "holding " + x},
                             above = {"clear " + x, "holding " + x};
    for (const auto& y : blocks) {
      if (x == y) continue;
      const std::string on = "on " + x + " " + y;
      b.op("stack " + x + " " + y, {"holding " + x, "clear " + y}, {on, "clear " + x, "hand-empty"},
           {"holding " + x, "clear " + y});
      b.op("unstack " + x + " " + y, {on, "clear " + x, "hand-empty"},
           {"holding " + x, "clear " + y}, {on, "clear " + x, "hand-empty"});
      where.push_back(on);
      above.push_back("on " + y + " " + x);
    }
    b.invariant(where).invariant(above);
  }
  b.invariant({"hand-empty", "holding a", "holding b", "holding c"});
  return b.init({"table a", "table b", "table c", "clear a", "clear b", "clear c", "hand-empty"})
      .goal({"on a b", "on b c"})
      .build();
}

bool reasonably_ordered(const LandmarkGraph& g, std::int64_t before, std::int64_t after) {
  const auto& p = g.landmarks()[static_cast<std::size_t>(after)].reasonable_parents;
  return std::find(p.begin(), p.end(), before) != p.end();
}

TEST(Landmarks, AGoalUndoneByAchievingAnotherIsReasonablyOrderedAfterIt) {
  const GroundTask t = three_blocks();
  const LandmarkGraph g(t);
  const auto ab = find(g, t, {"on a b"}), bc = find(g, t, {"on b c"});
  ASSERT_GE(ab, 0);
  ASSERT_GE(bc, 0);
  EXPECT_TRUE(reasonably_ordered(g, bc, ab));
  EXPECT_FALSE(reasonably_ordered(g, ab, bc));
  EXPECT_GE(g.num_reasonable_orderings(), 1u);
  // Every reasonable ordering joins two simple landmarks and none closes a cycle with itself.
  for (const auto& lm : g.landmarks()) {
    for (std::uint32_t q : lm.reasonable_parents) {
      EXPECT_FALSE(g.landmarks()[q].disjunctive());
      EXPECT_FALSE(lm.disjunctive());
    }
  }

  // Building from the top: "a on b" holds but is not accepted while "b on c" is not.
  const LandmarkCount count(t, g);
  auto op = [&](const std::string& name) {
    return static_cast<OperatorId>(
        std::find_if(t.operators.begin(), t.operators.end(),
                     [&](const GroundOperator& o) { return o.name == name; }) -
        t.operators.begin());
  };
  FactState s = FactState::initial(t);
  std::vector<std::uint64_t> acc(count.words()), next(count.words());
  count.initial_accepted(s, acc.data());
  for (const std::string name : {"pick-up a", "stack a b"}) {
    const GroundOperator& o = t.operators[op(name)];
    FactState succ = s;
    for (FactId f : o.delete_effects) succ.clear(f);
    for (FactId f : o.add_effects) succ.set(f);
    count.child_accepted(acc.data(), succ, next.data());
    s = succ;
    acc = next;
  }
  const auto accepted = [&](std::int64_t lm) {
    return (acc[std::size_t(lm) >> 6] >> (lm & 63)) & 1u;
  };
  EXPECT_TRUE(s.test(g.landmarks()[std::size_t(ab)].facts[0]));  // "on a b" holds
  EXPECT_FALSE(accepted(ab));
  EXPECT_FALSE(accepted(bc));
  // Built without them, the graph has none.
  const LandmarkGraph plain(t, false);
  EXPECT_EQ(plain.num_reasonable_orderings(), 0u);
  // LAMA's first iteration solves it with and without them, and the plans are valid.
  for (bool reasonable : {false, true}) {
    SearchOptions o = *named_configuration("lama-first");
    o.reasonable_orderings = reasonable;
    const SearchResult r = search(t, o);
    ASSERT_EQ(r.status, SearchStatus::Solved) << reasonable;
    EXPECT_EQ(testing::plan_cost(t, r.plan), r.cost);
  }
}

TEST(Landmarks, HmWithMOneFindsEveryFactLandmarkOfTheRelaxation) {
  // The goal has two achievers with nothing in common, but both routes go through x: h^1
  // finds x (ordered after s, the one precondition of its one achiever); RHW's back-chaining,
  // which only looks at preconditions the achievers share, does not. y is on one route only.
  const GroundTask t = TaskBuilder()
                           .op("make-x", {"s"}, {"x"}, {})
                           .op("p-from-x", {"x"}, {"p"}, {})
                           .op("q-from-x", {"x", "y"}, {"q"}, {})
                           .op("make-y", {"s"}, {"y"}, {})
                           .op("g-from-p", {"p"}, {"g"}, {})
                           .op("g-from-q", {"q"}, {"g"}, {})
                           .init({"s"})
                           .goal({"g"})
                           .build();
  const LandmarkGraph rhw(t, false, LandmarkGenerator::Rhw);
  EXPECT_EQ(find(rhw, t, {"x"}), -1);
  const LandmarkGraph h1(t, false, LandmarkGenerator::Hm1);
  const auto s = find(h1, t, {"s"}), x = find(h1, t, {"x"}), g = find(h1, t, {"g"});
  ASSERT_GE(s, 0);
  ASSERT_GE(x, 0);
  ASSERT_GE(g, 0);
  EXPECT_EQ(h1.size(), 3u);  // not p, q or y
  EXPECT_TRUE(h1.landmarks()[static_cast<std::size_t>(g)].goal);
  EXPECT_TRUE(h1.landmarks()[static_cast<std::size_t>(s)].initially_true);
  EXPECT_TRUE(ordered(h1, s, x));
  EXPECT_EQ(h1.num_orderings(), 1u);  // g's achievers share no precondition
  EXPECT_EQ(h1.landmarks()[static_cast<std::size_t>(g)].first_achievers.size(), 2u);
  // On the chain of the first test both generators agree.
  const GroundTask chain = chain_task();
  const LandmarkGraph chain_h1(chain, false, LandmarkGenerator::Hm1);
  EXPECT_EQ(chain_h1.size(), 3u);
  EXPECT_EQ(chain_h1.num_orderings(), 2u);
  EXPECT_EQ(find(chain_h1, chain, {"d"}), -1);
  // lama-first with them solves the task.
  SearchOptions o = *named_configuration("lama-first");
  o.landmarks = LandmarkGenerator::Hm1;
  const SearchResult r = search(t, o);
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_EQ(r.cost, 3);
  EXPECT_EQ(r.statistics.landmarks, 3u);
}

TEST(Landmarks, LamaFirstSolvesAndDetectsUnsolvable) {
  const GroundTask t = TaskBuilder()
                           .op("go-x", {"at-z"}, {"at-x"}, {"at-z"})
                           .op("go-y", {"at-z"}, {"at-y"}, {"at-z"})
                           .op("deliver-x", {"at-x"}, {"done"}, {}, 0)
                           .op("deliver-y", {"at-y"}, {"done"}, {})
                           .mutex({"at-x", "at-y", "at-z"})
                           .init({"at-z"})
                           .goal({"done"})
                           .build();
  const SearchOptions o = *named_configuration("lama-first");
  const SearchResult r = search(t, o);
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_EQ(testing::plan_cost(t, r.plan), r.cost);
  GroundTask dead = t;
  dead.goal.push_back(dead.goal[0] == 0 ? 1 : 0);  // at-z and done together: never
  std::sort(dead.goal.begin(), dead.goal.end());
  EXPECT_NE(search(dead, o).status, SearchStatus::Solved);
  EXPECT_FALSE(named_configuration("lama-last"));
}

TEST(Landmarks, LamaFirstWithTypeBasedExplorationSolvesAndRepeats) {
  // A row of cells to visit, with a detour: the type-based list makes lama-first expand in
  // another order, seeded, so equal seeds give equal runs.
  TaskBuilder b;
  for (int i = 0; i < 6; ++i) {
    const std::string at = "at-" + std::to_string(i), next = "at-" + std::to_string(i + 1);
    b.op("right-" + std::to_string(i), {at}, {next, "seen-" + std::to_string(i + 1)}, {at});
    b.op("left-" + std::to_string(i), {next}, {at}, {next});
  }
  b.op("detour", {"at-0"}, {"at-6"}, {"at-0"}, 5);
  const GroundTask t = b.init({"at-0"}).goal({"seen-3", "seen-6"}).build();
  SearchOptions o = *named_configuration("lama-first");
  o.type_exploration = true;
  const SearchResult first = search(t, o), again = search(t, o);
  ASSERT_EQ(first.status, SearchStatus::Solved);
  EXPECT_EQ(testing::plan_cost(t, first.plan), first.cost);
  EXPECT_EQ(first.plan, again.plan);
  EXPECT_EQ(first.statistics.expanded, again.statistics.expanded);
  EXPECT_EQ(first.statistics.generated, again.statistics.generated);
}

TEST(Anytime, PlansStrictlyImproveAndAreValid) {
  // The expensive direct action comes first in operator order, so the greedy first plan takes
  // it; weighted A* then finds the three-step route, and A* with weight 1 proves it optimal.
  const GroundTask t = TaskBuilder()
                           .op("direct", {"s"}, {"g"}, {"s"}, 10)
                           .op("s-m1", {"s"}, {"m1"}, {"s"}, 1)
                           .op("m1-m2", {"m1"}, {"m2"}, {"m1"}, 1)
                           .op("m2-g", {"m2"}, {"g"}, {"m2"}, 1)
                           .init({"s"})
                           .goal({"g"})
                           .build();
  SearchOptions o = *named_configuration("lama");
  o.algorithm = SearchAlgorithm::LazyGreedy;  // a greedy first plan, then improvement
  o.preferred_operators = false;
  o.type_exploration = false;
  std::vector<Cost> seen;
  SearchObserver observer;
  observer.on_plan_found = [&](const std::vector<OperatorId>& plan, Cost cost) {
    EXPECT_EQ(testing::plan_cost(t, plan), cost);
    seen.push_back(cost);
  };
  o.observer = &observer;
  const SearchResult r = search(t, o);
  ASSERT_EQ(r.status, SearchStatus::Solved);
  ASSERT_GE(r.plans.size(), 2u);
  for (std::size_t i = 0; i < r.plans.size(); ++i) {
    EXPECT_EQ(testing::plan_cost(t, r.plans[i].plan), r.plans[i].cost) << i;
    if (i > 0) {
      EXPECT_LT(r.plans[i].cost, r.plans[i - 1].cost) << i;
    }
  }
  EXPECT_EQ(r.plans.front().cost, 10);
  EXPECT_EQ(r.cost, 3);
  EXPECT_EQ(r.plan, r.plans.back().plan);
  EXPECT_EQ(seen.size(), r.plans.size());
}

// Random tasks with and without action costs, checked against Dijkstra's optimum: lama
// (lama-first, then lazy weighted A* with reopening, restarted under the best cost) must end
// on an optimal plan, the weight-1 restart proving it by exhausting its bounded space; and
// lama-wastar under a bound finds a plan exactly when one is cheaper than the bound.
TEST(Anytime, LamaEndsOnAnOptimalPlanOnRandomTasks) {
  std::mt19937 rng(20261222);
  int solvable = 0, improved = 0;
  for (int round = 0; round < 120; ++round) {
    const GroundTask t =
        testing::random_task(rng, 8 + rng() % 5, 12 + rng() % 20, round % 2 ? 4 : 1);
    const Cost optimum = testing::optimal_cost(t, testing::initial(t));
    SearchOptions o = *named_configuration("lama");
    o.time_limit = std::chrono::seconds(20);
    const SearchResult r = search(t, o);
    if (optimum < 0) {
      EXPECT_EQ(r.status, SearchStatus::Unsolvable) << "round " << round;
      continue;
    }
    ++solvable;
    ASSERT_EQ(r.status, SearchStatus::Solved) << "round " << round;
    for (std::size_t i = 0; i < r.plans.size(); ++i) {
      EXPECT_EQ(testing::plan_cost(t, r.plans[i].plan), r.plans[i].cost) << round;
      if (i > 0) {
        EXPECT_LT(r.plans[i].cost, r.plans[i - 1].cost) << round;
      }
    }
    EXPECT_EQ(r.cost, optimum) << "round " << round;
    improved += r.plans.size() > 1;
    SearchOptions w = o;
    w.anytime = false;
    w.algorithm = SearchAlgorithm::LamaWeightedAStar;
    w.weight = 1.0 + round % 3;
    w.cost_bound = optimum;
    if (optimum > 0) {
      EXPECT_EQ(search(t, w).status, SearchStatus::Unsolvable) << "round " << round;
    }
    w.cost_bound = optimum + 1;
    const SearchResult bounded = search(t, w);
    ASSERT_EQ(bounded.status, SearchStatus::Solved) << "round " << round;
    EXPECT_EQ(testing::plan_cost(t, bounded.plan), optimum) << "round " << round;
  }
  EXPECT_GE(solvable, 40);
  EXPECT_GE(improved, 5);  // the first plan was not optimal, and restarts improved it
}

}  // namespace
}  // namespace lookahead::planner
