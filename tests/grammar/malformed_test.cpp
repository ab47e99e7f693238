// A table of malformed inputs. Each must fail with a ParseError whose first error points at
// the exact line and column of the offending token and says what is wrong.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lookahead/grammar/parser.hpp"
#include "lookahead/grammar/printer.hpp"

using namespace lookahead::grammar;

namespace {

// A small typed domain with costs that the problem cases are checked against, and that the
// domain cases below are variations of.
const char* const kShopDomain = R"((define (domain shop)
  (:requirements :strips :typing :negative-preconditions :equality :action-costs)
  (:types item place - object robot)
  (:constants depot - place)
  (:predicates (at ?x - item ?p - place) (holding ?r - robot ?x - item) (free ?r - robot))
  (:functions (total-cost) - number (distance ?a ?b - place) - number)
  (:action pick
    :parameters (?r - robot ?x - item ?p - place)
    :precondition (and (at ?x ?p) (free ?r))
    :effect (and (holding ?r ?x) (not (at ?x ?p)) (not (free ?r)) (increase (total-cost) 1))))
)";

enum class Kind { Domain, Problem };

struct Case {
  const char* name;
  Kind kind;
  std::string text;
  bool strict;
  std::uint32_t line;
  std::uint32_t column;
  const char* fragment;
};

std::string domain_with_action(const std::string& action) {
  return "(define (domain shop)\n"
         "  (:requirements :strips :typing :action-costs)\n"
         "  (:types item place robot)\n"
         "  (:constants depot - place)\n"
         "  (:predicates (at ?x - item ?p - place) (free ?r - robot))\n"
         "  (:functions (total-cost) - number)\n" +
         action + ")\n";
}

std::string problem_with(const std::string& objects, const std::string& init,
                         const std::string& goal) {
  return "(define (problem p1) (:domain shop)\n"
         "  (:objects " +
         objects +
         ")\n"
         "  (:init " +
         init +
         ")\n"
         "  (:goal " +
         goal + "))\n";
}

std::vector<Case> cases() {
  const std::string objects = "a b - item r - robot l1 - place";
  return {
      // ---- lexical ----
      {"empty file", Kind::Domain, "", false, 1, 1, "empty file"},
      {"only comments", Kind::Domain, "; nothing here\n   \n; still nothing\n", false, 1, 1,
       "empty file"},
      {"binary junk", Kind::Domain, std::string("(define (domain x)\n  \x7f\x45LF\x02\x01"), false,
       2, 3, "binary data (byte 0x7f)"},
      {"NUL byte", Kind::Domain, std::string("(define (domain x)\n (:predicates (p\0))", 37), false,
       2, 17, "byte 0x00"},
      {"extra closing paren", Kind::Domain, "(define (domain x)\n  (:predicates (p)))\n)", false, 3,
       1, "unbalanced ')'"},
      {"unclosed paren", Kind::Domain, "(define (domain x)\n  (:predicates (p)\n", false, 2, 3,
       "not closed"},
      {"missing ')' inside an action", Kind::Domain,
       "(define (domain x)\n  (:predicates (p) (q))\n  (:action a :precondition (and (p) :effect "
       "(q))\n  (:action b :effect (p)))",
       false, 3, 28, "this list is not closed before ':effect'"},
      {"missing ')' in a section", Kind::Domain,
       "(define (domain x)\n  (:predicates (p) (q)\n  (:action b :effect (p)))", false, 2, 3,
       "not closed before the next section '(:action'"},
      {"parameter list left open before :precondition", Kind::Domain,
       domain_with_action("  (:action pick\n    :parameters (?i - item ?p - place\n"
                          "    :precondition (at ?i ?p)\n    :effect (not (at ?i ?p)))\n"
                          "  (:action drop :parameters (?i - item) :effect (at ?i depot))\n"),
       false, 8, 17, "this list is not closed before ':precondition'"},
      {"parameter list left open, parentheses balanced later", Kind::Domain,
       domain_with_action("  (:action pick\n    :parameters (?i - item ?p - place\n"
                          "    :precondition (at ?i ?p)\n    :effect (not (at ?i ?p))))\n"),
       false, 9, 5, "expected ')', found ':precondition'"},
      {"missing ')' in the init", Kind::Domain,
       "(define (problem p) (:domain x)\n  (:init (p)\n  (:goal (p)))", false, 2, 3,
       "not closed before the next section '(:goal'"},
      {"non-ASCII letter in a name", Kind::Domain,
       "(define (domain x)\n  (:predicates (caf\xc3\xa9 ?x)))", false, 2, 20,
       "non-ASCII byte 0xc3 in a name"},
      {"dot in an object name", Kind::Problem,
       "(define (problem p1) (:domain shop)\n  (:objects box.1 - item)\n  (:init)\n  (:goal ()))",
       false, 2, 16, "character '.' in a name"},
      {"truncated in an atom", Kind::Domain,
       "(define (domain x)\n  (:predicates (p ?x))\n  (:action a :effect (p", false, 3, 22,
       "not closed"},
      // ---- syntax ----
      {"junk instead of a definition", Kind::Domain, "\n  hello world", false, 2, 3,
       "expected '(' starting the domain, found 'hello'"},
      {"misspelled define", Kind::Domain, "(defne (domain x))", false, 1, 2,
       "expected 'define', found 'defne'"},
      {"misspelled section", Kind::Domain, "(define (domain x)\n  (:predicats (p)))", false, 2, 4,
       "expected a domain section"},
      {"misspelled action keyword", Kind::Domain,
       "(define (domain x)\n  (:predicates (p))\n  (:action a\n    :precondtion (p)))", false, 4, 5,
       "expected ':parameters', ':precondition', ':effect' or ')', found ':precondtion'"},
      {"missing domain name", Kind::Domain, "(define (domain)\n)", false, 1, 16,
       "expected name, found ')'"},
      {"variable as a condition", Kind::Domain,
       "(define (domain x)\n  (:predicates (p))\n  (:action a :precondition (?x)))", false, 3, 29,
       "expected condition"},
      {"equality as an effect", Kind::Domain,
       "(define (domain x)\n  (:predicates (p))\n  (:action a :parameters (?x) :effect (= ?x ?x)))",
       false, 3, 40, "expected effect"},
      {"missing type after dash", Kind::Domain,
       "(define (domain x)\n  (:types a - )\n  (:predicates (p)))", false, 2, 15,
       "expected type, found ')'"},
      {"text after the domain", Kind::Domain, "(define (domain x))\n  junk", false, 2, 3,
       "unexpected text after the end of the domain"},
      {"problem given as domain", Kind::Domain,
       "(define (problem p) (:domain x) (:init) (:goal ()))", false, 1, 10,
       "expected 'domain', found 'problem'"},
      {"not-a-number cost", Kind::Domain,
       domain_with_action("  (:action a :effect (increase (total-cost) 1e5))"), false, 7, 45,
       "expected number or function term"},
      // ---- semantics: domain ----
      {"undefined type", Kind::Domain,
       "(define (domain x)\n  (:requirements :typing)\n  (:predicates (p ?x - itme)))", false, 3,
       19, "undefined type 'itme'"},
      {"undefined predicate", Kind::Domain,
       domain_with_action("  (:action a :parameters (?r - robot) :precondition (fre ?r))"), false,
       7, 53, "undefined predicate 'fre'"},
      {"wrong arity", Kind::Domain,
       domain_with_action("  (:action a :parameters (?r - robot) :precondition (free ?r ?r))"),
       false, 7, 53, "'free' takes 1 argument, 2 given"},
      {"free variable in an effect", Kind::Domain,
       domain_with_action("  (:action a :parameters (?r - robot) :effect (free ?s))"), false, 7, 53,
       "undefined variable '?s'"},
      {"undefined constant", Kind::Domain,
       domain_with_action("  (:action a :parameters (?x - item) :effect (at ?x warehouse))"), false,
       7, 53, "undefined constant 'warehouse'"},
      {"type mismatch", Kind::Domain,
       domain_with_action("  (:action a :parameters (?r - robot ?p - place) :effect (at ?r ?p))"),
       false, 7, 62, "type mismatch: argument 1 of 'at' must be of type item"},
      {"constant of the wrong type", Kind::Domain,
       domain_with_action("  (:action a :parameters (?r - robot) :effect (free depot))"), false, 7,
       53, "'depot' is of type place"},
      {"duplicate predicate", Kind::Domain,
       "(define (domain x)\n  (:predicates (p)\n    (q) (p ?x)))", false, 3, 9,
       "duplicate predicate 'p' (first declared at 2:16)"},
      {"duplicate action", Kind::Domain,
       "(define (domain x)\n  (:predicates (p))\n  (:action a :effect (p))\n  (:action A :effect "
       "(p)))",
       false, 4, 3, "duplicate action 'a'"},
      {"duplicate type", Kind::Domain,
       "(define (domain x)\n  (:requirements :typing)\n  (:types a b a))", false, 3, 15,
       "duplicate type 'a'"},
      {"duplicate parameter", Kind::Domain,
       domain_with_action("  (:action a :parameters (?r - robot ?r - item) :effect (free ?r))"),
       false, 7, 38, "duplicate parameter '?r'"},
      {"undefined function", Kind::Domain,
       domain_with_action("  (:action a :effect (increase (total-kost) 1))"), false, 7, 32,
       "undefined function 'total-kost'"},
      {"type declared twice without a new parent", Kind::Domain,
       "(define (domain x)\n  (:requirements :typing)\n  (:types b a - object c a - object))",
       false, 3, 26, "duplicate type 'a' (first declared at 3:13)"},
      // ---- valid PDDL outside the fragment: "not supported", at the construct ----
      // ---- derived predicates (PDDL 2.2) ----
      {"derived predicate changed by an effect", Kind::Domain,
       "(define (domain x)\n  (:requirements :derived-predicates)\n  (:predicates (p) (q))\n"
       "  (:action a :effect (q))\n  (:derived (q) (p)))",
       false, 4, 22, "derived predicate 'q' cannot appear in an effect"},
      {"derived predicate not declared", Kind::Domain,
       "(define (domain x)\n  (:requirements :derived-predicates)\n  (:predicates (p))\n"
       "  (:action a :effect (p))\n  (:DERIVED (r) (p)))",
       false, 5, 3, "undefined predicate 'r'"},
      {"derived predicate of the wrong type", Kind::Domain,
       "(define (domain x)\n  (:requirements :derived-predicates :typing)\n  (:types a b)\n"
       "  (:predicates (p ?x - a) (q ?x - a))\n  (:derived (q ?y - b) (p ?y)))",
       false, 5, 16, "type mismatch"},
      {"derived predicate body with a free variable", Kind::Domain,
       "(define (domain x)\n  (:requirements :derived-predicates)\n  (:predicates (p ?x) (q ?x))\n"
       "  (:derived (q ?x) (p ?z)))",
       false, 4, 23, "?z"},
      {"derived predicate without its rule", Kind::Domain,
       "(define (domain x)\n  (:requirements :derived-predicates)\n  (:predicates (p) (q))\n"
       "  (:derived (q)))",
       false, 4, 16, "expected condition"},
      {"durative action", Kind::Domain,
       "(define (domain x)\n  (:predicates (p))\n  (:durative-action a :parameters ()\n"
       "   :duration (= ?duration 1) :condition (at start (p)) :effect (at end (p))))",
       false, 3, 4, "not supported: durative actions"},
      {"numeric comparison", Kind::Domain,
       "(define (domain x)\n  (:predicates (p))\n  (:functions (fuel))\n"
       "  (:action a :precondition (and (p) (>= (fuel) 1)) :effect (p)))",
       false, 4, 38, "not supported: numeric comparison '>='"},
      {"problem constraints", Kind::Problem,
       "(define (problem p1) (:domain shop)\n  (:init (free r))\n  (:goal (free r))\n"
       "  (:constraints (always (free r))))",
       false, 4, 4, "not supported: constraints"},
      {"type cycle", Kind::Domain,
       "(define (domain x)\n  (:requirements :typing)\n  (:types a - b b - a))", false, 3, 11,
       "cycle"},
      {"unknown requirement", Kind::Domain,
       "(define (domain x)\n  (:requirements :strip)\n  (:predicates (p)))", false, 2, 18,
       "unknown requirement ':strip'"},
      // ---- requirements (strict) ----
      {"types without :typing", Kind::Domain,
       "(define (domain x)\n  (:types a b)\n  (:predicates (p ?x - a)))", true, 2, 11,
       "types used but requirement :typing not declared"},
      {"negation without :negative-preconditions", Kind::Domain,
       "(define (domain x)\n  (:predicates (p))\n  (:action a :precondition (not (p)) :effect "
       "(p)))",
       true, 3, 28, "requirement :negative-preconditions not declared"},
      {"equality without :equality", Kind::Domain,
       "(define (domain x)\n  (:predicates (p ?x))\n  (:action a :parameters (?x ?y)\n"
       "   :precondition (= ?x ?y) :effect (p ?x)))",
       true, 4, 18, "requirement :equality not declared"},
      {"costs without :action-costs", Kind::Domain,
       "(define (domain x)\n  (:predicates (p))\n  (:functions (total-cost))\n"
       "  (:action a :effect (and (p) (increase (total-cost) 1))))",
       true, 3, 15, "requirement :action-costs not declared"},
      {"or without :disjunctive-preconditions", Kind::Domain,
       "(define (domain x)\n  (:predicates (p) (q))\n  (:action a :precondition (or (p) (q)) "
       ":effect (p)))",
       true, 3, 28, "requirement :disjunctive-preconditions not declared"},
      {"when without :conditional-effects", Kind::Domain,
       "(define (domain x)\n  (:predicates (p) (q))\n  (:action a :effect (when (p) (q))))", true,
       3, 22, "requirement :conditional-effects not declared"},
      // ---- problems ----
      {"problem for another domain", Kind::Problem,
       "(define (problem p1) (:domain shopping)\n  (:init)\n  (:goal ()))", false, 1, 31,
       "is for domain 'shopping', but the domain given is 'shop'"},
      {"undefined object in init", Kind::Problem,
       problem_with(objects, "(free r) (at c l1)", "(free r)"), false, 3, 23,
       "undefined object or constant 'c'"},
      {"undefined predicate in goal", Kind::Problem,
       problem_with(objects, "(free r)", "(hold r a)"), false, 4, 10, "undefined predicate 'hold'"},
      {"arity in init", Kind::Problem, problem_with(objects, "(free r) (at a)", "(free r)"), false,
       3, 19, "'at' takes 2 arguments, 1 given"},
      {"duplicate object", Kind::Problem, problem_with("a b a - item", "(at a depot)", "()"), false,
       2, 17, "duplicate object 'a'"},
      {"object redeclares a constant", Kind::Problem,
       problem_with("a - item depot - place", "(at a depot)", "()"), false, 2, 22,
       "duplicate object 'depot' (a constant of the domain)"},
      {"type mismatch in init", Kind::Problem, problem_with(objects, "(at r l1)", "()"), false, 3,
       14, "'r' is of type robot"},
      {"variable in init", Kind::Problem, problem_with(objects, "(free ?r)", "()"), false, 3, 16,
       "variable '?r' in a ground fact"},
      {"free variable in goal", Kind::Problem, problem_with(objects, "(free r)", "(free ?r)"),
       false, 4, 16, "undefined variable '?r'"},
      // ---- reserved words as names ----
      {"predicate named and", Kind::Domain,
       "(define (domain x)\n  (:predicates (p) (and ?x))\n  (:action a :effect (p)))", false, 2, 20,
       "'and' is a reserved word of PDDL and cannot name a predicate"},
      {"type named either", Kind::Domain,
       "(define (domain x)\n  (:requirements :typing)\n  (:types item either)\n"
       "  (:predicates (p ?x - item)))",
       false, 3, 16, "'either' is a reserved word of PDDL and cannot name a type"},
      {"action named forall", Kind::Domain,
       domain_with_action("  (:action forall :parameters (?r - robot) :effect (free ?r))\n"), false, 7,
       3, "'forall' is a reserved word of PDDL and cannot name an action"},
      {"parameter named ?not", Kind::Domain,
       domain_with_action("  (:action a :parameters (?not - robot) :effect (free ?not))\n"), false, 7,
       27, "'?not' is a reserved word of PDDL and cannot name a parameter"},
      {"object named when", Kind::Problem, problem_with("when - item r - robot", "(free r)", "()"),
       false, 2, 13, "'when' is a reserved word of PDDL and cannot name an object"},
      {"misspelled init", Kind::Problem,
       "(define (problem p1) (:domain shop)\n  (:inti (free r))\n  (:goal ()))", false, 2, 4,
       "expected ':init', found ':inti'"},
      {"missing goal", Kind::Problem, "(define (problem p1) (:domain shop)\n  (:init (free r)))",
       false, 2, 19, "expected (:goal ...), found ')'"},
      {"truncated problem", Kind::Problem,
       "(define (problem p1) (:domain shop)\n  (:objects r - robot)\n  (:init (free", false, 3, 10,
       "not closed"},
      {"metric on an undefined function", Kind::Problem,
       "(define (problem p1) (:domain shop)\n  (:init (= (total-cost) 0))\n  (:goal ())\n"
       "  (:metric minimize (total-time)))",
       false, 4, 21, "undefined function 'total-time'"},
  };
}

Diagnostic first_error(const Case& c) {
  ParseOptions options;
  options.strict = c.strict;
  try {
    if (c.kind == Kind::Domain) {
      parse_domain(c.text, "case.pddl", options);
    } else {
      static const ast::Domain shop = parse_domain(kShopDomain, "shop.pddl").domain;
      parse_problem(c.text, "case.pddl", shop, options);
    }
  } catch (const ParseError& e) {
    return e.first();
  }
  ADD_FAILURE() << c.name << ": no error";
  return {};
}

}  // namespace

TEST(Malformed, TableOfInputsPointsAtTheMistake) {
  const auto table = cases();
  ASSERT_GE(table.size(), 25u);
  for (const auto& c : table) {
    SCOPED_TRACE(c.name);
    const Diagnostic d = first_error(c);
    EXPECT_EQ(d.severity, Severity::Error);
    EXPECT_EQ(d.location.file, "case.pddl");
    EXPECT_EQ(d.location.line, c.line) << render(d, c.text);
    EXPECT_EQ(d.location.column, c.column) << render(d, c.text);
    EXPECT_NE(d.message.find(c.fragment), std::string::npos)
        << "message: " << d.message << "\nwanted: " << c.fragment;
  }
}

// Some editors start a UTF-8 file with a byte-order mark: it is skipped, and columns on the
// first line count from after it.
TEST(Malformed, Utf8ByteOrderMarkIsSkipped) {
  const std::string bom = "\xEF\xBB\xBF";
  EXPECT_EQ(parse_domain(bom + kShopDomain, "bom.pddl").domain.name, "shop");
  try {
    parse_domain(bom + "(define (domain d) (:predicates (p ?x))", "bom.pddl");
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.first().location.line, 1u);
    EXPECT_EQ(e.first().location.column, 1u) << e.first().message;  // the unclosed '(define'
  }
  // Only at the very start: elsewhere its bytes are not PDDL.
  EXPECT_THROW(parse_domain(std::string(kShopDomain) + bom, "bom.pddl"), ParseError);
}

TEST(Malformed, TypeRedeclaredWithANewParentGetsBothParents) {
  // IPC 2006 Storage declares `area - object` and later `area - surface`.
  const std::string text =
      "(define (domain storage)\n  (:requirements :typing)\n"
      "  (:types hoist surface area - object storearea - area area crate - surface)\n"
      "  (:predicates (on ?c - crate ?s - surface) (clear ?s - storearea)))";
  const auto parsed = parse_domain(text, "storage.pddl");
  EXPECT_TRUE(parsed.warnings.empty());
  std::vector<std::vector<std::string>> area_parents;
  for (const auto& t : parsed.domain.types) {
    if (t.name == "area") area_parents.push_back(t.parents);
  }
  EXPECT_EQ(area_parents, (std::vector<std::vector<std::string>>{{"object"}, {"surface"}}));
}

TEST(Malformed, TypesWithACommonSubtypeAreCompatible) {
  // `a` is both a `b` and a `c`, so a `?x - b` may be an argument of type `c`; `d` shares no
  // object with `b`.
  const std::string domain =
      "(define (domain t)\n  (:requirements :typing)\n"
      "  (:types b c d - object a - (either b c))\n"
      "  (:predicates (p ?x - b) (q ?x - c) (r ?x - d))\n"
      "  (:action act :parameters (?x - b) :precondition (p ?x) :effect (q ?x))";
  EXPECT_TRUE(parse_domain(domain + ")", "t.pddl").warnings.empty());
  try {
    parse_domain(domain + "\n  (:action bad :parameters (?x - b) :effect (r ?x)))", "t.pddl");
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.first().location.line, 6u);
    EXPECT_NE(e.first().message.find("must be of type d"), std::string::npos) << e.first().message;
  }
}

TEST(Malformed, RequirementIsAWarningUnlessStrict) {
  const std::string text = "(define (domain x)\n  (:types a b)\n  (:predicates (p ?x - a)))";
  const auto parsed = parse_domain(text, "w.pddl");
  ASSERT_EQ(parsed.warnings.size(), 1u);
  EXPECT_EQ(parsed.warnings[0].severity, Severity::Warning);
  EXPECT_EQ(parsed.warnings[0].location.line, 2u);
  EXPECT_EQ(parsed.warnings[0].location.column, 11u);
  EXPECT_EQ(render(parsed.warnings[0], text),
            "w.pddl:2:11: warning: types used but requirement :typing not declared\n"
            "  (:types a b)\n"
            "          ^\n");
}

TEST(Malformed, RenderShowsFileLineColumnSourceAndCaret) {
  const std::string text = "(define (domain x)\n  (:predicats (p)))";
  try {
    parse_domain(text, "r.pddl");
    FAIL() << "no error";
  } catch (const ParseError& e) {
    const std::string shown = render(e.first(), text);
    EXPECT_EQ(shown.rfind("r.pddl:2:4: error: expected a domain section", 0), 0u) << shown;
    EXPECT_NE(shown.find("\n  (:predicats (p)))\n   ^\n"), std::string::npos) << shown;
    EXPECT_NE(std::string(e.what()).find("r.pddl:2:4: error:"), std::string::npos);
  }
}

TEST(Malformed, FiftyMegabytesOfNestedParenthesesFailFastAtTheDepthLimit) {
  const std::size_t half = 25u * 1000u * 1000u;
  std::string text(half, '(');
  text.append(half, ')');
  try {
    parse_domain(text, "deep.pddl");
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.first().location.line, 1u);
    EXPECT_EQ(e.first().location.column, 513u);
    EXPECT_NE(e.first().message.find("nested deeper than 512"), std::string::npos);
  }
}

TEST(Malformed, DeepButAllowedNestingParsesWithoutRecursionTrouble) {
  // 500 nested (and ...) conditions: within the limit, so the X3 grammar must handle them.
  std::string condition = "(p)";
  for (int i = 0; i < 500; ++i) condition = "(and " + condition + ")";
  const std::string text = "(define (domain x)\n (:predicates (p))\n (:action a :precondition " +
                           condition + " :effect (p)))";
  const auto parsed = parse_domain(text, "ok.pddl");
  const ast::Condition* c = &parsed.domain.actions.at(0).precondition;
  int depth = 0;
  while (c->kind == ast::Condition::Kind::And) {
    c = &c->children.at(0);
    ++depth;
  }
  EXPECT_EQ(depth, 500);
  EXPECT_EQ(c->kind, ast::Condition::Kind::Atom);
}

TEST(Malformed, EveryRecursiveFormNestsToTheDepthLimit) {
  // Each shape recurses through a different chain of rules; all must stay within the stack
  // at (almost) the maximum depth the pre-pass lets through, also under sanitizers.
  struct Shape {
    const char* open;
    const char* close;
    bool in_effect;
  };
  const Shape shapes[] = {{"(not ", ")", false},         {"(imply (p) ", ")", false},
                          {"(or (p) ", ")", false},      {"(forall (?v) ", ")", false},
                          {"(exists (?v) ", ")", false}, {"(when (p) ", ")", true},
                          {"(forall (?v) ", ")", true},  {"(and (p) ", ")", true}};
  const int depth = 505;  // the action and domain add two levels, (p) one
  for (const auto& shape : shapes) {
    SCOPED_TRACE(std::string(shape.open) + (shape.in_effect ? " in an effect" : ""));
    std::string nested;
    for (int i = 0; i < depth; ++i) nested += shape.open;
    nested += "(p)";
    for (int i = 0; i < depth; ++i) nested += shape.close;
    const std::string text = std::string("(define (domain x) (:requirements :adl)\n") +
                             " (:predicates (p))\n (:action a :precondition " +
                             (shape.in_effect ? "(p)" : nested) + " :effect " +
                             (shape.in_effect ? nested : "(p)") + "))";
    const auto parsed = parse_domain(text, "nested.pddl");
    EXPECT_EQ(parse_domain(to_pddl(parsed.domain), "printed.pddl").domain, parsed.domain);
    // One level more than the limit allows is rejected before the grammar runs.
    std::string too_deep = "(define (domain x) (:action a :precondition ";
    for (int i = 0; i < 512; ++i) too_deep += shape.open;
    EXPECT_THROW(parse_domain(too_deep, "deep.pddl"), ParseError);
  }
}

TEST(Malformed, UnreadableFileIsAnErrorAtLineZero) {
  try {
    parse_domain_file("/nonexistent/dir/domain.pddl");
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.first().location.file, "/nonexistent/dir/domain.pddl");
    EXPECT_EQ(e.first().location.line, 0u);
    EXPECT_NE(e.first().message.find("cannot open file"), std::string::npos);
  }
}

TEST(Malformed, RenderCopesWithLongLinesAndOutOfRangeLocations) {
  const std::string long_line = std::string(1000, 'x') + " (oops)";
  const Diagnostic at_oops{Severity::Error, SourceLocation{"l.pddl", 1, 1002}, "here"};
  const std::string shown = render(at_oops, long_line);
  EXPECT_EQ(shown.rfind("l.pddl:1:1002: error: here\n", 0), 0u);
  // The source line is cut to a window around the column, the caret still under '('.
  const auto source_start = shown.find('\n') + 1;
  const auto source_end = shown.find('\n', source_start);
  const std::string source = shown.substr(source_start, source_end - source_start);
  const std::string caret = shown.substr(source_end + 1);
  EXPECT_LE(source.size(), 160u);
  ASSERT_LT(caret.find('^'), source.size());
  EXPECT_EQ(source[caret.find('^')], '(');

  const Diagnostic past_end{Severity::Warning, SourceLocation{"l.pddl", 1, 4000000000u}, "far"};
  EXPECT_EQ(render(past_end, "short"), "l.pddl:1:4000000000: warning: far\nshort\n     ^\n");
  const Diagnostic past_last_line{Severity::Error, SourceLocation{"l.pddl", 9, 1}, "gone"};
  EXPECT_EQ(render(past_last_line, "one line"), "l.pddl:9:1: error: gone\n");
  const Diagnostic unknown{Severity::Error, SourceLocation{"", 0, 0}, "no place"};
  EXPECT_EQ(render(unknown, "text"), "<input>: error: no place\n");
}
