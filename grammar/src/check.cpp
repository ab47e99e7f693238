// check_domain and check_problem: the semantic checks run after parsing (see checker.hpp).

#include <set>

#include "checker.hpp"
#include "lookahead/grammar/parser.hpp"

namespace lookahead::grammar {

std::vector<Diagnostic> check_domain(const ast::Domain& domain, const ParseOptions& options) {
  std::vector<Diagnostic> out;
  detail::Checker checker(options, out);
  checker.declare_domain(domain);
  std::map<std::string, const ast::Action*> actions;
  for (const auto& action : domain.actions) {
    auto [it, inserted] = actions.emplace(action.name, &action);
    if (!inserted) {
      checker.error(action.location, "duplicate action '" + action.name + "' (first declared at " +
                                         detail::format_location(it->second->location) + ")");
    }
    checker.check_name(action.location, action.name, "action");
    checker.check_parameters(action.parameters, "parameter");
    detail::Checker::Scope scope;
    for (const auto& p : action.parameters) scope.push_back(&p);
    checker.check_condition(action.precondition, scope);
    checker.check_effect(action.effect, scope);
  }
  for (const auto& axiom : domain.axioms) checker.check_axiom(axiom);
  return out;
}

std::vector<Diagnostic> check_problem(const ast::Problem& problem, const ast::Domain& domain,
                                      const ParseOptions& options) {
  std::vector<Diagnostic> out;
  // The domain's own mistakes are check_domain's business; declare it quietly.
  std::vector<Diagnostic> domain_diagnostics;
  detail::Checker checker(options, domain_diagnostics);
  checker.declare_domain(domain);
  checker.set_output(out);
  checker.set_problem_mode();
  checker.declare_requirements(problem.requirements);

  if (problem.domain_name != domain.name) {
    checker.error(
        problem.domain_name_location.known() ? problem.domain_name_location : problem.location,
        "problem '" + problem.name + "' is for domain '" + problem.domain_name +
            "', but the domain given is '" + domain.name + "'");
  }
  checker.declare_objects(problem.objects);

  const detail::Checker::Scope no_variables;
  for (const auto& init : problem.init) {
    if (init.kind == ast::InitElement::Kind::Atom) {
      checker.check_atom(init.atom, no_variables, true);
      checker.check_not_derived(init.atom, "the initial state (:init)");
    } else {
      checker.require(init.location, {":action-costs", ":numeric-fluents"},
                      "numeric initial value");
      checker.check_function_term(init.atom, no_variables, true);
    }
  }
  detail::Checker::Scope scope;
  checker.check_condition(problem.goal, scope);
  for (const auto& metric : problem.metric) {
    checker.require(metric.location, {":action-costs", ":numeric-fluents"}, "metric");
    checker.check_numeric(metric.expression, no_variables, true);
  }
  return out;
}

}  // namespace lookahead::grammar
