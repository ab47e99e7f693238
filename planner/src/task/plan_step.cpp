// Plan steps and named atoms from a ground task's ids.

#include "lookahead/planner/plan_step.hpp"

namespace lookahead::planner {

PlanStep plan_step(const GroundTask& task, OperatorId id) {
  const GroundOperator& op = task.operators.at(id);
  if (task.symbols.schemas.empty()) return PlanStep{op.name, {}};
  PlanStep step;
  step.name = task.symbols.schemas.at(op.schema);
  step.arguments.reserve(op.arguments.size());
  for (ObjectId object : op.arguments) step.arguments.push_back(task.symbols.objects.at(object));
  return step;
}

std::vector<PlanStep> plan_steps(const GroundTask& task, const std::vector<OperatorId>& plan) {
  std::vector<PlanStep> steps;
  steps.reserve(plan.size());
  for (OperatorId id : plan)
    if (!task.operators.at(id).reaches_goal) steps.push_back(plan_step(task, id));
  return steps;
}

NamedAtom named_atom(const GroundTask& task, FactId fact) {
  const GroundAtom& atom = task.fact_atoms.at(fact);
  NamedAtom named;
  named.predicate = task.symbols.predicates.at(atom.predicate);
  named.arguments.reserve(atom.arguments.size());
  for (ObjectId object : atom.arguments) named.arguments.push_back(task.symbols.objects.at(object));
  return named;
}

}  // namespace lookahead::planner
