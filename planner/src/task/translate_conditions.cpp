// Helpers for normalised conditions: quantified variables and their scope, the renumbering
// of a disjunct's variables, and goals.

#include <algorithm>

#include "translate_context.hpp"

namespace lookahead::planner::translation {

LiftedParameter typed_variable(const ast::TypedName& variable, Context& context) {
  LiftedParameter parameter;
  parameter.name = variable.name;
  parameter.types = resolve_types(variable.types, variable.location, context);
  parameter.objects = objects_of(parameter.types, context);
  return parameter;
}

void ScopeBinding::bind(const std::string& name, LiftedTerm term) {
  auto it = context_.scope.find(name);
  hidden_.emplace_back(name, it == context_.scope.end() ? std::nullopt
                                                         : std::optional<LiftedTerm>(it->second));
  context_.scope[name] = term;
}

ScopeBinding::~ScopeBinding() {
  for (auto it = hidden_.rbegin(); it != hidden_.rend(); ++it) {
    if (it->second) {
      context_.scope[it->first] = *it->second;
    } else {
      context_.scope.erase(it->first);
    }
  }
}

namespace {

template <class Fn>
void for_each_term(LiftedCondition& condition, std::vector<std::vector<LiftedAtom>*>& atoms,
                   Fn&& fn) {
  for (auto* list : {&condition.positive, &condition.negative}) {
    for (auto& atom : *list) std::for_each(atom.arguments.begin(), atom.arguments.end(), fn);
  }
  for (auto* list : {&condition.equal, &condition.not_equal}) {
    for (auto& [a, b] : *list) {
      fn(a);
      fn(b);
    }
  }
  for (auto* list : atoms) {
    for (auto& atom : *list) std::for_each(atom.arguments.begin(), atom.arguments.end(), fn);
  }
}

}  // namespace

std::vector<LiftedParameter> compact_variables(LiftedCondition& condition,
                                               std::vector<std::vector<LiftedAtom>*> atoms,
                                               std::uint32_t base,
                                               const std::vector<LiftedParameter>& all) {
  std::vector<std::uint32_t> renumbered(all.size(), UINT32_MAX);
  std::vector<LiftedParameter> used;
  for_each_term(condition, atoms, [&](LiftedTerm& term) {
    if (term.kind != LiftedTerm::Kind::Variable || term.index < base) return;
    std::uint32_t& index = renumbered[term.index - base];
    if (index == UINT32_MAX) {
      index = base + static_cast<std::uint32_t>(used.size());
      used.push_back(all[term.index - base]);
    }
    term.index = index;
  });
  return used;
}

namespace {

// A disjunctive goal becomes the atom (__goal) and one zero-cost schema per disjunct that
// adds it (Helmert 2009: a goal axiom; here an action, left out of plans).
LiftedCondition compile_goal(Dnf dnf, const grammar::SourceLocation& location, Context& context) {
  auto& task = context.task;
  const auto predicate = static_cast<PredicateId>(task.predicates.size());
  task.predicates.push_back(LiftedPredicate{"__goal", 0, true, false, 0});
  const LiftedAtom reached{predicate, {}, location};
  for (auto& disjunct : dnf) {
    LiftedSchema schema;
    schema.name = "__goal";
    schema.location = location;
    schema.precondition = std::move(disjunct);
    schema.add_effects.push_back(reached);
    schema.goal_schema = true;
    task.schemas.push_back(std::move(schema));
  }
  LiftedCondition goal;
  goal.positive.push_back(reached);
  return goal;
}

}  // namespace

LiftedCondition translate_goal(const ast::Condition& goal, Context& context) {
  context.variables = nullptr;
  Dnf dnf;
  try {
    dnf = normalise(goal, false, context);
  } catch (const DisjunctionTooLarge&) {
    // Made linear with derived predicates, as a precondition of an action without parameters.
    ast::Action holder;
    holder.name = "goal";
    holder.precondition = goal;
    holder.location = goal.location;
    const std::size_t first = context.generated_axioms.size();
    const ast::Condition linear = axiomatise_precondition(holder, context);
    translate_generated_axioms(first, context);
    dnf = normalise(linear, false, context);
  }
  if (dnf.empty()) {
    // Never true: kept as (not (= o o)), which grounding finds unreachable.
    if (context.task.objects.empty()) unsupported(goal.location, "goal that can never hold");
    const LiftedTerm object{LiftedTerm::Kind::Object, 0};
    LiftedCondition never;
    never.not_equal.emplace_back(object, object);
    return never;
  }
  if (dnf.size() > 1) return compile_goal(std::move(dnf), goal.location, context);
  return std::move(dnf[0]);
}

}  // namespace lookahead::planner::translation
