#pragma once
// The parser's own attribute types (internal to grammar/).
//
// These mirror the PDDL BNF closely so that Spirit X3 can fill them by attribute propagation;
// every node that needs a location derives from x3::position_tagged and is tagged by the rule
// that parsed it (annotate_on_success). convert.cpp turns them into the public ast:: types.
// Variants carry no position of their own: annotate_on_success tags the alternative they
// hold. Only the light X3 support headers are included here (no parser code), so convert.cpp stays
// cheap to compile.

#include <boost/optional.hpp>
#include <boost/spirit/home/x3/support/ast/position_tagged.hpp>
#include <boost/spirit/home/x3/support/ast/variant.hpp>
#include <string>
#include <vector>

namespace lookahead::grammar::syntax {

namespace x3 = boost::spirit::x3;

// <name> ::= a letter followed by letters, digits, '-' and '_' (kept as written).
struct Name : x3::position_tagged {
  std::string text;
};

// <variable> ::= ?<name>   (text without the '?')
struct Variable : x3::position_tagged {
  std::string text;
};

// <term> ::= <name> | <variable>
struct Term : x3::position_tagged {
  bool is_variable = false;
  std::string text;
};

// <number> ::= [-]<digits>[.<digits>]
struct Number : x3::position_tagged {
  double value = 0.0;
};

// <require-key> ::= :<name>   (text with the ':')
struct Requirement : x3::position_tagged {
  std::string text;
};

// <type> ::= <name> | (either <name>+)
using TypeSpec = std::vector<Name>;

// <typed list (name)> ::= <name>+ [- <type>] ...
struct TypedNameGroup : x3::position_tagged {
  std::vector<Name> names;
  boost::optional<TypeSpec> type;
};

// <typed list (variable)> ::= <variable>+ [- <type>] ...
struct TypedVariableGroup : x3::position_tagged {
  std::vector<Variable> variables;
  boost::optional<TypeSpec> type;
};

// <atomic formula skeleton> ::= (<predicate> <typed list (variable)>)
struct PredicateSkeleton : x3::position_tagged {
  Name name;
  std::vector<TypedVariableGroup> parameters;
};

// <function typed list> ::= <atomic function skeleton>+ [- <function type>] ...
struct FunctionGroup : x3::position_tagged {
  std::vector<PredicateSkeleton> functions;
  boost::optional<Name> type;
};

// <atomic formula (term)> ::= (<predicate> <term>*), also a function term (f <term>*)
struct AtomicFormula : x3::position_tagged {
  Name predicate;
  std::vector<Term> arguments;
};

// <f-exp> ::= <number> | <function term>
struct NumericExpression : x3::variant<Number, AtomicFormula> {
  using base_type::base_type;
  using base_type::operator=;
};

// ---- goal descriptions ----
struct ConnectiveCondition;
struct QuantifiedCondition;

struct EmptyCondition : x3::position_tagged {};

// (= <term> <term>)
struct EqualsCondition : x3::position_tagged {
  Term lhs;
  Term rhs;
};

// <GD> ::= () | <atomic formula> | (= t t) | (and <GD>*) | (or <GD>*) | (not <GD>)
//        | (imply <GD> <GD>) | (forall (<typed list (variable)>) <GD>) | (exists ...)
struct Condition
    : x3::variant<EmptyCondition, AtomicFormula, EqualsCondition,
                  x3::forward_ast<ConnectiveCondition>, x3::forward_ast<QuantifiedCondition>> {
  using base_type::base_type;
  using base_type::operator=;
};

enum class Connective { And, Or, Not, Imply };

// (and ...), (or ...), (not c), (imply c1 c2)
struct ConnectiveCondition : x3::position_tagged {
  Connective connective = Connective::And;
  std::vector<Condition> children;
};

enum class Quantifier { Forall, Exists };

struct QuantifiedCondition : x3::position_tagged {
  Quantifier quantifier = Quantifier::Forall;
  std::vector<TypedVariableGroup> variables;
  Condition body;
};

// ---- effects ----
struct AndEffect;
struct ForallEffect;
struct WhenEffect;

struct EmptyEffect : x3::position_tagged {};

// <atomic formula> | (not <atomic formula>)
struct LiteralEffect : x3::position_tagged {
  bool negated = false;
  AtomicFormula atom;
};

// (increase <function term> <f-exp>)
struct IncreaseEffect : x3::position_tagged {
  AtomicFormula function;
  NumericExpression value;
};

// <effect> ::= () | (and <effect>*) | (forall (...) <effect>) | (when <GD> <effect>)
//            | <literal> | (increase ...)
struct Effect : x3::variant<EmptyEffect, LiteralEffect, IncreaseEffect, x3::forward_ast<AndEffect>,
                            x3::forward_ast<ForallEffect>, x3::forward_ast<WhenEffect>> {
  using base_type::base_type;
  using base_type::operator=;
};

// The tag only exists so that the struct has two members (X3 treats single-element
// sequences specially, which is error prone with container members).
enum class EffectConjunction { And };

struct AndEffect : x3::position_tagged {
  EffectConjunction tag = EffectConjunction::And;
  std::vector<Effect> children;
};

struct ForallEffect : x3::position_tagged {
  std::vector<TypedVariableGroup> variables;
  Effect body;
};

struct WhenEffect : x3::position_tagged {
  Condition condition;
  Effect body;
};

// (:action <name> [:parameters (...)] [:precondition <GD>] [:effect <effect>])
struct Action : x3::position_tagged {
  Name name;
  boost::optional<std::vector<TypedVariableGroup>> parameters;
  boost::optional<Condition> precondition;
  boost::optional<Effect> effect;
};

// <derived-def> ::= (:derived <atomic formula skeleton> <GD>)
struct DerivedRule : x3::position_tagged {
  PredicateSkeleton head;
  Condition body;
};

// <structure-def> ::= <action-def> | <derived-def>
struct Structure : x3::variant<Action, DerivedRule> {
  using base_type::base_type;
  using base_type::operator=;
};

// (define (domain <name>) [<require-def>] [<types-def>] [<constants-def>] [<predicates-def>]
//         [<functions-def>] <structure-def>*)
struct Domain : x3::position_tagged {
  Name name;
  boost::optional<std::vector<Requirement>> requirements;
  boost::optional<std::vector<TypedNameGroup>> types;
  boost::optional<std::vector<TypedNameGroup>> constants;
  boost::optional<std::vector<PredicateSkeleton>> predicates;
  boost::optional<std::vector<FunctionGroup>> functions;
  std::vector<Structure> structures;
};

// (= <function term> <number>)
struct NumericInit : x3::position_tagged {
  AtomicFormula function;
  Number value;
};

// <init-el> ::= <atomic formula (name)> | (= <function term> <number>)
struct InitElement : x3::variant<AtomicFormula, NumericInit> {
  using base_type::base_type;
  using base_type::operator=;
};

enum class Direction { Minimize, Maximize };

struct Metric : x3::position_tagged {
  Direction direction = Direction::Minimize;
  NumericExpression expression;
};

// (define (problem <name>) (:domain <name>) [<require-def>] [<object declaration>] <init>
//         <goal> [<metric-spec>])
struct Problem : x3::position_tagged {
  Name name;
  Name domain_name;
  boost::optional<std::vector<Requirement>> requirements;
  boost::optional<std::vector<TypedNameGroup>> objects;
  std::vector<InitElement> init;
  Condition goal;
  boost::optional<Metric> metric;
};

}  // namespace lookahead::grammar::syntax
