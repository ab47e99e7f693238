#include "command_line.hpp"

#include <iostream>
#include <sstream>

#include "exit_codes.hpp"
#include "lookahead/planner/search.hpp"

namespace lookahead::planner_cli {

namespace po = boost::program_options;

namespace {

const char* kCommands = R"(usage:
  planner check DOMAIN [PROBLEM] [--strict]
  planner solve [[DOMAIN] PROBLEM] [options]   (no files: the embedded fruit-stacking task;
                                                a lone PROBLEM finds its domain as FD does)
  planner validate DOMAIN PROBLEM PLAN [--strict]
  planner --version
)";

// The names of an enum's values, in order, as the search library spells them (the values
// are numbered from 0 without gaps; to_string gives "unknown" past the last).
template <typename Enum>
std::string names_of() {
  std::string text;
  for (int value = 0; value < 64; ++value) {
    const std::string name = planner::to_string(static_cast<Enum>(value));
    if (name == "unknown") break;
    text += (text.empty() ? "" : " | ") + name;
  }
  return text;
}

}  // namespace

std::string usage() { return std::string(kCommands) + "\n" + exit_code_table(); }

std::string search_names() { return names_of<planner::SearchAlgorithm>(); }
std::string heuristic_names() { return names_of<planner::HeuristicKind>(); }

std::optional<po::variables_map> parse_arguments(const std::vector<std::string>& arguments,
                                                 const po::options_description& options) {
  po::options_description hidden;
  hidden.add_options()("files", po::value<std::vector<std::string>>(), "");
  po::options_description all;
  all.add(options).add(hidden);
  po::positional_options_description positional;
  positional.add("files", -1);
  po::variables_map vm;
  po::store(po::command_line_parser(arguments).options(all).positional(positional).run(), vm);
  if (vm.count("help")) {
    std::cout << usage() << '\n' << options;
    return std::nullopt;
  }
  return vm;
}

std::vector<std::string> positional_files(const po::variables_map& vm) {
  return vm.count("files") ? vm["files"].as<std::vector<std::string>>() : std::vector<std::string>{};
}

}  // namespace lookahead::planner_cli
