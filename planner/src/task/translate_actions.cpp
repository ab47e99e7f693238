// Action schemas: typed parameters (with their candidate objects), precondition, effects. A
// precondition is normalised to DNF and each disjunct becomes a schema of its own, with the
// existential variables it uses as extra parameters after the action's. One whose DNF would
// exceed kMaxDisjuncts is first made linear with derived predicates (translate_axiomatise.cpp).

#include <unordered_set>

#include "translate_context.hpp"

namespace lookahead::planner::translation {

namespace {

void mark_fluent(const std::vector<LiftedAtom>& atoms, LiftedTask& task) {
  for (const auto& atom : atoms) task.predicates[atom.predicate].fluent = true;
}

// The action's name, parameters (bound in the scope), effects and cost.
LiftedSchema translate_head(const ast::Action& action, Context& context) {
  LiftedSchema schema;
  schema.name = action.name;
  schema.location = action.location;
  context.scope.clear();
  for (const auto& parameter : action.parameters) {
    if (context.scope.count(parameter.name)) {
      fail(parameter.location, "parameter '?" + parameter.name + "' declared twice");
    }
    const auto index = static_cast<std::uint32_t>(schema.parameters.size());
    context.scope.emplace(parameter.name, LiftedTerm{LiftedTerm::Kind::Variable, index});
    schema.parameters.push_back(typed_variable(parameter, context));
  }
  schema.arity = schema.parameters.size();
  translate_effects(action.effect, context, schema);
  mark_fluent(schema.add_effects, context.task);
  mark_fluent(schema.delete_effects, context.task);
  for (const auto& effect : schema.conditional_effects) {
    mark_fluent(effect.add_effects, context.task);
    mark_fluent(effect.delete_effects, context.task);
  }
  return schema;
}

}  // namespace

void translate_actions(const ast::Domain& domain, Context& context) {
  auto& task = context.task;
  std::unordered_set<std::string> names;
  for (const auto& action : domain.actions) {
    if (!names.insert(action.name).second) {
      fail(action.location, "action '" + action.name + "' defined twice");
    }
    const LiftedSchema head = translate_head(action, context);
    std::vector<LiftedParameter> existentials;
    context.variables = &existentials;
    context.variable_base = static_cast<std::uint32_t>(head.arity);
    Dnf precondition;
    try {
      precondition = normalise(action.precondition, false, context);
    } catch (const DisjunctionTooLarge&) {
      existentials.clear();  // exponential as DNF: linear with derived predicates
      precondition = normalise(axiomatise_precondition(action, context), false, context);
    }
    context.variables = nullptr;
    for (auto& conjunct : precondition) {
      LiftedSchema schema = head;
      const auto used = compact_variables(conjunct, {}, context.variable_base, existentials);
      schema.parameters.insert(schema.parameters.end(), used.begin(), used.end());
      schema.precondition = std::move(conjunct);
      task.schemas.push_back(std::move(schema));
    }
  }
  context.scope.clear();
}

}  // namespace lookahead::planner::translation
