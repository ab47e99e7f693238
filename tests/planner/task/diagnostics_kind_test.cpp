// Diagnostics carry the kind set where they are raised (syntax, semantic, unsupported,
// unreadable, limit), and the loaders keep the source texts so errors render with a caret.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../../project_paths.hpp"
#include "lookahead/planner/lifted_task.hpp"
#include "lookahead/planner/planner.hpp"

namespace lookahead::planner {
namespace {

namespace fs = std::filesystem;
using grammar::DiagnosticKind;
using lookahead::testing::kPddlDir;

const char* kUnsupportedProblem =
    "(define (problem p) (:domain d) (:objects o) (:init (q o)) (:goal (p o)))";

std::string domain_with_action(const std::string& action) {
  return "(define (domain d)\n  (:requirements :adl)\n  (:predicates (p ?x) (q ?x))\n  " + action +
         ")\n";
}

// The kind of the error that loading and translating the texts raises.
DiagnosticKind kind_of(const std::string& domain,
                       const std::string& problem = kUnsupportedProblem) {
  try {
    const PlanningProblem loaded = load_strings(domain, problem);
    translate(loaded.domain, loaded.problem);
  } catch (const grammar::ParseError& error) {
    return error.kind();
  }
  ADD_FAILURE() << "no error";
  return DiagnosticKind::Syntax;
}

TEST(DiagnosticKinds, AreSetWhereTheErrorIsRaised) {
  EXPECT_EQ(kind_of("(define (domain d) (:predicates (p ?x))"), DiagnosticKind::Syntax);
  EXPECT_EQ(kind_of(domain_with_action(
                "(:action a :parameters (?x) :precondition (r ?x) :effect (p ?x))")),
            DiagnosticKind::Semantic);
  // Unsupported in the grammar (no rule for :durative-action) and in the translation (a
  // numeric effect); a derived predicate defined through its own negation is Semantic.
  EXPECT_EQ(
      kind_of(domain_with_action("(:durative-action a :parameters (?x) :duration (= ?duration 1)"
                                 " :condition (at start (q ?x)) :effect (at end (p ?x)))")),
      DiagnosticKind::Unsupported);
  EXPECT_EQ(kind_of(domain_with_action("(:derived (p ?x) (not (p ?x)))")),
            DiagnosticKind::Semantic);
  EXPECT_EQ(kind_of("(define (domain d) (:requirements :adl :numeric-fluents)"
                    " (:predicates (p ?x) (q ?x)) (:functions (fuel))"
                    " (:action a :parameters (?x) :precondition (q ?x)"
                    " :effect (and (p ?x) (increase (fuel) 1))))"),
            DiagnosticKind::Unsupported);
  std::string deep = "(define (domain d) (:predicates (p)) (:action a :parameters () :precondition ";
  for (int i = 0; i < 600; ++i) deep += "(not ";
  deep += "(p)" + std::string(600, ')') + " :effect (p)))";
  EXPECT_EQ(kind_of(deep), DiagnosticKind::Limit);
}

TEST(DiagnosticKinds, UnreadableFilesAreUnreadableNotSyntax) {
  for (const std::string& path :
       {std::string("/no/such/file.pddl"), kPddlDir.string(), std::string("/dev/zero")}) {
    SCOPED_TRACE(path);
    try {
      load_files(path, path);
      FAIL() << "no error";
    } catch (const LoadError& error) {
      EXPECT_EQ(error.kind(), DiagnosticKind::Unreadable);
      EXPECT_EQ(error.first().location.file, path);
      EXPECT_NE(error.first().message.find("cannot read file"), std::string::npos);
    }
  }
}

TEST(DiagnosticKinds, LoadErrorsAndTranslationErrorsRenderWithTheSourceLine) {
  const std::string domain =
      "(define (domain d)\n  (:requirements :adl)\n"
      "  (:constants c1 c2 c3 c4 c5 c6 c7) (:predicates (p ?x) (q ?x))\n"
      "  (:action a :parameters (?x)\n    :effect (when (forall (?y) (or (p ?y) (q ?y))) (p ?x))))\n";
  const PlanningProblem loaded = load_strings(domain, kUnsupportedProblem, {}, "d.pddl", "p.pddl");
  try {
    translate(loaded.domain, loaded.problem);
    FAIL() << "no error";
  } catch (const grammar::ParseError& error) {
    const std::string text = loaded.sources.render(error.diagnostics());
    EXPECT_EQ(text.rfind("d.pddl:5:", 0), 0u) << text;
    EXPECT_NE(text.find("    :effect (when (forall (?y) (or (p ?y) (q ?y))) (p ?x))"), std::string::npos)
        << text;
    EXPECT_NE(text.find("^"), std::string::npos) << text;
  }
  try {
    load_strings("(define (domain d)\n  (:predicates (p ?x)\n", kUnsupportedProblem, {}, "d.pddl",
                 "p.pddl");
    FAIL() << "no error";
  } catch (const LoadError& error) {
    const std::string text = error.sources().render(error.diagnostics());
    EXPECT_EQ(error.kind(), DiagnosticKind::Syntax);
    EXPECT_NE(text.find("^"), std::string::npos) << text;
  }
}

TEST(DiagnosticKinds, ADomainAloneTranslates) {
  const PlanningProblem loaded = load_domain_file((kPddlDir / "boxes-doors/domain.pddl").string());
  EXPECT_EQ(loaded.problem.domain_name, loaded.domain.name);
  const LiftedTask task = translate(loaded.domain, loaded.problem);
  EXPECT_EQ(task.schemas.size(), loaded.domain.actions.size());
}

}  // namespace
}  // namespace lookahead::planner
