// Predicates, functions, and the terms and atoms that use them.

#include "translate_context.hpp"

namespace lookahead::planner::translation {

void fail(const grammar::SourceLocation& location, const std::string& message) {
  throw grammar::ParseError(grammar::DiagnosticKind::Semantic, location, message);
}

void unsupported(const grammar::SourceLocation& location, const std::string& construct) {
  throw grammar::ParseError(grammar::DiagnosticKind::Unsupported, location,
                            "not supported: " + construct);
}

void translate_predicates(const ast::Domain& domain, Context& context) {
  for (const auto& declaration : domain.predicates) {
    if (context.predicate_ids.count(declaration.name)) {
      fail(declaration.location, "predicate '" + declaration.name + "' declared twice");
    }
    for (const auto& parameter : declaration.parameters) {
      resolve_types(parameter.types, parameter.location, context);  // only checks the names
    }
    context.predicate_ids.emplace(declaration.name,
                                  static_cast<PredicateId>(context.task.predicates.size()));
    context.task.predicates.push_back(
        LiftedPredicate{declaration.name, declaration.parameters.size(), false, false, 0});
  }
  for (const auto& declaration : domain.functions) {
    if (context.function_ids.count(declaration.name)) {
      fail(declaration.location, "function '" + declaration.name + "' declared twice");
    }
    if (declaration.result_type != "number") {
      unsupported(declaration.location, "object fluent '" + declaration.name + "'");
    }
    context.function_ids.emplace(declaration.name,
                                 static_cast<FunctionId>(context.task.functions.size()));
    context.task.functions.push_back(
        LiftedFunction{declaration.name, declaration.parameters.size()});
  }
}

LiftedTerm translate_term(const ast::Term& term, Context& context) {
  if (term.kind == ast::Term::Kind::Variable) {
    auto it = context.scope.find(term.name);
    if (it == context.scope.end()) fail(term.location, "undefined variable '?" + term.name + "'");
    return it->second;
  }
  auto it = context.object_ids.find(term.name);
  if (it == context.object_ids.end()) {
    fail(term.location, "undefined object or constant '" + term.name + "'");
  }
  return LiftedTerm{LiftedTerm::Kind::Object, it->second};
}

LiftedAtom translate_atom(const ast::Atom& atom, Context& context) {
  auto it = context.predicate_ids.find(atom.predicate);
  if (it == context.predicate_ids.end()) {
    fail(atom.location, "undefined predicate '" + atom.predicate + "'");
  }
  const auto& predicate = context.task.predicates[it->second];
  if (predicate.arity != atom.arguments.size()) {
    fail(atom.location, "predicate '" + atom.predicate + "' takes " +
                            std::to_string(predicate.arity) + " arguments, got " +
                            std::to_string(atom.arguments.size()));
  }
  LiftedAtom result{it->second, {}, atom.location};
  result.arguments.reserve(atom.arguments.size());
  for (const auto& term : atom.arguments) result.arguments.push_back(translate_term(term, context));
  return result;
}

GroundAtom translate_ground_atom(const ast::Atom& atom, Context& context) {
  const LiftedAtom lifted = translate_atom(atom, context);
  GroundAtom result{lifted.predicate, {}};
  for (const auto& term : lifted.arguments) result.arguments.push_back(term.index);
  return result;
}

LiftedFunctionTerm translate_function_term(const ast::Atom& term, Context& context) {
  auto it = context.function_ids.find(term.predicate);
  if (it == context.function_ids.end()) {
    fail(term.location, "undefined function '" + term.predicate + "'");
  }
  const auto& function = context.task.functions[it->second];
  if (function.arity != term.arguments.size()) {
    fail(term.location, "function '" + term.predicate + "' takes " +
                            std::to_string(function.arity) + " arguments, got " +
                            std::to_string(term.arguments.size()));
  }
  LiftedFunctionTerm result{it->second, {}, term.location};
  for (const auto& argument : term.arguments) {
    result.arguments.push_back(translate_term(argument, context));
  }
  return result;
}

}  // namespace lookahead::planner::translation
