// The embedding API: building problems in code and grounding them.

#include "lookahead/planner/planner.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <new>

#include "lookahead/planner/lifted_task.hpp"
#include "lookahead/support/stopwatch.hpp"

namespace lookahead::planner {

namespace {

using Clock = std::chrono::steady_clock;

using lookahead::support::seconds_since;

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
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

GroundingResult ground(const PlanningProblem& problem) {
  const auto start = Clock::now();
  LiftedTask task;
  try {
    task = translate(problem.domain, problem.problem);
  } catch (const grammar::ParseError& error) {
    throw LoadError(error, problem.sources);
  }
  const double translate_seconds = seconds_since(start);
  GroundingResult result = ground(task);
  result.statistics.translate_seconds = translate_seconds;
  return result;
}

}  // namespace lookahead::planner
