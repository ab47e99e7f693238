// The embedding API: building problems in code, grounding and solving.

#include "lookahead/planner/planner.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <new>

#include "lookahead/planner/lifted_task.hpp"

namespace lookahead::planner {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

PlanStep step_of(const std::string& operator_name) {
  PlanStep step;
  std::size_t begin = 0;
  bool first = true;
  while (begin <= operator_name.size()) {
    std::size_t end = operator_name.find(' ', begin);
    if (end == std::string::npos) end = operator_name.size();
    if (end > begin) {
      std::string token = operator_name.substr(begin, end - begin);
      if (first) {
        step.action = std::move(token);
        first = false;
      } else {
        step.arguments.push_back(std::move(token));
      }
    }
    begin = end + 1;
  }
  return step;
}

void fill_plan(const GroundTask& task, const SearchResult& search_result, SolveResult& result) {
  result.status = search_result.status;
  result.search_statistics = search_result.statistics;
  result.plan.unit_cost = !task.has_action_costs;
  if (search_result.status != SearchStatus::Solved) return;
  for (OperatorId id : search_result.plan) result.plan.steps.push_back(step_of(task.operators[id].name));
  result.plan.cost = search_result.cost;
}

grammar::ast::Term name_term(const std::string& name) {
  grammar::ast::Term term;
  term.kind = grammar::ast::Term::Kind::Name;
  term.name = lower(name);
  return term;
}

grammar::ast::Atom make_atom(const AtomSpec& spec) {
  grammar::ast::Atom atom;
  atom.predicate = lower(spec.predicate);
  for (const auto& argument : spec.arguments) atom.arguments.push_back(name_term(argument));
  return atom;
}

}  // namespace

PlanningProblem make_problem(const grammar::ast::Domain& domain, const std::string& name,
                             const std::vector<ObjectSpec>& objects,
                             const std::vector<AtomSpec>& init, const std::vector<AtomSpec>& goal) {
  namespace ast = grammar::ast;
  const auto start = Clock::now();
  PlanningProblem result;
  result.domain = domain;
  ast::Problem& problem = result.problem;
  problem.name = lower(name);
  problem.domain_name = domain.name;
  for (const auto& object : objects) {
    ast::TypedName typed;
    typed.name = lower(object.name);
    const std::string type = lower(object.type);
    if (!type.empty() && type != "object") typed.types.push_back(type);
    problem.objects.push_back(std::move(typed));
  }
  for (const auto& spec : init) {
    if (spec.negated) {
      throw grammar::ParseError(grammar::DiagnosticKind::Semantic, {},
                                "a negated atom cannot be in the init: " + spec.predicate);
    }
    ast::InitElement element;
    element.kind = ast::InitElement::Kind::Atom;
    element.atom = make_atom(spec);
    problem.init.push_back(std::move(element));
  }
  problem.goal.kind = ast::Condition::Kind::And;
  for (const auto& spec : goal) {
    ast::Condition atom;
    atom.kind = ast::Condition::Kind::Atom;
    atom.atom = make_atom(spec);
    if (spec.negated) {
      ast::Condition negation;
      negation.kind = ast::Condition::Kind::Not;
      negation.children.push_back(std::move(atom));
      problem.goal.children.push_back(std::move(negation));
    } else {
      problem.goal.children.push_back(std::move(atom));
    }
  }
  // A domain with action costs is solved for its costs, as its own problems would be.
  const bool has_total_cost = std::any_of(domain.functions.begin(), domain.functions.end(),
                                          [](const auto& f) { return f.name == "total-cost"; });
  if (has_total_cost) {
    ast::InitElement zero;
    zero.kind = ast::InitElement::Kind::NumericAssignment;
    zero.atom.predicate = "total-cost";
    zero.value = 0;
    problem.init.push_back(std::move(zero));
    ast::Metric metric;
    metric.direction = ast::Metric::Direction::Minimize;
    metric.expression.kind = ast::NumericExpression::Kind::Function;
    metric.expression.function.predicate = "total-cost";
    problem.metric.push_back(std::move(metric));
  }
  auto diagnostics = grammar::check_problem(problem, domain);
  const bool has_error = std::any_of(diagnostics.begin(), diagnostics.end(), [](const auto& d) {
    return d.severity == grammar::Severity::Error;
  });
  if (has_error) throw grammar::ParseError(std::move(diagnostics));
  result.warnings = std::move(diagnostics);
  result.parse_seconds = seconds_since(start);
  return result;
}

GroundTask ground(const PlanningProblem& problem, GroundingStatistics* statistics) {
  const auto start = Clock::now();
  const LiftedTask task = translate(problem.domain, problem.problem);
  const double translate_seconds = seconds_since(start);
  GroundTask result = ground(task, statistics);
  if (statistics) statistics->translate_seconds = translate_seconds;
  return result;
}

SolveResult solve(const PlanningProblem& problem, const SolveOptions& options) {
  const auto start = Clock::now();
  SolveResult result;
  result.parse_seconds = problem.parse_seconds;
  const GroundTask task = ground(problem, &result.grounding_statistics);
  result.facts = task.num_facts();
  result.operators = task.operators.size();
  result.plan.unit_cost = !task.has_action_costs;
  if (!result.grounding_statistics.goal_relaxed_reachable) {
    result.status = SearchStatus::Unsolvable;
    result.total_seconds = problem.parse_seconds + seconds_since(start);
    return result;
  }
  SearchOptions search_options = options.search;
  if (search_options.time_limit) {
    // The limit covers the whole solve: grounding time is taken off the search's share.
    const auto remaining = *search_options.time_limit - (Clock::now() - start);
    if (remaining <= std::chrono::duration<double>::zero()) {
      result.status = SearchStatus::OutOfTime;
      result.total_seconds = problem.parse_seconds + seconds_since(start);
      return result;
    }
    search_options.time_limit = remaining;
  }
  try {
    fill_plan(task, search(task, search_options), result);
  } catch (const std::bad_alloc&) {
    result.status = SearchStatus::OutOfMemory;
  }
  result.total_seconds = problem.parse_seconds + seconds_since(start);
  return result;
}

SolveResult solve(const GroundTask& task, const SolveOptions& options) {
  const auto start = Clock::now();
  SolveResult result;
  result.facts = task.num_facts();
  result.operators = task.operators.size();
  result.grounding_statistics.fluent_facts = task.num_facts();
  result.grounding_statistics.operators = task.operators.size();
  try {
    fill_plan(task, search(task, options.search), result);
  } catch (const std::bad_alloc&) {
    result.status = SearchStatus::OutOfMemory;
  }
  result.total_seconds = seconds_since(start);
  return result;
}

}  // namespace lookahead::planner
