#pragma once
// What the subcommands share on the command line: argument parsing with --help, the usage
// text, and the names of searches and heuristics.

#include <boost/program_options.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace lookahead::planner_cli {

// A bad command line found after option parsing (a wrong file count, an unknown name).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The commands, then the exit code table.
std::string usage();

// "bfs | astar | ..." and "blind | goalcount | ...", from the search library's names.
std::string search_names();
std::string heuristic_names();

// Parses a subcommand's arguments: its `options` plus positional files. Prints the usage and
// returns nothing for --help. Throws boost::program_options::error on a bad command line.
std::optional<boost::program_options::variables_map> parse_arguments(
    const std::vector<std::string>& arguments,
    const boost::program_options::options_description& options);

std::vector<std::string> positional_files(const boost::program_options::variables_map& vm);

}  // namespace lookahead::planner_cli
