// Derived predicates (PDDL 2.2 `(:derived ...)`): parsed into Domain::axioms wherever they stand
// among the actions, printed back, and checked with located errors (derived predicates may
// not be changed by effects nor listed in the initial state).

#include <gtest/gtest.h>

#include "lookahead/grammar/parser.hpp"
#include "lookahead/grammar/printer.hpp"

using namespace lookahead::grammar;
using CK = ast::Condition::Kind;

namespace {

const char* const kDomain = R"((define (domain towers)
  (:requirements :adl :derived-predicates)
  (:types block)
  (:predicates (on ?x ?y - block) (clear ?x - block) (above ?x ?y - block) (held ?x - block))
  (:derived (clear ?x - block)
    (and (not (held ?x)) (not (exists (?y - block) (on ?y ?x)))))
  (:action drop :parameters (?x - block) :precondition (held ?x) :effect (not (held ?x)))
  (:DERIVED (above ?x ?y - block)
    (or (on ?x ?y) (exists (?z - block) (and (on ?x ?z) (above ?z ?y))))))
)";

TEST(Derived, RulesAreParsedIntoTheDomainWhereverTheyStand) {
  const ast::Domain domain = parse_domain(kDomain, "towers.pddl").domain;
  ASSERT_EQ(domain.axioms.size(), 2u);
  ASSERT_EQ(domain.actions.size(), 1u);
  const ast::Axiom& clear = domain.axioms[0];
  EXPECT_EQ(clear.predicate, "clear");
  ASSERT_EQ(clear.parameters.size(), 1u);
  EXPECT_EQ(clear.parameters[0].name, "x");
  EXPECT_EQ(clear.parameters[0].types, std::vector<std::string>{"block"});
  EXPECT_EQ(clear.body.kind, CK::And);
  EXPECT_EQ(clear.location.line, 5u);
  EXPECT_EQ(clear.location.column, 3u);
  const ast::Axiom& above = domain.axioms[1];
  EXPECT_EQ(above.predicate, "above");
  EXPECT_EQ(above.parameters.size(), 2u);
  EXPECT_EQ(above.body.kind, CK::Or);
  EXPECT_EQ(above.location.line, 8u);
}

TEST(Derived, RoundTripThroughThePrinter) {
  const ast::Domain domain = parse_domain(kDomain, "towers.pddl").domain;
  const std::string printed = to_pddl(domain);
  const ast::Domain again = parse_domain(printed, "printed.pddl").domain;
  EXPECT_EQ(again, domain) << printed;
  EXPECT_EQ(to_pddl(again), printed);
}

TEST(Derived, WithoutTheRequirementItIsAWarningAtTheRule) {
  std::string text = kDomain;
  text.replace(text.find(" :derived-predicates"), std::string(" :derived-predicates").size(), "");
  const ParsedDomain parsed = parse_domain(text, "towers.pddl");
  ASSERT_FALSE(parsed.warnings.empty());
  EXPECT_NE(parsed.warnings[0].message.find(":derived-predicates"), std::string::npos)
      << parsed.warnings[0].message;
  EXPECT_EQ(parsed.warnings[0].location.line, 5u);
}

TEST(Derived, ADerivedPredicateInTheInitIsALocatedError) {
  const ast::Domain domain = parse_domain(kDomain, "towers.pddl").domain;
  const char* problem =
      "(define (problem t1) (:domain towers)\n  (:objects a b - block)\n"
      "  (:init (on a b)\n         (above a b))\n  (:goal (clear a)))";
  try {
    parse_problem(problem, "t1.pddl", domain);
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.first().kind, DiagnosticKind::Semantic);
    EXPECT_EQ(e.first().location.file, "t1.pddl");
    EXPECT_EQ(e.first().location.line, 4u);
    EXPECT_EQ(e.first().location.column, 10u);
    EXPECT_NE(e.first().message.find("derived predicate 'above'"), std::string::npos)
        << e.first().message;
  }
}

TEST(Derived, ADerivedPredicateInANestedEffectIsALocatedError) {
  std::string text = kDomain;
  text.replace(text.find(":effect (not (held ?x))"), std::string(":effect (not (held ?x))").size(),
               ":effect (forall (?y - block) (when (on ?x ?y) (not (above ?x ?y))))");
  try {
    parse_domain(text, "towers.pddl");
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.first().location.line, 7u);
    EXPECT_NE(e.first().message.find("derived predicate 'above' cannot appear in an effect"),
              std::string::npos)
        << e.first().message;
  }
}

}  // namespace
