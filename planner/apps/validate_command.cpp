// `planner validate DOMAIN PROBLEM PLAN`: apply the plan's steps on the lifted task.

#include <iostream>

#include "command_line.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "lookahead/planner/planner.hpp"

namespace lookahead::planner_cli {

namespace po = boost::program_options;

int run_validate(const std::vector<std::string>& arguments) {
  po::options_description options("validate options");
  options.add_options()("strict", "undeclared requirements are errors")("help,h", "this help");
  const auto parsed = parse_arguments(arguments, options);
  if (!parsed) return kSolved;  // --help
  const auto files = positional_files(*parsed);
  if (files.size() != 3) {
    std::cerr << "planner validate: expected DOMAIN PROBLEM PLAN\n" << usage();
    return kUsageError;
  }
  grammar::ParseOptions parse_options;
  parse_options.strict = parsed->count("strict") > 0;
  const auto problem = planner::load_files(files[0], files[1], parse_options);
  std::cerr << problem.sources.render(problem.warnings);
  const std::vector<planner::PlanStep> steps = planner::load_plan_file(files[2]);
  const auto result = planner::validate(problem, steps);
  if (!result.valid) {
    std::cout << "invalid plan: " << result.message << '\n';
    return kInvalidPlan;
  }
  std::cout << "valid plan: " << steps.size() << " steps, cost " << result.cost << '\n';
  return kSolved;
}

}  // namespace lookahead::planner_cli
