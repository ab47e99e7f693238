// Derived predicates in the ground task: the AxiomEvaluator on hand-made states (chains,
// negation by failure across strata, negated basic facts), successors and registered states
// carrying derived facts without storing them, and the relaxation heuristics over axioms.

#include <gtest/gtest.h>

#include <stdexcept>

#include "lookahead/planner/search.hpp"
#include "lookahead/planner/search/axiom_evaluator.hpp"
#include "lookahead/planner/search/heuristic.hpp"
#include "lookahead/planner/search/state.hpp"
#include "lookahead/planner/search/state_registry.hpp"
#include "lookahead/planner/search/successor_generator.hpp"
#include "task_builder.hpp"

namespace lookahead::planner {
namespace {

using testing::TaskBuilder;
using Names = std::vector<std::string>;

FactState state_of(const GroundTask& task, const Names& facts) {
  FactState state(fact_words(task));
  for (const auto& name : facts) {
    for (FactId f = 0; f < task.num_facts(); ++f) {
      if (task.fact_names[f] == name) state.set(f);
    }
  }
  return state;
}

Names true_facts(const GroundTask& task, const FactState& state) {
  Names result;
  for (FactId f = 0; f < task.num_facts(); ++f) {
    if (state.test(f)) result.push_back(task.fact_names[f]);
  }
  return result;
}

// The facts true after evaluating the axioms of `task` on the state holding `facts`.
Names derive(const GroundTask& task, const Names& facts) {
  FactState state = state_of(task, facts);
  AxiomEvaluator(task).evaluate(state.bits());
  return true_facts(task, state);
}

// reach(x) for a chain of edges e12, e23, e34 from the start s1: a transitive closure.
GroundTask chain() {
  TaskBuilder b;
  b.facts({"s1", "e12", "e23", "e34", "r1", "r2", "r3", "r4"});
  b.axiom("r1", {"s1"});
  b.axiom("r2", {"r1", "e12"});
  b.axiom("r3", {"r2", "e23"});
  b.axiom("r4", {"r3", "e34"});
  return b.build();
}

TEST(AxiomEvaluator, ChainsAreFollowedToTheFixedPoint) {
  const GroundTask task = chain();
  EXPECT_EQ(derive(task, {"s1", "e12", "e23", "e34"}),
            (Names{"s1", "e12", "e23", "e34", "r1", "r2", "r3", "r4"}));
  EXPECT_EQ(derive(task, {"s1", "e12", "e34"}), (Names{"s1", "e12", "e34", "r1", "r2"}));
  EXPECT_EQ(derive(task, {"e12", "e23", "e34"}), (Names{"e12", "e23", "e34"}));
}

TEST(AxiomEvaluator, StaleDerivedFactsAreClearedFirst) {
  const GroundTask task = chain();
  // r3 and r4 set in the input but no longer implied: evaluation starts from the basic facts.
  EXPECT_EQ(derive(task, {"s1", "r3", "r4"}), (Names{"s1", "r1"}));
}

// Stratum 0: lit <- power, switch. Stratum 1: dark <- (not lit). Stratum 2: alarm <- dark,
// (not override); calm <- (not alarm). A cycle of positive dependencies inside stratum 0:
// a <- b, b <- a, a <- seed.
GroundTask strata() {
  TaskBuilder b;
  b.facts({"power", "switch", "override", "seed", "lit", "dark", "alarm", "calm", "a", "b"});
  b.axiom("lit", {"power", "switch"}, {}, 0);
  b.axiom("a", {"b"}, {}, 0);
  b.axiom("b", {"a"}, {}, 0);
  b.axiom("a", {"seed"}, {}, 0);
  b.axiom("dark", {}, {"lit"}, 1);
  b.axiom("alarm", {"dark"}, {"override"}, 2);
  b.axiom("calm", {}, {"alarm"}, 3);
  return b.build();
}

TEST(AxiomEvaluator, NegationByFailureWaitsForTheLowerStrata) {
  const GroundTask task = strata();
  EXPECT_EQ(derive(task, {}), (Names{"dark", "alarm"}));
  EXPECT_EQ(derive(task, {"override"}), (Names{"override", "dark", "calm"}));
  EXPECT_EQ(derive(task, {"power", "switch"}), (Names{"power", "switch", "lit", "calm"}));
  EXPECT_EQ(derive(task, {"power"}), (Names{"power", "dark", "alarm"}));
}

TEST(AxiomEvaluator, PositiveCyclesNeedASupportFromOutside) {
  const GroundTask task = strata();
  EXPECT_EQ(derive(task, {"seed", "power", "switch"}),
            (Names{"power", "switch", "seed", "lit", "calm", "a", "b"}));
  // a and b support each other only: not derived (least fixed point).
  EXPECT_EQ(derive(task, {"power", "switch", "a", "b"}), (Names{"power", "switch", "lit", "calm"}));
}

TEST(AxiomEvaluator, RefusesAnAxiomWhoseHeadIsNotDerived) {
  GroundTask task = chain();
  task.axioms[0].head = 0;  // s1, a basic fact
  EXPECT_THROW(AxiomEvaluator{task}, std::invalid_argument);
}

// go: moves the token from p1 to p2; the goal `at-end` is derived from p2, and `blocked`
// (negated in go's precondition) from the basic fact jam.
GroundTask token_task() {
  TaskBuilder b;
  b.op("go", {"p1"}, {"p2"}, {"p1"}, 1, {"blocked"});
  b.op("unjam", {"jam"}, {}, {"jam"});
  b.axiom("at-end", {"p2"});
  b.axiom("blocked", {"jam"});
  b.init({"p1", "jam"}).goal({"at-end"});
  return b.build();
}

TEST(AxiomEvaluator, SuccessorsCarryDerivedFactsTheRegistryDoesNotStore) {
  const GroundTask task = token_task();
  const OperatorEffects effects(task);
  FactState start = FactState::initial(task);
  effects.evaluate_axioms(start.bits());
  EXPECT_EQ(true_facts(task, start), (Names{"p1", "blocked", "jam"}));
  FactState next = start;
  effects.apply(1, next.bits());  // unjam: blocked is no longer derived
  EXPECT_EQ(true_facts(task, next), (Names{"p1"}));
  effects.apply(0, next.bits());  // go
  EXPECT_EQ(true_facts(task, next), (Names{"p2", "at-end"}));
  // The three basic facts are stored, not the two derived ones.
  const StatePacker packer(task);
  EXPECT_FALSE(packer.is_identity());
  EXPECT_EQ(packer.packed_bits(), 3u);
}

TEST(AxiomEvaluator, SearchesReadDerivedPreconditionsAndGoals) {
  const GroundTask task = token_task();
  for (auto [algorithm, heuristic] :
       {std::pair{SearchAlgorithm::BreadthFirst, HeuristicKind::Blind},
        std::pair{SearchAlgorithm::AStar, HeuristicKind::HMax},
        std::pair{SearchAlgorithm::AStar, HeuristicKind::Blind},
        std::pair{SearchAlgorithm::EagerGreedy, HeuristicKind::HAdd},
        std::pair{SearchAlgorithm::LazyGreedy, HeuristicKind::FF},
        std::pair{SearchAlgorithm::EnforcedHillClimbing, HeuristicKind::FF},
        std::pair{SearchAlgorithm::LazyGreedy, HeuristicKind::GoalCount}}) {
    SCOPED_TRACE(to_string(algorithm));
    SearchOptions options;
    options.algorithm = algorithm;
    options.heuristic = heuristic;
    // Preferred operators: none in the initial state (go is blocked), which would leave
    // enforced hill-climbing nothing to try.
    options.preferred_operators =
        heuristic == HeuristicKind::FF && algorithm != SearchAlgorithm::EnforcedHillClimbing;
    const SearchResult result = search(task, options);
    ASSERT_EQ(result.status, SearchStatus::Solved);
    EXPECT_EQ(result.plan, (std::vector<OperatorId>{1, 0}));
  }
}

TEST(AxiomEvaluator, RelaxationHeuristicsTreatAxiomsAsFreeOperators) {
  const GroundTask task = token_task();
  FactState start = FactState::initial(task);
  OperatorEffects(task).evaluate_axioms(start.bits());
  // Negated body literals are dropped in the relaxation: go is relaxed-applicable at once.
  EXPECT_EQ(make_heuristic(HeuristicKind::HMax, task)->evaluate(start.bits(), nullptr), 1);
  EXPECT_EQ(make_heuristic(HeuristicKind::HAdd, task)->evaluate(start.bits(), nullptr), 1);
  std::vector<OperatorId> preferred;
  EXPECT_EQ(make_heuristic(HeuristicKind::FF, task)->evaluate(start.bits(), &preferred), 1);
  EXPECT_TRUE(preferred.empty());  // go is not applicable (blocked); no axiom is an operator
  EXPECT_THROW(make_heuristic(HeuristicKind::LmCut, task), std::invalid_argument);
  SearchOptions options;
  options.algorithm = SearchAlgorithm::AStar;
  options.heuristic = HeuristicKind::LmCut;
  EXPECT_THROW(search(task, options), std::invalid_argument);
}

}  // namespace
}  // namespace lookahead::planner
