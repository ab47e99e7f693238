#include "find_domain.hpp"

#include <cctype>
#include <filesystem>

namespace lookahead::planner_cli {

namespace {

namespace fs = std::filesystem;

bool is_word_character(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

// `p[0-9][0-9]\b` at the start of the name.
bool starts_with_problem_number(const std::string& name) {
  if (name.size() < 3 || name[0] != 'p') return false;
  if (!std::isdigit(static_cast<unsigned char>(name[1])) ||
      !std::isdigit(static_cast<unsigned char>(name[2]))) {
    return false;
  }
  return name.size() == 3 || !is_word_character(name[3]);
}

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::vector<std::string> domain_candidates(const std::string& problem_path) {
  const fs::path path(problem_path);
  const fs::path directory = path.parent_path();
  const std::string name = path.filename().string();
  std::vector<std::string> candidates = {(directory / "domain.pddl").string()};
  if (starts_with_problem_number(name)) {
    candidates.push_back((directory / (name.substr(0, 4) + "domain.pddl")).string());
    candidates.push_back((directory / (name.substr(0, 3) + "-domain.pddl")).string());
    candidates.push_back((directory / ("domain_" + name)).string());
  }
  const std::string problem_suffix = "-problem.pddl";
  if (ends_with(name, problem_suffix)) {
    candidates.push_back(
        (directory / (name.substr(0, name.size() - problem_suffix.size()) + "-domain.pddl"))
            .string());
  }
  return candidates;
}

std::optional<std::string> find_domain_file(const std::string& problem_path) {
  for (const auto& candidate : domain_candidates(problem_path)) {
    std::error_code error;
    if (fs::exists(candidate, error)) return candidate;
  }
  return std::nullopt;
}

}  // namespace lookahead::planner_cli
