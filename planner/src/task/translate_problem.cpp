// The problem side (objects, init, goal, metric) and the translate() entry point.

#include <algorithm>
#include <cmath>
#include <string>

#include "translate_context.hpp"

namespace lookahead::planner {

namespace translation {

namespace {

std::string format_number(double value) {
  std::string text = std::to_string(value);
  text.erase(text.find_last_not_of('0') + 1);
  if (!text.empty() && text.back() == '.') text.pop_back();
  return text;
}

}  // namespace

void translate_init_goal_metric(const ast::Problem& problem, Context& context) {
  auto& task = context.task;
  context.scope.clear();
  for (const auto& element : problem.init) {
    if (element.kind == ast::InitElement::Kind::Atom) {
      if (element.atom.predicate == "=") unsupported(element.location, "equality in init");
      task.init.push_back(translate_ground_atom(element.atom, context));
      if (task.predicates[task.init.back().predicate].derived) {
        fail(element.location, "derived predicate '" + element.atom.predicate +
                                   "' cannot appear in the initial state (:init)");
      }
      continue;
    }
    const LiftedFunctionTerm term = translate_function_term(element.atom, context);
    std::vector<ObjectId> arguments;
    for (const auto& argument : term.arguments) arguments.push_back(argument.index);
    // A function has one initial value: a second, different one is a mistake in the file
    // (taking either silently would change plan costs).
    auto [it, inserted] = task.numeric_init.try_emplace(
        {term.function, std::move(arguments)}, NumericValue{element.value, element.location});
    if (!inserted && it->second.value != element.value) {
      std::string name = "(" + task.functions[term.function].name;
      for (ObjectId o : it->first.second) name += " " + task.objects[o].name;
      const auto& first = it->second;
      translation::fail(element.location, "two initial values for " + name +
                                              "): " + format_number(first.value) + " (at " +
                                              std::to_string(first.location.line) + ":" +
                                              std::to_string(first.location.column) + ") and " +
                                              format_number(element.value));
    }
  }
  std::sort(task.init.begin(), task.init.end());
  task.init.erase(std::unique(task.init.begin(), task.init.end()), task.init.end());

  task.goal = translate_goal(problem.goal, context);

  if (problem.metric.size() > 1) unsupported(problem.metric[1].location, "several metrics");
  for (const auto& metric : problem.metric) {
    if (metric.direction == ast::Metric::Direction::Maximize) {
      unsupported(metric.location, "maximize");
    }
    const auto& expression = metric.expression;
    if (expression.kind != ast::NumericExpression::Kind::Function ||
        expression.function.predicate != "total-cost" || !expression.function.arguments.empty()) {
      unsupported(metric.location, "metric other than (total-cost)");
    }
    task.has_action_costs = true;
  }
}

}  // namespace translation

LiftedTask translate(const grammar::ast::Domain& domain, const grammar::ast::Problem& problem) {
  translation::Context context;
  context.task.domain_name = domain.name;
  context.task.problem_name = problem.name;
  translation::translate_types(domain, context);
  translation::translate_objects(domain.constants, true, context);
  translation::translate_objects(problem.objects, false, context);
  translation::finish_type_members(context);
  translation::translate_predicates(domain, context);
  translation::translate_actions(domain, context);
  translation::translate_axioms(domain, context);
  translation::translate_init_goal_metric(problem, context);
  return std::move(context.task);
}

namespace {

template <typename T>
std::size_t find_by_name(const std::vector<T>& items, const std::string& name) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].name == name) return i;
  }
  return items.size();
}

}  // namespace

std::size_t LiftedTask::find_type(const std::string& name) const { return find_by_name(types, name); }
std::size_t LiftedTask::find_object(const std::string& name) const {
  return find_by_name(objects, name);
}
std::size_t LiftedTask::find_predicate(const std::string& name) const {
  return find_by_name(predicates, name);
}
std::size_t LiftedTask::find_schema(const std::string& name) const {
  return find_by_name(schemas, name);
}

std::string atom_name(const LiftedTask& task, const GroundAtom& atom) {
  std::string name = "(" + task.predicates[atom.predicate].name;
  for (ObjectId o : atom.arguments) {
    name += ' ';
    name += task.objects[o].name;
  }
  name += ')';
  return name;
}

Cost instance_cost(const LiftedTask& task, const LiftedSchema& schema,
                   std::span<const ObjectId> arguments) {
  if (schema.goal_schema) return 0;
  if (!task.has_action_costs) return 1;
  Cost cost = schema.constant_cost;
  std::vector<ObjectId> key;
  for (const auto& term : schema.cost_terms) {
    key.clear();
    for (const auto& argument : term.arguments) {
      key.push_back(argument.kind == LiftedTerm::Kind::Variable ? arguments[argument.index]
                                                                : argument.index);
    }
    auto it = task.numeric_init.find({term.function, key});
    if (it == task.numeric_init.end()) {
      std::string name = "(" + task.functions[term.function].name;
      for (ObjectId o : key) name += " " + task.objects[o].name;
      translation::fail(term.location, "no initial value for " + name + ")");
    }
    const double value = it->second.value;
    if (!(value >= 0) || std::floor(value) != value || value > 1e15) {
      translation::fail(it->second.location, "action cost must be a non-negative integer");
    }
    cost += static_cast<Cost>(value);
  }
  return cost;
}

}  // namespace lookahead::planner
