// Derived predicates at translation and grounding: rule bodies normalised like preconditions
// (one axiom per disjunct, existentials as extra rule parameters), strata, the stratification
// error naming the predicates of a cycle through negation, and ground axioms whose derived
// facts stay out of the initial state and of the mutex groups.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "lookahead/planner/lifted_task.hpp"
#include "lookahead/planner/planner.hpp"

namespace lookahead::planner {
namespace {

std::string domain_with_rules(const std::string& rules) {
  return "(define (domain d)\n"
         "  (:requirements :adl :derived-predicates)\n"
         "  (:predicates (edge ?x ?y) (start ?x) (reach ?x) (cut ?x) (alone ?x) (ok) (bad ?x))\n"
         "  (:action del :parameters (?x ?y) :precondition (and (edge ?x ?y) (not (ok)))\n"
         "    :effect (and (not (edge ?x ?y)) (cut ?x)))\n" +
         rules + ")\n";
}

const char* kRules =
    "  (:derived (reach ?x) (or (start ?x) (exists (?y) (and (edge ?y ?x) (reach ?y)))))\n"
    "  (:derived (alone ?x) (and (not (reach ?x)) (not (start ?x))))\n"
    "  (:derived (ok) (forall (?x) (not (alone ?x))))\n";

const char* kDerivedProblem =
    "(define (problem p) (:domain d) (:objects a b c)\n"
    "  (:init (start a) (edge a b) (edge b c) (edge c a))\n"
    "  (:goal (and (alone c) (not (ok)))))\n";

LiftedTask translated(const std::string& domain, const std::string& problem = kDerivedProblem) {
  const PlanningProblem loaded = load_strings(domain, problem);
  return translate(loaded.domain, loaded.problem);
}

std::uint32_t stratum(const LiftedTask& task, const std::string& name) {
  return task.predicates[task.find_predicate(name)].stratum;
}

TEST(DerivedTranslation, BodiesAreSplitIntoRulesWithExistentialParameters) {
  const LiftedTask task = translated(domain_with_rules(kRules));
  const auto reach = static_cast<PredicateId>(task.find_predicate("reach"));
  std::vector<const LiftedAxiom*> rules;
  for (const auto& axiom : task.axioms) {
    if (axiom.predicate == reach) rules.push_back(&axiom);
  }
  ASSERT_EQ(rules.size(), 2u);  // (start ?x), and the existential disjunct
  EXPECT_EQ(rules[0]->arity, 1u);
  EXPECT_EQ(rules[0]->parameters.size(), 1u);
  EXPECT_EQ(rules[1]->parameters.size(), 2u);  // ?x and the existential ?y
  EXPECT_EQ(rules[1]->body.positive.size(), 2u);
  EXPECT_TRUE(task.predicates[reach].derived);
  EXPECT_TRUE(task.predicates[reach].fluent);
  // (ok) is (forall (?x) (not (alone ?x))): expanded over the three objects.
  const auto ok = std::find_if(task.axioms.begin(), task.axioms.end(), [&](const LiftedAxiom& a) {
    return a.predicate == task.find_predicate("ok");
  });
  ASSERT_NE(ok, task.axioms.end());
  EXPECT_EQ(ok->body.negative.size(), 3u);
}

TEST(DerivedTranslation, StrataFollowNegationAndAxiomsAreSortedByThem) {
  const LiftedTask task = translated(domain_with_rules(kRules));
  EXPECT_EQ(stratum(task, "reach"), 0u);
  EXPECT_EQ(stratum(task, "alone"), 1u);  // (not (reach ?x))
  EXPECT_EQ(stratum(task, "ok"), 2u);     // (not (alone ?x))
  EXPECT_TRUE(std::is_sorted(
      task.axioms.begin(), task.axioms.end(),
      [](const LiftedAxiom& a, const LiftedAxiom& b) { return a.stratum < b.stratum; }));
}

TEST(DerivedTranslation, ACycleThroughNegationIsASemanticErrorNamingThePredicates) {
  // reach -> alone (negatively) -> bad -> reach: every predicate of the cycle is named.
  const std::string rules =
      "  (:derived (reach ?x) (or (start ?x) (bad ?x)))\n"
      "  (:derived (alone ?x) (not (reach ?x)))\n"
      "  (:derived (bad ?x) (and (alone ?x) (cut ?x)))\n";
  try {
    translated(domain_with_rules(rules));
    FAIL() << "no error";
  } catch (const grammar::ParseError& error) {
    EXPECT_EQ(error.kind(), grammar::DiagnosticKind::Semantic);
    EXPECT_EQ(error.first().location.line, 7u);  // the rule for alone, with the negation
    EXPECT_EQ(error.first().location.column, 3u);
    const std::string& message = error.first().message;
    EXPECT_NE(message.find("'reach', 'alone', 'bad'"), std::string::npos) << message;
    EXPECT_NE(message.find("(not (reach ...))"), std::string::npos) << message;
    EXPECT_NE(message.find("cannot be stratified"), std::string::npos) << message;
  }
  // A predicate negating itself directly.
  try {
    translated(domain_with_rules("  (:derived (ok) (not (ok)))\n"));
    FAIL() << "no error";
  } catch (const grammar::ParseError& error) {
    EXPECT_NE(error.first().message.find("'ok'"), std::string::npos) << error.first().message;
  }
}

TEST(DerivedTranslation, PositiveCyclesAreOneStratum) {
  const LiftedTask task =
      translated(domain_with_rules("  (:derived (reach ?x) (or (start ?x) (bad ?x)))\n"
                                   "  (:derived (bad ?x) (and (reach ?x) (cut ?x)))\n"));
  EXPECT_EQ(stratum(task, "reach"), stratum(task, "bad"));
}

TEST(DerivedGrounding, GroundAxiomsDefineFactsOutsideTheStoredState) {
  const PlanningProblem problem = load_strings(domain_with_rules(kRules), kDerivedProblem);
  const GroundingResult grounded = ground(translate(problem.domain, problem.problem));
  ASSERT_TRUE(grounded.task);
  const GroundTask& task = *grounded.task;
  EXPECT_TRUE(task.has_axioms());
  EXPECT_FALSE(task.axioms.empty());
  EXPECT_TRUE(task.mutex_groups.empty());
  std::vector<std::string> derived;
  for (FactId f : task.derived_facts) derived.push_back(task.fact_names[f]);
  // reach a, b, c; alone b, c; ok. (alone a) needs the static (start a) false: pruned while
  // grounding. (reach a) follows from (start a) alone but stays a derived fact; all are
  // evaluated per state, none is in the initial state.
  std::sort(derived.begin(), derived.end());
  EXPECT_EQ(derived, (std::vector<std::string>{"(alone b)", "(alone c)", "(ok)", "(reach a)",
                                               "(reach b)", "(reach c)"}));
  for (FactId f : task.initial_state) {
    EXPECT_FALSE(std::binary_search(task.derived_facts.begin(), task.derived_facts.end(), f));
  }
  for (const auto& axiom : task.axioms) {
    EXPECT_TRUE(
        std::binary_search(task.derived_facts.begin(), task.derived_facts.end(), axiom.head));
  }
  EXPECT_TRUE(std::is_sorted(
      task.axioms.begin(), task.axioms.end(),
      [](const GroundAxiom& a, const GroundAxiom& b) { return a.stratum < b.stratum; }));
}

TEST(DerivedGrounding, SolvesAndTheValidatorDerivesOnEveryState) {
  // Initially every object is reachable from a, so nothing is alone and (ok) holds: del, which
  // needs (not (ok)), never applies and the search proves the task unsolvable.
  const PlanningProblem problem = load_strings(domain_with_rules(kRules), kDerivedProblem);
  const SolveResult result = solve(problem);
  EXPECT_EQ(result.status, SearchStatus::Unsolvable);
  // Without the (not (ok)) precondition one cut suffices (del a b or del b c leaves c alone).
  std::string domain = domain_with_rules(kRules);
  domain.replace(domain.find(" (not (ok))"), std::string(" (not (ok))").size(), "");
  const PlanningProblem relaxed = load_strings(domain, kDerivedProblem);
  SolveOptions options;
  options.search.algorithm = SearchAlgorithm::BreadthFirst;
  const SolveResult solved = solve(relaxed, options);
  ASSERT_EQ(solved.status, SearchStatus::Solved);
  ASSERT_EQ(solved.plan.steps.size(), 1u);
  EXPECT_TRUE(validate(relaxed, solved.plan.steps).valid);
  const ValidationResult wrong = validate(relaxed, {PlanStep{"del", {"c", "a"}}});
  EXPECT_FALSE(wrong.valid);
  EXPECT_NE(wrong.message.find("goal not satisfied"), std::string::npos) << wrong.message;
}

}  // namespace
}  // namespace lookahead::planner
