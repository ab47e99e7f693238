#pragma once
// The public PDDL abstract syntax tree.
//
// This is what `grammar/` hands to the rest of the system: plain value types, no Spirit
// types, every node tagged with the place in the source it came from. Names are stored in
// lower case (PDDL is case-insensitive). The parser's own X3 attribute types stay inside
// grammar/src and are converted to these at the boundary.
//
// Equality (`operator==`) compares structure and names and ignores source locations, so a
// parse -> print -> parse round trip can be checked with `==`.
//
// Exceptions: none: plain data.

#include <cstdint>
#include <string>
#include <vector>

#include "lookahead/grammar/source_location.hpp"

namespace lookahead::grammar::ast {

// A name with the types it was declared with: `?x - (either a b)` has two, `?x` none
// (which means `object`).
struct TypedName {
  std::string name;
  std::vector<std::string> types;
  SourceLocation location;
  bool operator==(const TypedName& o) const { return name == o.name && types == o.types; }
};

// `?var` or a constant/object name.
struct Term {
  enum class Kind : std::uint8_t { Variable, Name };
  Kind kind = Kind::Name;
  std::string name;  // without the leading '?' for variables
  SourceLocation location;
  bool operator==(const Term& o) const { return kind == o.kind && name == o.name; }
};

// `(pred t1 ... tn)`; also used for function terms such as `(total-cost)`.
struct Atom {
  std::string predicate;
  std::vector<Term> arguments;
  SourceLocation location;
  bool operator==(const Atom& o) const {
    return predicate == o.predicate && arguments == o.arguments;
  }
};

// A goal description. Only the fields the kind uses are set:
//   And, Or        children
//   Not            children[0]
//   Imply          children[0] -> children[1]
//   Forall, Exists variables, children[0]
//   Atom           atom
//   Equals         atom.arguments = {lhs, rhs}, atom.predicate = "="
//   Empty          `()`, an empty conjunction
struct Condition {
  enum class Kind : std::uint8_t { And, Or, Not, Imply, Forall, Exists, Atom, Equals, Empty };
  Kind kind = Kind::Empty;
  std::vector<Condition> children;
  std::vector<TypedName> variables;
  Atom atom;
  SourceLocation location;
  bool operator==(const Condition& o) const {
    return kind == o.kind && children == o.children && variables == o.variables &&
           atom == o.atom;
  }
};

// A numeric expression as it appears in cost effects and init: a number or a function term.
struct NumericExpression {
  enum class Kind : std::uint8_t { Number, Function };
  Kind kind = Kind::Number;
  double number = 0.0;
  Atom function;  // for Kind::Function: function name and arguments
  SourceLocation location;
  bool operator==(const NumericExpression& o) const {
    return kind == o.kind && (kind == Kind::Number ? number == o.number : function == o.function);
  }
};

// An effect. Only the fields the kind uses are set:
//   And       children
//   Add       atom
//   Delete    atom             (`(not (p ...))`)
//   Forall    variables, children[0]
//   When      condition[0] (exactly one), children[0]
//   Increase  function `(increase <function> <value>)`, value
//   Empty     `()`
struct Effect {
  enum class Kind : std::uint8_t { And, Add, Delete, Forall, When, Increase, Empty };
  Kind kind = Kind::Empty;
  std::vector<Effect> children;
  std::vector<TypedName> variables;
  std::vector<Condition> condition;
  Atom atom;
  Atom function;
  NumericExpression value;
  SourceLocation location;
  bool operator==(const Effect& o) const {
    return kind == o.kind && children == o.children && variables == o.variables &&
           condition == o.condition && atom == o.atom && function == o.function &&
           value == o.value;
  }
};

struct Requirement {
  std::string name;  // with the leading ':' e.g. ":typing"
  SourceLocation location;
  bool operator==(const Requirement& o) const { return name == o.name; }
};

// `(:types a b - c)` gives {a, {c}}, {b, {c}}; a type with no parent gets {"object"}
// unless it is `object` itself.
struct TypeDeclaration {
  std::string name;
  std::vector<std::string> parents;
  SourceLocation location;
  bool operator==(const TypeDeclaration& o) const {
    return name == o.name && parents == o.parents;
  }
};

struct PredicateDeclaration {
  std::string name;
  std::vector<TypedName> parameters;
  SourceLocation location;
  bool operator==(const PredicateDeclaration& o) const {
    return name == o.name && parameters == o.parameters;
  }
};

// `(:functions (total-cost) - number)`; the result type is "number" unless declared.
struct FunctionDeclaration {
  std::string name;
  std::vector<TypedName> parameters;
  std::string result_type = "number";
  SourceLocation location;
  bool operator==(const FunctionDeclaration& o) const {
    return name == o.name && parameters == o.parameters && result_type == o.result_type;
  }
};

struct Action {
  std::string name;
  std::vector<TypedName> parameters;
  Condition precondition;  // Kind::Empty when absent
  Effect effect;           // Kind::Empty when absent
  SourceLocation location;
  bool operator==(const Action& o) const {
    return name == o.name && parameters == o.parameters && precondition == o.precondition &&
           effect == o.effect;
  }
};

// `(:derived (p ?x - t ...) GD)`: a PDDL 2.2 axiom. `p` is a declared predicate, the
// parameters are the head's variables (typed as in the declaration or more narrowly), the body
// any goal description over them.
struct Axiom {
  std::string predicate;
  std::vector<TypedName> parameters;
  Condition body;
  SourceLocation location;
  bool operator==(const Axiom& o) const {
    return predicate == o.predicate && parameters == o.parameters && body == o.body;
  }
};

struct Domain {
  std::string name;
  std::vector<Requirement> requirements;
  std::vector<TypeDeclaration> types;
  std::vector<TypedName> constants;
  std::vector<PredicateDeclaration> predicates;
  std::vector<FunctionDeclaration> functions;
  std::vector<Action> actions;
  std::vector<Axiom> axioms;  // `(:derived ...)`, in the order written
  SourceLocation location;
  bool operator==(const Domain& o) const {
    return name == o.name && requirements == o.requirements && types == o.types &&
           constants == o.constants && predicates == o.predicates && functions == o.functions &&
           actions == o.actions && axioms == o.axioms;
  }
};

// One `:init` element: a ground atom, or `(= (f args) value)`.
struct InitElement {
  enum class Kind : std::uint8_t { Atom, NumericAssignment };
  Kind kind = Kind::Atom;
  Atom atom;         // the atom, or the function term for an assignment
  double value = 0;  // for NumericAssignment
  SourceLocation location;
  bool operator==(const InitElement& o) const {
    return kind == o.kind && atom == o.atom && value == o.value;
  }
};

struct Metric {
  enum class Direction : std::uint8_t { Minimize, Maximize };
  Direction direction = Direction::Minimize;
  NumericExpression expression;  // usually the function term (total-cost)
  SourceLocation location;
  bool operator==(const Metric& o) const {
    return direction == o.direction && expression == o.expression;
  }
};

struct Problem {
  std::string name;
  std::string domain_name;
  std::vector<Requirement> requirements;
  std::vector<TypedName> objects;
  std::vector<InitElement> init;
  Condition goal;
  std::vector<Metric> metric;  // zero or one
  SourceLocation location;
  SourceLocation domain_name_location;  // where `(:domain name)` names the domain
  bool operator==(const Problem& o) const {
    return name == o.name && domain_name == o.domain_name && requirements == o.requirements &&
           objects == o.objects && init == o.init && goal == o.goal && metric == o.metric;
  }
};

}  // namespace lookahead::grammar::ast
