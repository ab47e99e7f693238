#pragma once
// Shared state of the AST -> LiftedTask translation: the task being built, name lookups
// and the variable scope of the schema being translated. Each translate_*.cpp handles one
// area (types, predicates, conditions, effects, actions, problem).

#include <string>
#include <unordered_map>
#include <vector>

#include "lookahead/grammar/ast.hpp"
#include "lookahead/grammar/diagnostics.hpp"
#include "lookahead/planner/lifted_task.hpp"

namespace lookahead::planner::translation {

namespace ast = grammar::ast;

struct Context {
  LiftedTask task;
  std::unordered_map<std::string, TypeId> type_ids;
  std::unordered_map<std::string, ObjectId> object_ids;
  std::unordered_map<std::string, PredicateId> predicate_ids;
  std::unordered_map<std::string, FunctionId> function_ids;
  // Variables of the schema being translated (name -> parameter index); empty for goals.
  std::unordered_map<std::string, std::uint32_t> scope;
};

// Throws a ParseError with one Semantic error at `location`.
[[noreturn]] void fail(const grammar::SourceLocation& location, const std::string& message);
// An Unsupported error "not supported: <construct>".
[[noreturn]] void unsupported(const grammar::SourceLocation& location, const std::string& construct);

// translate_types.cpp
void translate_types(const ast::Domain& domain, Context& context);
void translate_objects(const std::vector<ast::TypedName>& objects, bool constants,
                       Context& context);
void finish_type_members(Context& context);  // fills LiftedType::objects
std::vector<TypeId> resolve_types(const std::vector<std::string>& names,
                                  const grammar::SourceLocation& location, Context& context);
std::vector<ObjectId> objects_of(const std::vector<TypeId>& types, const Context& context);

// translate_predicates.cpp
void translate_predicates(const ast::Domain& domain, Context& context);
LiftedTerm translate_term(const ast::Term& term, Context& context);
LiftedAtom translate_atom(const ast::Atom& atom, Context& context);
GroundAtom translate_ground_atom(const ast::Atom& atom, Context& context);
LiftedFunctionTerm translate_function_term(const ast::Atom& term, Context& context);

// translate_conditions.cpp
void translate_condition(const ast::Condition& condition, bool negated, Context& context,
                         LiftedCondition& out);

// translate_effects.cpp
void translate_effect(const ast::Effect& effect, Context& context, LiftedSchema& schema);

// translate_actions.cpp
void translate_actions(const ast::Domain& domain, Context& context);

// translate_problem.cpp
void translate_init_goal_metric(const ast::Problem& problem, Context& context);

}  // namespace lookahead::planner::translation
