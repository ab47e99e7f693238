// IPC plan files: writing and reading "(action arg ...)" lines.

#include <cctype>

#include "lookahead/planner/planner.hpp"

namespace lookahead::planner {

std::string to_ipc_plan(const Plan& plan) {
  std::string text;
  for (const auto& step : plan.steps) {
    text += '(';
    text += step.name;
    for (const auto& argument : step.arguments) {
      text += ' ';
      text += argument;
    }
    text += ")\n";
  }
  text += "; cost = " + std::to_string(plan.cost) +
          (plan.unit_cost ? " (unit cost)\n" : " (general cost)\n");
  return text;
}

std::vector<PlanStep> parse_ipc_plan(const std::string& text, const std::string& file) {
  std::vector<PlanStep> steps;
  std::uint32_t line = 1;
  std::size_t line_start = 0;
  auto error = [&](std::size_t at, const std::string& message) {
    grammar::SourceLocation location{file, line, static_cast<std::uint32_t>(at - line_start + 1)};
    throw grammar::ParseError(grammar::DiagnosticKind::Syntax, location, message);
  };
  auto is_space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') {
      ++i;
      ++line;
      line_start = i;
    } else if (is_space(c)) {
      ++i;
    } else if (c == ';') {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (c == '(') {
      const std::size_t open = i++;
      std::vector<std::string> tokens;
      while (true) {
        while (i < text.size() && text[i] != '\n' && is_space(text[i])) ++i;
        if (i >= text.size() || text[i] == '\n' || text[i] == ';') {
          error(open, "unterminated step: missing ')'");
        }
        if (text[i] == ')') {
          ++i;
          break;
        }
        if (text[i] == '(') error(i, "unexpected '(' inside a step");
        std::string token;
        while (i < text.size() && !is_space(text[i]) && text[i] != ')' && text[i] != '(' &&
               text[i] != ';') {
          token += static_cast<char>(std::tolower(static_cast<unsigned char>(text[i])));
          ++i;
        }
        tokens.push_back(std::move(token));
      }
      if (tokens.empty()) error(open, "empty step '()'");
      PlanStep step;
      step.name = tokens.front();
      step.arguments.assign(tokens.begin() + 1, tokens.end());
      steps.push_back(std::move(step));
    } else {
      error(i, std::string("expected '(' to start a plan step, found '") + c + "'");
    }
  }
  return steps;
}

}  // namespace lookahead::planner
