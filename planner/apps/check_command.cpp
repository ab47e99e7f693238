// `planner check DOMAIN [PROBLEM]`: load and translate as `solve` does, print a summary.

#include <iostream>
#include <sstream>

#include "command_line.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "lookahead/planner/lifted_task.hpp"
#include "lookahead/planner/planner.hpp"

namespace lookahead::planner_cli {

namespace po = boost::program_options;

namespace {

std::string summary(const planner::PlanningProblem& loaded, bool with_problem) {
  const auto& domain = loaded.domain;
  std::ostringstream text;
  text << "ok: domain " << domain.name << " (" << domain.types.size() << " types, "
       << domain.constants.size() << " constants, " << domain.predicates.size() << " predicates, "
       << domain.actions.size() << " actions";
  if (!domain.axioms.empty()) text << ", " << domain.axioms.size() << " derivation rules";
  text << ")";
  if (with_problem) {
    const auto& problem = loaded.problem;
    std::size_t atoms = 0;
    for (const auto& element : problem.init) {
      if (element.kind == grammar::ast::InitElement::Kind::Atom) ++atoms;
    }
    text << ", problem " << problem.name << " (" << problem.objects.size() << " objects, "
         << atoms << " init atoms)";
  }
  return text.str();
}

}  // namespace

int run_check(const std::vector<std::string>& arguments) {
  po::options_description options("check options");
  options.add_options()("strict", "undeclared requirements are errors")("help,h", "this help");
  const auto parsed = parse_arguments(arguments, options);
  if (!parsed) return kSolved;  // --help
  const auto files = positional_files(*parsed);
  if (files.empty() || files.size() > 2) {
    std::cerr << "planner check: expected DOMAIN [PROBLEM]\n" << usage();
    return kUsageError;
  }
  grammar::ParseOptions parse_options;
  parse_options.strict = parsed->count("strict") > 0;
  const planner::PlanningProblem loaded = files.size() == 2
                                              ? planner::load_files(files[0], files[1], parse_options)
                                              : planner::load_domain_file(files[0], parse_options);
  try {
    planner::translate(loaded.domain, loaded.problem);  // what solve refuses, check refuses
  } catch (const grammar::ParseError& error) {
    throw planner::LoadError(error, loaded.sources);
  }
  std::cerr << loaded.sources.render(loaded.warnings);
  std::cout << summary(loaded, files.size() == 2) << '\n';
  return kSolved;
}

}  // namespace lookahead::planner_cli
