// Plan validation on the PDDL semantics, independent of normalisation and grounding: each
// step's action is bound to the step's objects, checked for arity and types, its
// precondition evaluated on the current set of atoms (static ones included, quantifiers over
// the typed objects), its effects (`when` and `forall` included) collected in that state,
// then the deletes and the adds applied in that order. Derived atoms are evaluated on each
// state from the domain's rules (derived_atoms.hpp) before conditions are read.

#include <algorithm>
#include <set>

#include "derived_atoms.hpp"
#include "formula_evaluator.hpp"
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


// The action named `name` in the domain, or null.
const grammar::ast::Action* find_action(const grammar::ast::Domain& domain, const std::string& name) {
  for (const auto& action : domain.actions) {
    if (action.name == name) return &action;
  }
  return nullptr;
}

// Why the precondition is false: its first false literal when the action is one schema
// without existential variables, else the whole precondition.
std::string unmet_precondition(const LiftedTask& task, const std::string& name,
                               const std::vector<ObjectId>& arguments,
                               const std::set<GroundAtom>& state) {
  std::size_t count = 0;
  const LiftedSchema* only = nullptr;
  for (const auto& schema : task.schemas) {
    if (schema.name != name) continue;
    ++count;
    only = &schema;
  }
  // Atoms of derived predicates made from the precondition (`__pre-`) are not in the state.
  auto generated = [&](const std::vector<LiftedAtom>& atoms) {
    return std::any_of(atoms.begin(), atoms.end(), [&](const LiftedAtom& atom) {
      return task.predicates[atom.predicate].name.rfind("__pre-", 0) == 0;
    });
  };
  if (count == 1 && only->parameters.size() == only->arity &&
      !generated(only->precondition.positive) && !generated(only->precondition.negative)) {
    const std::string unmet = first_false(task, only->precondition, arguments, state);
    if (!unmet.empty()) return "precondition " + unmet + " is false";
  }
  return "precondition is false";
}

// Binds the action's parameters to the step's objects; why they do not fit, or empty.
std::string bind_arguments(const LiftedTask& task, const validation::FormulaEvaluator& evaluator,
                           const grammar::ast::Action& action, const PlanStep& step,
                           validation::Bindings& bindings, std::vector<ObjectId>& arguments) {
  for (std::size_t k = 0; k < step.arguments.size(); ++k) {
    const auto& parameter = action.parameters[k];
    const std::size_t object = task.find_object(step.arguments[k]);
    if (object == task.objects.size()) return "unknown object '" + step.arguments[k] + "'";
    const auto allowed = evaluator.objects_of(parameter.types);
    if (!std::binary_search(allowed.begin(), allowed.end(), static_cast<ObjectId>(object))) {
      std::string types;
      for (const auto& type : parameter.types) types += (types.empty() ? "" : " or ") + type;
      return "argument '" + step.arguments[k] + "' of ?" + parameter.name + " is not of type " +
             types;
    }
    arguments.push_back(static_cast<ObjectId>(object));
    bindings[parameter.name] = static_cast<ObjectId>(object);
  }
  return {};
}

}  // namespace

ValidationResult validate(const PlanningProblem& problem, const std::vector<PlanStep>& plan) {
  const LiftedTask task = translate(problem.domain, problem.problem);
  ValidationResult result;
  std::set<GroundAtom> state(task.init.begin(), task.init.end());
  const validation::FormulaEvaluator evaluator(task, state);
  const validation::DerivedAtoms derived(task, problem.domain, evaluator);
  auto fail_step = [&](std::size_t index, const std::string& message) {
    result.valid = false;
    result.failed_step = index;
    result.message = step_label(index, plan[index]) + ": " + message;
    return result;
  };
  for (std::size_t index = 0; index < plan.size(); ++index) {
    const PlanStep& step = plan[index];
    const grammar::ast::Action* action = find_action(problem.domain, step.name);
    if (!action) return fail_step(index, "unknown action '" + step.name + "'");
    if (step.arguments.size() != action->parameters.size()) {
      return fail_step(index, "action '" + action->name + "' takes " +
                                  std::to_string(action->parameters.size()) + " arguments, got " +
                                  std::to_string(step.arguments.size()));
    }
    validation::Bindings bindings;
    std::vector<ObjectId> arguments;
    const std::string wrong = bind_arguments(task, evaluator, *action, step, bindings, arguments);
    if (!wrong.empty()) return fail_step(index, wrong);
    derived.add(state);  // conditions read derived atoms; effects never change them
    if (!evaluator.holds(action->precondition, bindings)) {
      return fail_step(index, unmet_precondition(task, action->name, arguments, state));
    }
    // No schema: the precondition normalised to false, whatever the evaluation said.
    const std::size_t schema = task.find_schema(action->name);
    if (schema == task.schemas.size()) return fail_step(index, "precondition is false");
    std::vector<GroundAtom> adds, deletes;
    evaluator.collect(action->effect, bindings, adds, deletes);
    derived.remove(state);
    for (const auto& atom : deletes) state.erase(atom);
    state.insert(adds.begin(), adds.end());
    result.cost += instance_cost(task, task.schemas[schema], arguments);
  }
  derived.add(state);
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
  // A disjunctive goal compiled into (__goal), or one made linear with derived predicates
  // (__pre-..): the goal formula decides alone.
  auto generated = [&](const LiftedAtom& atom) {
    return task.predicates[atom.predicate].name.rfind("__pre-", 0) == 0;
  };
  const bool compiled =
      std::any_of(task.schemas.begin(), task.schemas.end(),
                  [](const LiftedSchema& s) { return s.goal_schema; }) ||
      std::any_of(task.goal.positive.begin(), task.goal.positive.end(), generated) ||
      std::any_of(task.goal.negative.begin(), task.goal.negative.end(), generated);
  validation::Bindings no_bindings;
  const bool holds = evaluator.holds(problem.problem.goal, no_bindings);
  if (compiled) result.unmet_goals.clear();
  if (result.unmet_goals.empty() && !holds) result.unmet_goals.push_back("(the goal formula)");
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
