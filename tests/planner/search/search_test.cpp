#include "lookahead/planner/search.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string_view>

#include <chrono>
#include <random>
#include <utility>

#include "task_builder.hpp"

namespace lookahead::planner {
namespace {

using testing::TaskBuilder;

struct Config {
  SearchAlgorithm algorithm;
  HeuristicKind heuristic;
  bool preferred;
  bool types = false;  // lazy greedy only: type-based exploration
};

std::vector<Config> all_configs() {
  std::vector<Config> out{{SearchAlgorithm::BreadthFirst, HeuristicKind::Blind, false}};
  for (auto a :
       {SearchAlgorithm::AStar, SearchAlgorithm::WeightedAStar, SearchAlgorithm::EagerGreedy,
        SearchAlgorithm::LazyGreedy, SearchAlgorithm::EnforcedHillClimbing})
    for (auto h : {HeuristicKind::Blind, HeuristicKind::GoalCount, HeuristicKind::HMax,
                   HeuristicKind::HAdd, HeuristicKind::FF, HeuristicKind::LmCut})
      for (bool p : {false, true}) out.push_back({a, h, p});
  for (auto h : {HeuristicKind::GoalCount, HeuristicKind::HAdd, HeuristicKind::FF})
    for (bool p : {false, true}) out.push_back({SearchAlgorithm::LazyGreedy, h, p, true});
  return out;
}

std::string describe(const Config& c) {
  return to_string(c.algorithm) + "/" + to_string(c.heuristic) + (c.preferred ? "/pref" : "") +
         (c.types ? "/types" : "");
}

SearchResult run(const GroundTask& task, const Config& c) {
  SearchOptions o;
  o.algorithm = c.algorithm;
  o.heuristic = c.heuristic;
  o.preferred_operators = c.preferred;
  o.type_exploration = c.types;
  return search(task, o);
}

// Two-door corridor with a key: needs negative preconditions, deletes and costs.
GroundTask corridor() {
  return TaskBuilder()
      .op("take-key", {"at-0", "key-at-0"}, {"has-key"}, {"key-at-0"}, 1)
      .op("unlock", {"at-1", "has-key"}, {}, {"locked"}, 2)
      .op("move-0-1", {"at-0"}, {"at-1"}, {"at-0"}, 1)
      .op("move-1-0", {"at-1"}, {"at-0"}, {"at-1"}, 1)
      .op("move-1-2", {"at-1"}, {"at-2"}, {"at-1"}, 1, {"locked"})
      .op("move-2-1", {"at-2"}, {"at-1"}, {"at-2"}, 1)
      .op("teleport-0-2", {"at-0"}, {"at-2"}, {"at-0"}, 20)
      .init({"at-0", "key-at-0", "locked"})
      .goal({"at-2"}, {"has-key"})
      .op("drop-key", {"has-key"}, {}, {"has-key"}, 1)
      .build();
}

TEST(Search, EveryConfigurationSolvesTheCorridorWithAValidPlan) {
  const GroundTask task = corridor();
  const Cost optimal = testing::optimal_cost(task, testing::initial(task));
  ASSERT_EQ(optimal, 6);  // take-key, move, unlock, move, drop-key... = 1+1+2+1+1
  for (const auto& c : all_configs()) {
    const SearchResult r = run(task, c);
    if (c.algorithm == SearchAlgorithm::EnforcedHillClimbing && r.status == SearchStatus::Exhausted)
      continue;  // incomplete; allowed to get stuck (checked separately)
    ASSERT_EQ(r.status, SearchStatus::Solved) << describe(c);
    const Cost cost = testing::plan_cost(task, r.plan);
    EXPECT_GE(cost, 0) << describe(c) << ": invalid plan";
    EXPECT_EQ(cost, r.cost) << describe(c);
    EXPECT_GE(r.statistics.expanded, 1u) << describe(c);
    if (c.algorithm == SearchAlgorithm::AStar &&
        (c.heuristic == HeuristicKind::Blind || c.heuristic == HeuristicKind::HMax ||
         c.heuristic == HeuristicKind::LmCut)) {
      EXPECT_EQ(r.cost, optimal) << describe(c);
    }
  }
}

TEST(Search, AStarIsOptimalOnRandomTasks) {
  std::mt19937 rng(1234);
  int solved = 0, unsolvable = 0;
  for (int round = 0; round < 120; ++round) {
    const std::size_t ops = 8 + rng() % 20;  // before facts, as always drawn
    const std::size_t facts = 6 + rng() % 6;
    const GroundTask task =
        testing::random_task(rng, facts, ops, round % 2 ? 5 : 1);
    const Cost optimal = testing::optimal_cost(task, testing::initial(task));
    for (auto h : {HeuristicKind::Blind, HeuristicKind::HMax, HeuristicKind::LmCut}) {
      const SearchResult r = run(task, {SearchAlgorithm::AStar, h, false});
      if (optimal < 0) {
        ASSERT_EQ(r.status, SearchStatus::Unsolvable) << "round " << round << " " << to_string(h);
        continue;
      }
      ASSERT_EQ(r.status, SearchStatus::Solved) << "round " << round << " " << to_string(h);
      EXPECT_EQ(testing::plan_cost(task, r.plan), optimal)
          << "round " << round << " " << to_string(h);
    }
    // Complete searches agree on solvability; breadth-first finds a shortest plan.
    for (const auto& c : all_configs()) {
      if (c.algorithm == SearchAlgorithm::EnforcedHillClimbing ||
          c.algorithm == SearchAlgorithm::AStar)
        continue;
      const SearchResult r = run(task, c);
      if (optimal < 0) {
        EXPECT_EQ(r.status, SearchStatus::Unsolvable) << describe(c) << " round " << round;
      } else {
        ASSERT_EQ(r.status, SearchStatus::Solved) << describe(c) << " round " << round;
        EXPECT_GE(testing::plan_cost(task, r.plan), optimal) << describe(c);
        EXPECT_EQ(testing::plan_cost(task, r.plan), r.cost) << describe(c);
      }
    }
    optimal < 0 ? ++unsolvable : ++solved;
  }
  EXPECT_GT(solved, 20);
  EXPECT_GT(unsolvable, 5);
}

TEST(Search, TypeBasedExplorationRepeatsWithTheSameSeed) {
  std::mt19937 rng(99);
  int differing = 0;
  for (int round = 0; round < 40; ++round) {
    const GroundTask task = testing::random_task(rng, 10, 30, 3);
    SearchOptions o;
    o.type_exploration = true;
    o.random_seed = 7;
    const SearchResult a = search(task, o);
    const SearchResult b = search(task, o);
    ASSERT_EQ(a.status, b.status) << "round " << round;
    EXPECT_EQ(a.plan, b.plan) << "round " << round;
    EXPECT_EQ(a.statistics.expanded, b.statistics.expanded) << "round " << round;
    o.random_seed = 8;
    const SearchResult c = search(task, o);
    ASSERT_EQ(a.status, c.status) << "round " << round;  // the seed never changes solvability
    if (c.statistics.expanded != a.statistics.expanded) ++differing;
  }
  EXPECT_GT(differing, 0);  // the seed does steer the exploration
}

TEST(Search, BreadthFirstFindsShortestPlan) {
  // Cheap long way (4 unit steps) versus an expensive shortcut: BFS minimises length.
  const GroundTask task = TaskBuilder()
                              .op("s1", {"p0"}, {"p1"}, {"p0"})
                              .op("s2", {"p1"}, {"p2"}, {"p1"})
                              .op("s3", {"p2"}, {"p3"}, {"p2"})
                              .op("s4", {"p3"}, {"p4"}, {"p3"})
                              .op("jump", {"p0"}, {"p4"}, {"p0"}, 50)
                              .init({"p0"})
                              .goal({"p4"})
                              .build();
  const SearchResult bfs = run(task, {SearchAlgorithm::BreadthFirst, HeuristicKind::Blind, false});
  ASSERT_EQ(bfs.status, SearchStatus::Solved);
  EXPECT_EQ(bfs.plan, (std::vector<OperatorId>{4}));
  EXPECT_EQ(bfs.cost, 50);
  const SearchResult astar = run(task, {SearchAlgorithm::AStar, HeuristicKind::LmCut, false});
  ASSERT_EQ(astar.status, SearchStatus::Solved);
  EXPECT_EQ(astar.plan, (std::vector<OperatorId>{0, 1, 2, 3}));
  EXPECT_EQ(astar.cost, 4);
  EXPECT_EQ(astar.statistics.initial_h, 4);
}

TEST(Search, GoalInInitialStateGivesEmptyPlan) {
  const GroundTask task = TaskBuilder().op("x", {"a"}, {"b"}, {}).init({"a"}).goal({"a"}).build();
  for (const auto& c : all_configs()) {
    const SearchResult r = run(task, c);
    ASSERT_EQ(r.status, SearchStatus::Solved) << describe(c);
    EXPECT_TRUE(r.plan.empty());
    EXPECT_EQ(r.cost, 0);
  }
}

TEST(Search, UnsolvableByRelaxationAndByExhaustiveSearch) {
  // Relaxation: "g" has no achiever.
  const GroundTask relaxed =
      TaskBuilder().op("ab", {"a"}, {"b"}, {}).init({"a"}).goal({"g"}).build();
  for (const auto& c : all_configs()) {
    const SearchResult r = run(relaxed, c);
    if (c.algorithm == SearchAlgorithm::EnforcedHillClimbing &&
        (c.heuristic == HeuristicKind::Blind || c.heuristic == HeuristicKind::GoalCount)) {
      EXPECT_EQ(r.status, SearchStatus::Exhausted) << describe(c);
      continue;
    }
    EXPECT_EQ(r.status, SearchStatus::Unsolvable) << describe(c);
  }
  // Only search proves it: using p to get q destroys p, but g needs both.
  const GroundTask deleted = TaskBuilder()
                                 .op("pq", {"p"}, {"q"}, {"p"})
                                 .op("g", {"p", "q"}, {"g"}, {})
                                 .init({"p"})
                                 .goal({"g"})
                                 .build();
  for (const auto& c : all_configs()) {
    const SearchResult r = run(deleted, c);
    if (c.algorithm == SearchAlgorithm::EnforcedHillClimbing) {
      EXPECT_EQ(r.status, SearchStatus::Exhausted) << describe(c);
      continue;
    }
    EXPECT_EQ(r.status, SearchStatus::Unsolvable) << describe(c);
  }
}

TEST(Search, EnforcedHillClimbingGetsStuckInATrapAndReportsExhausted) {
  // From s the only way towards the goal commits to a dead end: "trap" looks closer
  // (h = 1) but cannot reach the goal; the real path needs a detour that EHC never takes
  // because it stops at the first improvement.
  const GroundTask task = TaskBuilder()
                              .op("into-trap", {"s"}, {"near"}, {"s"})
                              .op("detour", {"s"}, {"d1"}, {"s"})
                              .op("d2", {"d1"}, {"d2"}, {"d1"})
                              .op("d3", {"d2"}, {"d3"}, {"d2"})
                              .op("finish", {"d3"}, {"goal"}, {"d3"})
                              .op("fake-finish", {"near", "never"}, {"goal"}, {})
                              .op("trap-loop", {"near"}, {"near2"}, {"near"})
                              .init({"s"})
                              .goal({"goal"})
                              .build();
  SearchOptions o;
  o.algorithm = SearchAlgorithm::EnforcedHillClimbing;
  o.heuristic = HeuristicKind::GoalCount;
  o.preferred_operators = false;
  // Goal count is 1 everywhere except at the goal, so EHC's plateau search does find it.
  SearchResult r = search(task, o);
  EXPECT_EQ(r.status, SearchStatus::Solved);
  // With FF, "near" (h = inf: "never" unreachable) is pruned, d1 has h = 3 < 4: it climbs.
  o.heuristic = HeuristicKind::FF;
  r = search(task, o);
  EXPECT_EQ(r.status, SearchStatus::Solved);
  EXPECT_EQ(testing::plan_cost(task, r.plan), 4);
  // Helpful actions only: in s FF's relaxed plan is detour..finish, so it still works; a task
  // where the helpful action leads into a dead end makes EHC give up.
  const GroundTask stuck = TaskBuilder()
                               .op("greedy", {"s"}, {"a"}, {"s", "key"})
                               .op("finish", {"a", "key"}, {"goal"}, {})
                               .op("wait", {"s"}, {"s2"}, {"s"})
                               .op("fetch", {"s2", "key"}, {"a"}, {"s2"})
                               .init({"s", "key"})
                               .goal({"goal"})
                               .build();
  o.heuristic = HeuristicKind::FF;
  o.preferred_operators = true;
  r = search(stuck, o);
  // FF in s: relaxed plan {greedy, finish}, helpful = {greedy}; after greedy the key is gone:
  // dead end. Nothing else is helpful, so the plateau search runs dry.
  EXPECT_EQ(r.status, SearchStatus::Exhausted);
  // A complete search solves it.
  o.algorithm = SearchAlgorithm::LazyGreedy;
  r = search(stuck, o);
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_GE(testing::plan_cost(stuck, r.plan), 0);
}

// 2^n states, goal unreachable ("never" has no achiever, so only blind search can be used
// to make the search run long).
GroundTask counter(int n) {
  TaskBuilder b;
  for (int i = 0; i < n; ++i) {
    const std::string f = testing::numbered("bit", i);
    b.op(testing::numbered("set", i), {}, {f}, {}, 1, {f});
    b.op(testing::numbered("clear", i), {f}, {}, {f});
  }
  b.init({}).goal({"never"});
  return b.build();
}

// The result of a search with a time limit, and the wall-clock seconds it took.
std::pair<SearchResult, double> search_with_time_limit(const GroundTask& task, SearchAlgorithm a,
                                                       HeuristicKind h,
                                                       std::chrono::milliseconds limit) {
  SearchOptions o;
  o.algorithm = a;
  o.heuristic = h;
  o.time_limit = limit;
  const auto start = std::chrono::steady_clock::now();
  SearchResult r = search(task, o);
  return {std::move(r),
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}

TEST(Search, TimeLimitIsHonoured) {
  const GroundTask task = counter(40);
  for (auto a :
       {SearchAlgorithm::BreadthFirst, SearchAlgorithm::AStar, SearchAlgorithm::LazyGreedy}) {
    const auto [r, seconds] =
        search_with_time_limit(task, a, HeuristicKind::Blind, std::chrono::milliseconds(200));
    EXPECT_EQ(r.status, SearchStatus::OutOfTime) << to_string(a);
    EXPECT_LT(seconds, 1.5) << to_string(a);
    EXPECT_GT(r.statistics.expanded, 100u);
  }
}

// A wide task: `width` operators applicable at once, each leading to its own goal chain, so
// that one expansion evaluates `width` states with a heuristic over 2 * width operators.
GroundTask wide(int width) {
  TaskBuilder b;
  std::vector<std::string> goals;
  for (int i = 0; i < width; ++i) {
    const std::string half = testing::numbered("half", i), done = testing::numbered("done", i);
    b.op(testing::numbered("start", i), {"ready"}, {half}, {});
    b.op(testing::numbered("finish", i), {half}, {done}, {});
    goals.push_back(done);
  }
  b.init({"ready"}).goal(goals);
  return b.build();
}

TEST(Search, TimeLimitIsHonouredInsideWideExpansions) {
  // Expanding the initial state alone evaluates 3,000 states with FF (tens of milliseconds
  // to seconds, build-dependent); limits looked at only between expansions overshot 100 ms
  // by seconds.
  const GroundTask task = wide(3000);
  for (auto a :
       {SearchAlgorithm::EagerGreedy, SearchAlgorithm::AStar, SearchAlgorithm::WeightedAStar,
        SearchAlgorithm::LazyGreedy, SearchAlgorithm::EnforcedHillClimbing}) {
    const auto [r, seconds] =
        search_with_time_limit(task, a, HeuristicKind::FF, std::chrono::milliseconds(100));
    EXPECT_EQ(r.status, SearchStatus::OutOfTime) << to_string(a);
    EXPECT_LT(seconds, 1.0) << to_string(a);
  }
}

TEST(Search, MemoryLimitIsHonoured) {
  const GroundTask task = counter(40);
  SearchOptions o;
  o.algorithm = SearchAlgorithm::AStar;
  o.heuristic = HeuristicKind::Blind;
  o.memory_limit_mb = 8;
  o.time_limit = std::chrono::seconds(20);
  const SearchResult r = search(task, o);
  EXPECT_EQ(r.status, SearchStatus::OutOfMemory);
  // Each registered state costs at least its 8 bytes and a 16-byte node.
  EXPECT_LT(r.statistics.registered_states * 24, std::size_t{8} << 20);
  EXPECT_GT(r.statistics.registered_states, 10000u);
}

TEST(Search, ObserverSeesImprovingHAndFLayers) {
  const GroundTask task = corridor();
  std::vector<Cost> hs, fs;
  SearchObserver observer;
  observer.on_new_best_h = [&](Cost h, std::uint64_t) { hs.push_back(h); };
  observer.on_new_f_layer = [&](Cost f, std::uint64_t) { fs.push_back(f); };
  SearchOptions o;
  o.algorithm = SearchAlgorithm::AStar;
  o.heuristic = HeuristicKind::HMax;
  o.observer = &observer;
  ASSERT_EQ(search(task, o).status, SearchStatus::Solved);
  ASSERT_FALSE(hs.empty());
  ASSERT_FALSE(fs.empty());
  EXPECT_TRUE(std::is_sorted(hs.rbegin(), hs.rend()));
  EXPECT_TRUE(std::is_sorted(fs.begin(), fs.end()));
  EXPECT_EQ(fs.back(), 6);
}

TEST(Search, NamesRoundTrip) {
  for (auto a : {SearchAlgorithm::BreadthFirst, SearchAlgorithm::AStar,
                 SearchAlgorithm::EagerGreedy, SearchAlgorithm::LazyGreedy,
                 SearchAlgorithm::WeightedAStar, SearchAlgorithm::EnforcedHillClimbing})
    EXPECT_EQ(parse_search_algorithm(to_string(a)), a);
  for (auto h : {HeuristicKind::Blind, HeuristicKind::GoalCount, HeuristicKind::HMax,
                 HeuristicKind::HAdd, HeuristicKind::FF, HeuristicKind::LmCut})
    EXPECT_EQ(parse_heuristic(to_string(h)), h);
  EXPECT_FALSE(parse_heuristic("hm"));
  EXPECT_EQ(to_string(SearchStatus::OutOfMemory), "out-of-memory");
}

TEST(Search, AlgorithmAndHeuristicListsNameEveryOptionOnce) {
  std::set<std::string_view> names;
  for (const AlgorithmInfo& a : search_algorithms()) {
    EXPECT_EQ(parse_search_algorithm(std::string(a.name)), a.algorithm);
    EXPECT_FALSE(a.description.empty()) << a.name;
    EXPECT_TRUE(names.insert(a.name).second) << a.name;
  }
  EXPECT_EQ(names.size(), 8u);
  names.clear();
  for (const HeuristicInfo& h : heuristics()) {
    EXPECT_EQ(parse_heuristic(std::string(h.name)), h.kind);
    EXPECT_FALSE(h.description.empty()) << h.name;
    EXPECT_TRUE(names.insert(h.name).second) << h.name;
  }
  EXPECT_EQ(names.size(), 6u);
}

TEST(Search, ExpansionBudgetStopsEverySearchDeterministically) {
  const GroundTask task = counter(12);
  for (auto a : {SearchAlgorithm::BreadthFirst, SearchAlgorithm::AStar,
                 SearchAlgorithm::EagerGreedy, SearchAlgorithm::LazyGreedy}) {
    SearchOptions o;
    o.algorithm = a;
    o.heuristic = HeuristicKind::Blind;
    o.max_expansions = 100;
    const SearchResult first = search(task, o);
    const SearchResult second = search(task, o);
    EXPECT_EQ(first.status, SearchStatus::OutOfTime) << to_string(a);
    EXPECT_EQ(first.statistics.expanded, 100u) << to_string(a);
    EXPECT_EQ(second.statistics.generated, first.statistics.generated) << to_string(a);
    EXPECT_EQ(second.statistics.evaluated, first.statistics.evaluated) << to_string(a);
  }
}

TEST(Search, EnforcedHillClimbingPlanIsASimplePathThroughThePlateau) {
  // From s, goal count is flat until the goal; the breadth-first search from s finds the goal
  // by a--b--goal. The plan is traced in the search space and must apply from the initial
  // state and visit no state twice.
  const GroundTask task = TaskBuilder()
                              .op("to-a", {"s"}, {"a"}, {"s"})
                              .op("back", {"a"}, {"s"}, {"a"})
                              .op("to-b", {"a"}, {"b"}, {"a"})
                              .op("finish", {"b"}, {"goal"}, {"b"})
                              .init({"s"})
                              .goal({"goal"})
                              .build();
  SearchOptions o;
  o.algorithm = SearchAlgorithm::EnforcedHillClimbing;
  o.heuristic = HeuristicKind::GoalCount;
  o.preferred_operators = false;
  const SearchResult r = search(task, o);
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_EQ(r.plan.size(), 3u);
  EXPECT_EQ(testing::plan_cost(task, r.plan), 3);
}

}  // namespace
}  // namespace lookahead::planner
