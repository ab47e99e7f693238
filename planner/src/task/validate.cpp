// Plan validation on the lifted semantics, independent of the grounder: each step's schema
// is instantiated with the step's objects, checked for arity and types, its precondition
// evaluated on the current set of atoms (static ones included), then deletes and adds are
// applied in that order.

#include <algorithm>
#include <set>

#include "lookahead/planner/lifted_task.hpp"
#include "lookahead/planner/planner.hpp"

namespace lookahead::planner {

namespace {

std::string step_label(std::size_t index, const PlanStep& step) {
  std::string label = "step " + std::to_string(index + 1) + " (" + step.name;
  for (const auto& argument : step.arguments) label += " " + argument;
  return label + ")";
}

GroundAtom instantiate(const LiftedAtom& atom, const std::vector<ObjectId>& arguments) {
  GroundAtom result{atom.predicate, {}};
  for (const auto& term : atom.arguments) {
    result.arguments.push_back(term.kind == LiftedTerm::Kind::Object ? term.index
                                                                      : arguments[term.index]);
  }
  return result;
}

ObjectId resolve(const LiftedTerm& term, const std::vector<ObjectId>& arguments) {
  return term.kind == LiftedTerm::Kind::Object ? term.index : arguments[term.index];
}

// The first literal of `condition` that does not hold, rendered; empty when all hold.
std::string first_false(const LiftedTask& task, const LiftedCondition& condition,
                        const std::vector<ObjectId>& arguments, const std::set<GroundAtom>& state) {
  for (const auto& atom : condition.positive) {
    const GroundAtom ground = instantiate(atom, arguments);
    if (!state.count(ground)) return atom_name(task, ground);
  }
  for (const auto& atom : condition.negative) {
    const GroundAtom ground = instantiate(atom, arguments);
    if (state.count(ground)) return "(not " + atom_name(task, ground) + ")";
  }
  for (const auto& [a, b] : condition.equal) {
    const ObjectId x = resolve(a, arguments), y = resolve(b, arguments);
    if (x != y) return "(= " + task.objects[x].name + " " + task.objects[y].name + ")";
  }
  for (const auto& [a, b] : condition.not_equal) {
    const ObjectId x = resolve(a, arguments), y = resolve(b, arguments);
    if (x == y) return "(not (= " + task.objects[x].name + " " + task.objects[y].name + "))";
  }
  return {};
}

}  // namespace

ValidationResult validate(const PlanningProblem& problem, const std::vector<PlanStep>& plan) {
  const LiftedTask task = translate(problem.domain, problem.problem);
  ValidationResult result;
  std::set<GroundAtom> state(task.init.begin(), task.init.end());
  auto fail_step = [&](std::size_t index, const std::string& message) {
    result.valid = false;
    result.failed_step = index;
    result.message = step_label(index, plan[index]) + ": " + message;
    return result;
  };
  for (std::size_t index = 0; index < plan.size(); ++index) {
    const PlanStep& step = plan[index];
    const std::size_t schema_index = task.find_schema(step.name);
    if (schema_index == task.schemas.size()) {
      return fail_step(index, "unknown action '" + step.name + "'");
    }
    const LiftedSchema& schema = task.schemas[schema_index];
    if (step.arguments.size() != schema.parameters.size()) {
      return fail_step(index, "action '" + schema.name + "' takes " +
                                  std::to_string(schema.parameters.size()) + " arguments, got " +
                                  std::to_string(step.arguments.size()));
    }
    std::vector<ObjectId> arguments;
    for (std::size_t k = 0; k < step.arguments.size(); ++k) {
      const std::size_t object = task.find_object(step.arguments[k]);
      if (object == task.objects.size()) {
        return fail_step(index, "unknown object '" + step.arguments[k] + "'");
      }
      const auto& allowed = schema.parameters[k].objects;
      if (!std::binary_search(allowed.begin(), allowed.end(), static_cast<ObjectId>(object))) {
        std::string types;
        for (TypeId t : schema.parameters[k].types) {
          types += (types.empty() ? "" : " or ") + task.types[t].name;
        }
        return fail_step(index, "argument '" + step.arguments[k] + "' of ?" +
                                    schema.parameters[k].name + " is not of type " + types);
      }
      arguments.push_back(static_cast<ObjectId>(object));
    }
    const std::string unmet = first_false(task, schema.precondition, arguments, state);
    if (!unmet.empty()) return fail_step(index, "precondition " + unmet + " is false");
    std::vector<GroundAtom> adds;
    for (const auto& atom : schema.add_effects) adds.push_back(instantiate(atom, arguments));
    for (const auto& atom : schema.delete_effects) state.erase(instantiate(atom, arguments));
    state.insert(adds.begin(), adds.end());
    result.cost += instance_cost(task, schema, arguments);
  }
  const std::vector<ObjectId> none;
  for (const auto& atom : task.goal.positive) {
    const GroundAtom ground = instantiate(atom, none);
    if (!state.count(ground)) result.unmet_goals.push_back(atom_name(task, ground));
  }
  for (const auto& atom : task.goal.negative) {
    const GroundAtom ground = instantiate(atom, none);
    if (state.count(ground)) result.unmet_goals.push_back("(not " + atom_name(task, ground) + ")");
  }
  for (const auto& [a, b] : task.goal.equal) {
    if (a.index != b.index) {
      result.unmet_goals.push_back("(= " + task.objects[a.index].name + " " +
                                   task.objects[b.index].name + ")");
    }
  }
  for (const auto& [a, b] : task.goal.not_equal) {
    if (a.index == b.index) {
      result.unmet_goals.push_back("(not (= " + task.objects[a.index].name + " " +
                                   task.objects[b.index].name + "))");
    }
  }
  if (!result.unmet_goals.empty()) {
    result.valid = false;
    result.message = "goal not satisfied:";
    for (const auto& goal : result.unmet_goals) result.message += " " + goal;
    return result;
  }
  result.valid = true;
  result.message = "plan valid, " + std::to_string(plan.size()) + " steps, cost " +
                   std::to_string(result.cost);
  return result;
}

}  // namespace lookahead::planner
