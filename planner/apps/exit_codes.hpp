#pragma once
// The planner program's exit codes: Fast Downward's (driver/returncodes.py) wherever the
// meaning exists, one table for the code, --help and the README.

#include <string>

#include "lookahead/grammar/diagnostics.hpp"
#include "lookahead/planner/search.hpp"

namespace lookahead::planner_cli {

enum ExitCode : int {
  kSolved = 0,
  kInvalidPlan = 1,             // validate only
  kUsageError = 2,              // as FD's driver (argparse)
  kUnsolvableByGrounding = 10,  // FD: TRANSLATE_UNSOLVABLE
  kUnsolvable = 11,
  kExhausted = 12,
  kOutOfMemory = 22,
  kOutOfTime = 23,
  kOutOfMemoryAndTime = 24,
  kCriticalError = 30,  // FD: TRANSLATE_CRITICAL_ERROR
  kInputError = 31,     // FD: TRANSLATE_INPUT_ERROR
  kSearchCriticalError = 32,
  kUnsupported = 34,  // FD: SEARCH_UNSUPPORTED
};

// "exit codes ...:" and one line per code, for --help.
std::string exit_code_table();

// An input error's exit code and statistics status, from the diagnostic's kind (the one place
// where a kind becomes an exit code).
struct InputErrorExit {
  grammar::DiagnosticKind kind;
  int code;
  const char* status;
};
const InputErrorExit& input_error_exit(grammar::DiagnosticKind kind);

// A search outcome's exit code (Solved 0, Unsolvable 11, ...).
int search_exit_code(planner::SearchStatus status);

}  // namespace lookahead::planner_cli
