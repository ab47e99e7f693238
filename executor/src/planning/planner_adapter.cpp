#include "lookahead/executor/planning/planner_adapter.hpp"

#include <chrono>
#include <stdexcept>

#include "lookahead/grammar/parser.hpp"
#include "lookahead/planner/planner.hpp"
#include "lookahead/support/stopwatch.hpp"

namespace lookahead::executor {

namespace {

using lookahead::support::seconds_since;

PlanningStatus status_of(const planner::SolveResult& solved) {
  switch (solved.status) {
    case planner::SearchStatus::Solved: return PlanningStatus::solved;
    case planner::SearchStatus::Unsolvable: return PlanningStatus::unsolvable;
    default: return PlanningStatus::gave_up;
  }
}

// Why there is no plan, for people ("" when there is one).
std::string reason_of(const planner::SolveResult& solved, const std::string& configuration) {
  if (solved.unsolvable_by_grounding) {
    return "the goal is unreachable even ignoring delete effects (grounding proved it)";
  }
  switch (solved.status) {
    case planner::SearchStatus::Solved: return "";
    case planner::SearchStatus::Unsolvable:
      return configuration + " proved that no plan exists (" +
             std::to_string(solved.search_statistics.expanded) + " states expanded, " +
             std::to_string(solved.operators) + " operators)";
    default: return configuration + ": " + planner::to_string(solved.status);
  }
}

Atom atom_of(const planner::GroundTask& task, planner::FactId fact) {
  planner::NamedAtom named = planner::named_atom(task, fact);
  return Atom{std::move(named.predicate), std::move(named.arguments)};
}

// The plan's steps with the state after each: the ground operators' add and delete effects
// applied (by fact id, through the task's symbols) to the estimated atoms, so facts that
// grounding dropped as static or always true keep their observed value.
std::vector<PlannedStep> predicted_steps(const planner::GroundTask& task,
                                         const planner::SolveResult& solved,
                                         const SymbolicState& estimated) {
  std::vector<PlannedStep> steps;
  SymbolicState state = estimated;
  for (std::size_t k = 0; k < solved.plan_operators.size(); ++k) {
    const planner::GroundOperator& op = task.operators.at(solved.plan_operators[k]);
    for (planner::FactId f : op.delete_effects)
      if (!task.is_negated_fact(f)) state.erase(atom_of(task, f));
    for (planner::FactId f : op.add_effects)
      if (!task.is_negated_fact(f)) state.insert(atom_of(task, f));
    steps.push_back(PlannedStep{solved.plan.steps.at(k), state});
  }
  return steps;
}

}  // namespace

LibraryPlanner::LibraryPlanner(const std::string& domain_path, planner::SearchOptions options)
    : domain_(grammar::parse_domain_file(domain_path).domain), options_(options) {}

std::string LibraryPlanner::describe() const {
  std::string text =
      planner::to_string(options_.algorithm) + " + " + planner::to_string(options_.heuristic);
  if (options_.preferred_operators) text += " (preferred operators)";
  return text;
}

PlanningResult LibraryPlanner::plan(const PlanningRequest& request) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<planner::ObjectSpec> objects;
  for (const auto& object : request.objects) objects.push_back({object.name, object.type});
  std::vector<planner::AtomSpec> init, goal;
  for (const auto& atom : request.state) init.push_back({atom.predicate, atom.arguments, false});
  for (const auto& atom : request.goal) goal.push_back({atom.predicate, atom.arguments, false});
  const planner::PlanningProblem problem =
      planner::make_problem(domain_, "executor-state", objects, init, goal);
  planner::SolveOptions solve_options;
  solve_options.search = options_;
  const planner::SolveResult solved = planner::solve(problem, solve_options);

  PlanningResult result;
  const auto& grounding = solved.grounding_statistics;
  result.ground_seconds = grounding.translate_seconds + grounding.ground_seconds;
  result.operators = solved.operators;
  result.facts = solved.facts;
  result.search_seconds = solved.search_statistics.search_seconds;
  result.expanded = solved.search_statistics.expanded;
  result.status = status_of(solved);
  result.reason = reason_of(solved, describe());
  if (result.status == PlanningStatus::solved) {
    result.steps = predicted_steps(*solved.task, solved, request.state);
  }
  result.seconds = seconds_since(start);
  return result;
}

planner::SearchOptions search_options_from_names(const std::string& search,
                                                 const std::string& heuristic) {
  planner::SearchOptions options;
  if (!search.empty()) {
    const auto algorithm = planner::parse_search_algorithm(search);
    if (!algorithm) throw std::invalid_argument("unknown search '" + search + "'");
    options.algorithm = *algorithm;
  }
  if (!heuristic.empty()) {
    const auto kind = planner::parse_heuristic(heuristic);
    if (!kind) throw std::invalid_argument("unknown heuristic '" + heuristic + "'");
    options.heuristic = *kind;
  }
  return options;
}

}  // namespace lookahead::executor
