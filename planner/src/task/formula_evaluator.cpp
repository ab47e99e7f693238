#include "formula_evaluator.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>

namespace lookahead::planner::validation {

namespace ast = grammar::ast;

FormulaEvaluator::FormulaEvaluator(const LiftedTask& task, const std::set<GroundAtom>& state)
    : task_(task), state_(state) {
  for (ObjectId o = 0; o < task.objects.size(); ++o) objects_.emplace(task.objects[o].name, o);
  for (PredicateId p = 0; p < task.predicates.size(); ++p) {
    predicates_.emplace(task.predicates[p].name, p);
  }
}

ObjectId FormulaEvaluator::object(const ast::Term& term, const Bindings& bindings) const {
  const auto& names = term.kind == ast::Term::Kind::Variable ? bindings : objects_;
  auto it = names.find(term.name);
  if (it == names.end()) throw std::invalid_argument("unbound term " + term.name);
  return it->second;
}

GroundAtom FormulaEvaluator::atom(const ast::Atom& atom, const Bindings& bindings) const {
  GroundAtom result{predicates_.at(atom.predicate), {}};
  for (const auto& term : atom.arguments) result.arguments.push_back(object(term, bindings));
  return result;
}

std::vector<ObjectId> FormulaEvaluator::objects_of(const std::vector<std::string>& types) const {
  std::vector<ObjectId> result;
  for (const auto& name : types.empty() ? std::vector<std::string>{"object"} : types) {
    const std::size_t t = task_.find_type(name);
    if (t == task_.types.size()) continue;
    result.insert(result.end(), task_.types[t].objects.begin(), task_.types[t].objects.end());
  }
  std::sort(result.begin(), result.end());
  result.erase(std::unique(result.begin(), result.end()), result.end());
  return result;
}

// Calls visit() under every assignment of objects to variables[k ..], restoring `bindings`.
template <class Visit>
void FormulaEvaluator::for_each_assignment(const std::vector<ast::TypedName>& variables,
                                           std::size_t k, Bindings& bindings, Visit& visit) const {
  if (k == variables.size()) {
    visit();
    return;
  }
  const std::string& name = variables[k].name;
  auto it = bindings.find(name);
  const std::optional<ObjectId> hidden =
      it == bindings.end() ? std::nullopt : std::optional<ObjectId>(it->second);
  for (ObjectId o : objects_of(variables[k].types)) {
    bindings[name] = o;
    for_each_assignment(variables, k + 1, bindings, visit);
  }
  if (hidden) {
    bindings[name] = *hidden;
  } else {
    bindings.erase(name);
  }
}

bool FormulaEvaluator::quantified(const ast::Condition& condition, bool universal,
                                  Bindings& bindings) const {
  bool result = universal;
  auto visit = [&] {
    if (result == universal) result = holds(condition.children[0], bindings);
  };
  for_each_assignment(condition.variables, 0, bindings, visit);
  return result;
}

bool FormulaEvaluator::holds(const ast::Condition& condition, Bindings& bindings) const {
  using Kind = ast::Condition::Kind;
  const auto& children = condition.children;
  switch (condition.kind) {
    case Kind::Empty: return true;
    case Kind::And:
      return std::all_of(children.begin(), children.end(),
                         [&](const ast::Condition& c) { return holds(c, bindings); });
    case Kind::Or:
      return std::any_of(children.begin(), children.end(),
                         [&](const ast::Condition& c) { return holds(c, bindings); });
    case Kind::Not: return !holds(children.at(0), bindings);
    case Kind::Imply: return !holds(children.at(0), bindings) || holds(children.at(1), bindings);
    case Kind::Forall: return quantified(condition, true, bindings);
    case Kind::Exists: return quantified(condition, false, bindings);
    case Kind::Atom: return state_.count(atom(condition.atom, bindings)) > 0;
    case Kind::Equals:
      return object(condition.atom.arguments.at(0), bindings) ==
             object(condition.atom.arguments.at(1), bindings);
  }
  return false;
}

void FormulaEvaluator::collect(const ast::Effect& effect, Bindings& bindings,
                               std::vector<GroundAtom>& adds,
                               std::vector<GroundAtom>& deletes) const {
  using Kind = ast::Effect::Kind;
  switch (effect.kind) {
    case Kind::Empty:
    case Kind::Increase:
      return;
    case Kind::And:
      for (const auto& child : effect.children) collect(child, bindings, adds, deletes);
      return;
    case Kind::Add: adds.push_back(atom(effect.atom, bindings)); return;
    case Kind::Delete: deletes.push_back(atom(effect.atom, bindings)); return;
    case Kind::When:
      if (holds(effect.condition.at(0), bindings)) {
        collect(effect.children.at(0), bindings, adds, deletes);
      }
      return;
    case Kind::Forall: {
      auto visit = [&] { collect(effect.children.at(0), bindings, adds, deletes); };
      for_each_assignment(effect.variables, 0, bindings, visit);
      return;
    }
  }
}

}  // namespace lookahead::planner::validation
