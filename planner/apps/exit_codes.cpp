#include "exit_codes.hpp"

namespace lookahead::planner_cli {

namespace {

struct ExitCodeMeaning {
  int code;
  const char* meaning;
};
constexpr ExitCodeMeaning kExitCodeMeanings[] = {
    {kSolved, "solved / input ok / plan valid"},
    {kInvalidPlan, "plan invalid (validate)"},
    {kUsageError, "bad command line (unknown option, bad option value, wrong file count)"},
    {kUnsolvableByGrounding, "proved unsolvable by grounding (goal unreachable in the relaxation)"},
    {kUnsolvable, "proved unsolvable by an exhaustive search"},
    {kExhausted, "incomplete search exhausted (e.g. enforced hill-climbing gave up)"},
    {kOutOfMemory, "out of memory (--memory-limit)"},
    {kOutOfTime, "out of time (--time-limit)"},
    {kOutOfMemoryAndTime, "out of memory and time (FD's code; a single search reports 22 or 23)"},
    {kCriticalError, "critical error: internal error, or output that could not be written"},
    {kInputError, "input error: syntax, semantic, unreadable file or input over a limit"},
    {kSearchCriticalError, "internal error during the search"},
    {kUnsupported,
     "construct not supported by the planner (e.g. durative actions, numeric conditions)"},
};

constexpr InputErrorExit kInputErrorExits[] = {
    {grammar::DiagnosticKind::Syntax, kInputError, "syntax-error"},
    {grammar::DiagnosticKind::Semantic, kInputError, "semantic-error"},
    {grammar::DiagnosticKind::Unsupported, kUnsupported, "unsupported"},
    {grammar::DiagnosticKind::Unreadable, kInputError, "unreadable"},
    {grammar::DiagnosticKind::Limit, kInputError, "input-limit"},
};

}  // namespace

std::string exit_code_table() {
  std::string text =
      "exit codes (Fast Downward's; the finer kind is in the message and in\n"
      "--stats-json as error_kind):\n";
  for (const auto& [code, meaning] : kExitCodeMeanings) {
    const std::string number = std::to_string(code);
    text += std::string(4 - number.size(), ' ') + number + "  " + meaning + "\n";
  }
  return text;
}

const InputErrorExit& input_error_exit(grammar::DiagnosticKind kind) {
  for (const auto& entry : kInputErrorExits) {
    if (entry.kind == kind) return entry;
  }
  return kInputErrorExits[0];
}

int search_exit_code(planner::SearchStatus status) {
  switch (status) {
    case planner::SearchStatus::Solved: return kSolved;
    case planner::SearchStatus::Unsolvable: return kUnsolvable;
    case planner::SearchStatus::Exhausted: return kExhausted;
    case planner::SearchStatus::OutOfTime: return kOutOfTime;
    case planner::SearchStatus::OutOfMemory: return kOutOfMemory;
  }
  return kCriticalError;
}

}  // namespace lookahead::planner_cli
