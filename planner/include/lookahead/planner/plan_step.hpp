#pragma once
// One step of a plan: an action schema's name and its arguments' names, lower case. The one
// type for a ground action across layers: the planner's plans and the executor's actions
// (executor::GroundAction) are both PlanSteps, built from a ground task's ids.
//
// Exceptions: none but std::bad_alloc; plan_step() and the atom lookups expect ids of
//  the task they are given (out-of-range ids are a caller's bug, not checked).

#include <string>
#include <vector>

#include "lookahead/planner/ground_task.hpp"

namespace lookahead::planner {

struct PlanStep {
  std::string name;                    // schema name
  std::vector<std::string> arguments;  // object names
  bool operator==(const PlanStep&) const = default;
};

// The step of operator `id`, from the task's symbols (a task built by hand, without symbols:
// the operator's name alone).
PlanStep plan_step(const GroundTask& task, OperatorId id);

// The steps of a plan of operator ids: operators that only reach a disjunctive goal
// (GroundOperator::reaches_goal) are no steps.
std::vector<PlanStep> plan_steps(const GroundTask& task, const std::vector<OperatorId>& plan);

// The names of fact `fact`'s predicate and objects, from the task's symbols (requires them).
struct NamedAtom {
  std::string predicate;
  std::vector<std::string> arguments;
};
NamedAtom named_atom(const GroundTask& task, FactId fact);

}  // namespace lookahead::planner
