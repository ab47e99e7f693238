#pragma once
// The lifted task: a PDDL domain and problem translated out of the AST into ids.
//
// Types, objects, predicates, functions and action schemas get dense ids; names stay only
// for output. Conditions are conjunctions of literals (positive and negative atoms,
// equalities and inequalities), effects are add and delete lists plus a cost made of a
// constant and function terms looked up in the numeric init, plus conditional effects.
// Supported: STRIPS with typing (including `either`), negative preconditions, equality,
// constants in actions, action costs, derived predicates (PDDL 2.2 axioms, stratified,
// translate_axioms.cpp), and ADL normalised at translation
// (translate_normalise.cpp): universal conditions expanded over their objects, existential
// ones made extra schema parameters, disjunctions split into several schemas of the same
// name (a precondition too large for that made linear with derived predicates named `__pre-`,
// translate_axiomatise.cpp), `when` and `forall` effects kept as conditional effects.
// Anything else is refused by translate() with a grammar::ParseError "not supported:
// <construct>" located at the node.
//
//   LiftedTask task = translate(domain_ast, problem_ast);
//   GroundingResult grounded = ground(task);        // relaxed-reachability grounding
//   if (grounded.task) search(*grounded.task, ...);  // none: the goal is unreachable
//
// An object of a subtype is an object of every ancestor type; every object is an `object`.
//
// Exceptions: translate(), instance_cost() and ground() (costs are read while grounding) throw
//  grammar::ParseError, located.

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "lookahead/grammar/ast.hpp"
#include "lookahead/grammar/source_location.hpp"
#include "lookahead/planner/ground_task.hpp"

namespace lookahead::planner {

struct GroundingStatistics {
  std::size_t lifted_actions = 0;
  std::size_t reachable_atoms = 0;  // before removing static facts
  std::size_t fluent_facts = 0;
  std::size_t operators = 0;
  bool goal_relaxed_reachable = true;  // false: unsolvable without search
  double translate_seconds = 0.0;
  double ground_seconds = 0.0;
};

using TypeId = std::uint32_t;
using FunctionId = std::uint32_t;  // ObjectId, PredicateId, SchemaId: ground_task.hpp

struct LiftedType {
  std::string name;
  std::vector<TypeId> parents;
  std::vector<ObjectId> objects;  // sorted; objects of this type and of all its subtypes
};

struct LiftedObject {
  std::string name;
  std::vector<TypeId> types;  // sorted: declared types and all their ancestors, `object` too
  bool is_constant = false;   // declared in the domain's :constants
};

struct LiftedPredicate {
  std::string name;
  std::size_t arity = 0;
  // Occurs in some effect or is derived; otherwise static (evaluated when grounding).
  bool fluent = false;
  bool derived = false;       // defined by axioms (`:derived`), never by effects or the init
  std::uint32_t stratum = 0;  // derived only: its layer under the stratified semantics
};

struct LiftedFunction {
  std::string name;
  std::size_t arity = 0;
};

// A schema parameter (Variable, index into the schema's parameters) or an object.
struct LiftedTerm {
  enum class Kind : std::uint8_t { Variable, Object };
  Kind kind = Kind::Object;
  std::uint32_t index = 0;
  bool operator==(const LiftedTerm&) const = default;
};

struct LiftedAtom {
  PredicateId predicate = 0;
  std::vector<LiftedTerm> arguments;
  grammar::SourceLocation location;
};

// A conjunction of literals.
struct LiftedCondition {
  std::vector<LiftedAtom> positive;
  std::vector<LiftedAtom> negative;
  std::vector<std::pair<LiftedTerm, LiftedTerm>> equal;
  std::vector<std::pair<LiftedTerm, LiftedTerm>> not_equal;
};

// (f t1 .. tn) inside `(increase (total-cost) (f t1 .. tn))`.
struct LiftedFunctionTerm {
  FunctionId function = 0;
  std::vector<LiftedTerm> arguments;
  grammar::SourceLocation location;
};

struct LiftedParameter {
  std::string name;               // without '?'
  std::vector<TypeId> types;      // `either` gives several; empty never (object instead)
  std::vector<ObjectId> objects;  // sorted union of the objects of `types`
};

// A conditional effect: for every binding of `variables` under which `condition` holds in
// the state the action is applied in, the adds and deletes. Its terms use a binding space of
// its own: indices below the schema's arity are the action's parameters, index arity + k is
// variables[k] (from `forall` effects and existentials of the condition).
struct LiftedConditionalEffect {
  std::vector<LiftedParameter> variables;
  LiftedCondition condition;
  std::vector<LiftedAtom> add_effects;
  std::vector<LiftedAtom> delete_effects;
};

// Several schemas may share a name (one per disjunct of a split precondition); plans name
// the action and its first `arity` parameters, the rest are existential variables.
struct LiftedSchema {
  std::string name;
  std::vector<LiftedParameter> parameters;
  std::size_t arity = 0;  // the action's own parameters: parameters[0, arity)
  LiftedCondition precondition;
  std::vector<LiftedAtom> add_effects;
  std::vector<LiftedAtom> delete_effects;
  std::vector<LiftedConditionalEffect> conditional_effects;
  // Made for one disjunct of a disjunctive goal (named "__goal", arity 0): adds the goal
  // atom (__goal) that replaces the goal, costs 0 and is left out of plans.
  bool goal_schema = false;
  Cost constant_cost = 0;                       // sum of the numeric increases
  std::vector<LiftedFunctionTerm> cost_terms;   // summed with constant_cost
  grammar::SourceLocation location;
};

// A PDDL 2.2 axiom after normalisation: for every binding of `parameters` under which `body`
// holds, the head `(predicate ?0 .. ?arity-1)` is derived. parameters[0, arity) are the head's
// variables, the rest existential variables of the body. A body whose DNF has several
// disjuncts gives one axiom per disjunct. Negative literals of derived predicates are
// negation by failure: true unless derived, and always of a strictly lower stratum.
struct LiftedAxiom {
  PredicateId predicate = 0;
  std::vector<LiftedParameter> parameters;
  std::size_t arity = 0;
  LiftedCondition body;
  std::uint32_t stratum = 0;  // the head predicate's
  grammar::SourceLocation location;
};

struct NumericValue {
  double value = 0.0;
  grammar::SourceLocation location;
};

struct LiftedTask {
  std::string domain_name;
  std::string problem_name;
  std::vector<LiftedType> types;  // types[0] is `object`
  std::vector<LiftedObject> objects;
  std::vector<LiftedPredicate> predicates;
  std::vector<LiftedFunction> functions;
  std::vector<LiftedSchema> schemas;
  std::vector<LiftedAxiom> axioms;  // sorted by stratum
  std::vector<GroundAtom> init;  // sorted, unique
  std::map<std::pair<FunctionId, std::vector<ObjectId>>, NumericValue> numeric_init;
  LiftedCondition goal;          // no variables
  bool has_action_costs = false;  // (:metric minimize (total-cost))

  // Lookups by (lower case) name; nullopt-like sentinel: returns size() when absent.
  std::size_t find_type(const std::string& name) const;
  std::size_t find_object(const std::string& name) const;
  std::size_t find_predicate(const std::string& name) const;
  std::size_t find_schema(const std::string& name) const;
};

// Translates a checked domain and problem. Throws grammar::ParseError with a located
// Diagnostic for unsupported constructs ("not supported: or") and for inconsistencies a
// hand-built AST may contain (undefined names, wrong arity).
LiftedTask translate(const grammar::ast::Domain& domain, const grammar::ast::Problem& problem);

// "(pred a b)" and "schema a b".
std::string atom_name(const LiftedTask& task, const GroundAtom& atom);

// The cost of a schema instance; throws ParseError when a cost function has no value in
// the init or the value is not a non-negative integer. 1 for every action when the task has
// no action costs.
Cost instance_cost(const LiftedTask& task, const LiftedSchema& schema,
                   std::span<const ObjectId> arguments);

// What grounding gives, by value: the task, unless the goal is unreachable in the delete
// relaxation (then there is nothing to search and the task is unsolvable), and statistics.
struct GroundingResult {
  std::optional<GroundTask> task;      // none when !goal_relaxed_reachable
  bool goal_relaxed_reachable = true;
  GroundingStatistics statistics;
};

// Grounding by relaxed reachability (see grounder.cpp).
GroundingResult ground(const LiftedTask& task);

}  // namespace lookahead::planner
