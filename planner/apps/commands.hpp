#pragma once
// The planner program's subcommands. Each returns an exit code (exit_codes.hpp); input
// errors escape as planner::LoadError, bad command lines as boost::program_options::error or
// support::OptionValueError, and main maps them.

#include <string>
#include <vector>

#include "run_statistics.hpp"

namespace lookahead::planner_cli {

int run_check(const std::vector<std::string>& arguments);
int run_validate(const std::vector<std::string>& arguments);
int run_solve(const std::vector<std::string>& arguments, RunStatistics& statistics);

}  // namespace lookahead::planner_cli
