// Preconditions too large for disjunctive normal form, made linear with derived predicates, as
// Fast Downward's translator does for complex conditions (Helmert 2009, "Concise finite-domain
// representations for PDDL planning tasks", section 4): a top-level conjunct that is a
// disjunction (or, imply, exists, a negated conjunction) becomes `(__pre-k ?free ..)` with one
// rule whose body is the conjunct, which normalises to one rule per disjunct; a universal
// conjunct (forall (?y) phi) becomes `(not (__pre-k ?free ..))` with the rule body
// (exists (?y) (not phi)), whose existentials are rule parameters. Each is linear in the size
// of the conjunct where the DNF of the whole precondition is exponential (a forall over n
// objects of a two-way disjunction has 2^n disjuncts).

#include <algorithm>
#include <set>

#include "translate_context.hpp"

namespace lookahead::planner::translation {

namespace {

using Kind = ast::Condition::Kind;

// The variables of `condition` not bound inside it.
void free_variables(const ast::Condition& condition, std::set<std::string>& bound,
                    std::set<std::string>& out) {
  if (condition.kind == Kind::Atom || condition.kind == Kind::Equals) {
    for (const auto& term : condition.atom.arguments) {
      if (term.kind == ast::Term::Kind::Variable && !bound.count(term.name)) out.insert(term.name);
    }
    return;
  }
  std::vector<std::string> added;
  for (const auto& variable : condition.variables) {
    if (bound.insert(variable.name).second) added.push_back(variable.name);
  }
  for (const auto& child : condition.children) free_variables(child, bound, out);
  for (const auto& name : added) bound.erase(name);
}

bool literal(const ast::Condition& c) {
  if (c.kind == Kind::Atom || c.kind == Kind::Equals || c.kind == Kind::Empty) return true;
  return c.kind == Kind::Not && c.children.size() == 1 &&
         (c.children[0].kind == Kind::Atom || c.children[0].kind == Kind::Equals);
}

// The top-level conjuncts, nested conjunctions flattened.
void conjuncts(const ast::Condition& c, std::vector<const ast::Condition*>& out) {
  if (c.kind != Kind::And) {
    out.push_back(&c);
    return;
  }
  for (const auto& child : c.children) conjuncts(child, out);
}

ast::Condition make(Kind kind, std::vector<ast::Condition> children,
                    const grammar::SourceLocation& location) {
  ast::Condition c;
  c.kind = kind;
  c.children = std::move(children);
  c.location = location;
  return c;
}

// A new derived predicate over the action parameters free in `conjunct`, defined by `body`;
// returns its atom.
ast::Condition derived_atom(const ast::Action& action, const ast::Condition& conjunct,
                            ast::Condition body, Context& context) {
  std::set<std::string> bound, free;
  free_variables(conjunct, bound, free);
  ast::Axiom axiom;
  axiom.predicate = "__pre-" + std::to_string(context.generated_axioms.size()) + "-" + action.name;
  axiom.location = conjunct.location;
  axiom.body = std::move(body);
  ast::Condition atom;
  atom.kind = Kind::Atom;
  atom.location = conjunct.location;
  atom.atom = ast::Atom{axiom.predicate, {}, conjunct.location};
  for (const auto& parameter : action.parameters) {
    if (!free.count(parameter.name)) continue;
    axiom.parameters.push_back(parameter);
    atom.atom.arguments.push_back(ast::Term{ast::Term::Kind::Variable, parameter.name,
                                            parameter.location});
  }
  const auto id = static_cast<PredicateId>(context.task.predicates.size());
  context.task.predicates.push_back(
      LiftedPredicate{axiom.predicate, axiom.parameters.size(), true, true, 0});
  context.predicate_ids.emplace(axiom.predicate, id);
  context.generated_axioms.push_back(std::move(axiom));
  return atom;
}

}  // namespace

ast::Condition axiomatise_precondition(const ast::Action& action, Context& context) {
  std::vector<const ast::Condition*> parts;
  conjuncts(action.precondition, parts);
  std::vector<ast::Condition> kept;
  for (const ast::Condition* part : parts) {
    if (literal(*part)) {
      kept.push_back(*part);
    } else if (part->kind == Kind::Forall) {
      ast::Condition exists = *part;
      exists.kind = Kind::Exists;
      exists.children = {make(Kind::Not, {part->children.at(0)}, part->location)};
      kept.push_back(make(Kind::Not, {derived_atom(action, *part, std::move(exists), context)},
                          part->location));
    } else {
      kept.push_back(derived_atom(action, *part, *part, context));
    }
  }
  return make(Kind::And, std::move(kept), action.precondition.location);
}

}  // namespace lookahead::planner::translation
