// Loading tasks from files and strings, keeping the texts for rendering diagnostics.

#include <chrono>

#include "lookahead/planner/planner.hpp"
#include "lookahead/support/stopwatch.hpp"

namespace lookahead::planner {

namespace {

using Clock = std::chrono::steady_clock;

using lookahead::support::seconds_since;

void append(std::vector<grammar::Diagnostic>& to, const std::vector<grammar::Diagnostic>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

// Reads `path` through the guarded reader into `text` and `sources`.
void read_into(const std::string& path, SourceTexts& sources, std::string& text) {
  try {
    text = grammar::read_source_file(path);
  } catch (const grammar::ParseError& error) {
    throw LoadError(error, sources);
  }
  sources.add(path, text);
}

// Parses and checks both texts (already in result.sources) into `result`.
void parse_into(const std::string& domain_text, const std::string& domain_label,
                const std::string& problem_text, const std::string& problem_label,
                const grammar::ParseOptions& options, PlanningProblem& result) {
  try {
    auto domain = grammar::parse_domain(domain_text, domain_label, options);
    auto problem = grammar::parse_problem(problem_text, problem_label, domain.domain, options);
    result.domain = std::move(domain.domain);
    result.problem = std::move(problem.problem);
    result.warnings = std::move(domain.warnings);
    append(result.warnings, problem.warnings);
  } catch (const grammar::ParseError& error) {
    throw LoadError(error, result.sources);
  }
}

}  // namespace

void SourceTexts::add(const std::string& file, std::string text) {
  texts_[file] = std::move(text);
}

std::string SourceTexts::render(const grammar::Diagnostic& diagnostic) const {
  const auto it = texts_.find(diagnostic.location.file);
  return grammar::render(diagnostic,
                         it == texts_.end() ? std::string_view{} : std::string_view{it->second});
}

std::string SourceTexts::render(const std::vector<grammar::Diagnostic>& diagnostics) const {
  std::string text;
  for (const auto& diagnostic : diagnostics) text += render(diagnostic);
  return text;
}

PlanningProblem load_files(const std::string& domain_path, const std::string& problem_path,
                           const grammar::ParseOptions& options) {
  const auto start = Clock::now();
  PlanningProblem result;
  std::string domain_text, problem_text;
  read_into(domain_path, result.sources, domain_text);
  read_into(problem_path, result.sources, problem_text);
  parse_into(domain_text, domain_path, problem_text, problem_path, options, result);
  result.parse_seconds = seconds_since(start);
  return result;
}

PlanningProblem load_strings(const std::string& domain_text, const std::string& problem_text,
                             const grammar::ParseOptions& options,
                             const std::string& domain_label, const std::string& problem_label) {
  const auto start = Clock::now();
  PlanningProblem result;
  result.sources.add(domain_label, domain_text);
  result.sources.add(problem_label, problem_text);
  parse_into(domain_text, domain_label, problem_text, problem_label, options, result);
  result.parse_seconds = seconds_since(start);
  return result;
}

PlanningProblem load_domain_file(const std::string& domain_path,
                                 const grammar::ParseOptions& options) {
  const auto start = Clock::now();
  PlanningProblem result;
  std::string text;
  read_into(domain_path, result.sources, text);
  try {
    auto domain = grammar::parse_domain(text, domain_path, options);
    result.domain = std::move(domain.domain);
    result.warnings = std::move(domain.warnings);
  } catch (const grammar::ParseError& error) {
    throw LoadError(error, result.sources);
  }
  result.problem.domain_name = result.domain.name;
  result.parse_seconds = seconds_since(start);
  return result;
}

std::vector<PlanStep> load_plan_file(const std::string& path) {
  SourceTexts sources;
  std::string text;
  read_into(path, sources, text);
  try {
    return parse_ipc_plan(text, path);
  } catch (const grammar::ParseError& error) {
    throw LoadError(error, sources);
  }
}

}  // namespace lookahead::planner
