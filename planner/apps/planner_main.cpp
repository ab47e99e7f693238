// The `planner` program: check, solve and validate PDDL tasks. A thin shell over the
// planner library: each subcommand parses its options and calls the library; this file maps
// what escapes (input errors by kind, bad command lines, out of memory) to exit codes.

#include <cstdio>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "lookahead/planner/planner.hpp"
#include "lookahead/support/option_values.hpp"
#include "lookahead/support/version.hpp"
#include "run_statistics.hpp"

namespace planner_cli = lookahead::planner_cli;
namespace planner = lookahead::planner;
namespace grammar = lookahead::grammar;

namespace {

// Memory kept back so that an out-of-memory outcome can still be reported and written.
char* g_reserve = nullptr;

int run_command(const std::string& command, const std::vector<std::string>& arguments,
                planner_cli::RunStatistics& statistics) {
  if (command == "check") return planner_cli::run_check(arguments);
  if (command == "solve") return planner_cli::run_solve(arguments, statistics);
  if (command == "validate") return planner_cli::run_validate(arguments);
  std::cerr << "planner: unknown command '" << command << "'\n" << planner_cli::usage();
  return planner_cli::kUsageError;
}

// Runs the command and maps what escapes from it to an exit code.
int run_mapped(const std::string& command, const std::vector<std::string>& arguments,
               planner_cli::RunStatistics& statistics) {
  try {
    const int code = run_command(command, arguments, statistics);
    return planner_cli::stdout_written() ? code : planner_cli::kCriticalError;
  } catch (const planner::LoadError& error) {
    std::cerr << error.sources().render(error.diagnostics());
    const auto& exit = planner_cli::input_error_exit(error.kind());
    return statistics.finish(exit.status, exit.code, grammar::to_string(error.kind()));
  } catch (const grammar::ParseError& error) {
    for (const auto& diagnostic : error.diagnostics()) std::cerr << grammar::render(diagnostic, {});
    const auto& exit = planner_cli::input_error_exit(error.kind());
    return statistics.finish(exit.status, exit.code, grammar::to_string(error.kind()));
  } catch (const boost::program_options::error& error) {
    std::cerr << "planner " << command << ": " << error.what() << '\n';
    return statistics.finish("usage-error", planner_cli::kUsageError, "usage");
  } catch (const planner_cli::UsageError& error) {
    std::cerr << "planner " << command << ": " << error.what() << '\n';
    return statistics.finish("usage-error", planner_cli::kUsageError, "usage");
  } catch (const lookahead::support::OptionValueError& error) {
    std::cerr << "planner " << command << ": " << error.what() << '\n';
    return statistics.finish("usage-error", planner_cli::kUsageError, "usage");
  } catch (const std::bad_alloc&) {
    delete[] g_reserve;
    g_reserve = nullptr;
    std::fputs("planner: out of memory\n", stderr);
    return statistics.finish("out-of-memory", planner_cli::kOutOfMemory);
  } catch (const std::exception& error) {
    std::cerr << "planner: internal error: " << error.what() << '\n';
    return statistics.finish("internal-error", planner_cli::kCriticalError, "internal");
  }
}

}  // namespace

int main(int argc, char** argv) {
  planner_cli::RunStatistics statistics(std::chrono::steady_clock::now());
  g_reserve = new char[8 << 20];
  std::vector<std::string> arguments(argv + 1, argv + argc);
  if (arguments.empty() || arguments[0] == "--help" || arguments[0] == "-h" ||
      arguments[0] == "help") {
    std::cout << planner_cli::usage();
    if (!planner_cli::stdout_written()) return planner_cli::kCriticalError;
    return arguments.empty() ? planner_cli::kUsageError : planner_cli::kSolved;
  }
  if (arguments[0] == "--version") {
    std::cout << lookahead::support::version_line("planner") << '\n';
    return planner_cli::stdout_written() ? planner_cli::kSolved : planner_cli::kCriticalError;
  }
  const std::string command = arguments[0];
  arguments.erase(arguments.begin());
  return run_mapped(command, arguments, statistics);
}
