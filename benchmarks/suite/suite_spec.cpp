#include "suite_spec.hpp"

#include <algorithm>
#include <cctype>
#include <climits>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "lookahead/support/input_file.hpp"
#include "lookahead/support/option_values.hpp"

namespace lookahead::suite {

namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string trim(const std::string& s) {
  std::size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  std::size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split_words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> words;
  std::string w;
  while (in >> w) words.push_back(w);
  return words;
}

// Whether the file's first form is (define (domain ...)): a domain file whatever its name, as
// pegsol's domain-negative.pddl. Only the start is read, comments skipped.
bool defines_domain(const fs::path& file) {
  std::ifstream in(file);
  std::string words;
  for (std::string line; words.size() < 64 && std::getline(in, line);) {
    line = lower(line.substr(0, line.find(';')));
    for (char c : line) {
      if (c == '(' || c == ')') {
        words += ' ';
        words += c;
        words += ' ';
      } else {
        words += std::isspace(static_cast<unsigned char>(c)) ? ' ' : c;
      }
    }
  }
  std::istringstream tokens(words);
  std::string a, b, c, d;
  tokens >> a >> b >> c >> d;
  return a == "(" && b == "define" && c == "(" && d == "domain";
}

bool has_pddl_files(const fs::path& folder) {
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.is_regular_file() && entry.path().extension() == ".pddl") return true;
  }
  return false;
}

Problem make_problem(const fs::path& problem_file, const fs::path& domain_file) {
  Problem p;
  p.domain = fs::absolute(problem_file).parent_path().filename().string();
  p.problem_file = fs::absolute(problem_file).lexically_normal();
  p.domain_file = fs::absolute(domain_file).lexically_normal();
  p.name = problem_file.filename().string();
  p.size = first_number(problem_file.stem().string());
  p.objects = count_objects(problem_file);
  return p;
}

void sort_and_number(std::vector<Problem>& problems) {
  std::stable_sort(problems.begin(), problems.end(), [](const Problem& a, const Problem& b) {
    if (a.domain != b.domain) return a.domain < b.domain;
    return natural_less(a.name, b.name);
  });
  std::map<std::string, std::size_t> next;
  for (auto& p : problems) p.order = next[p.domain]++;
}

void add_problems_of_folder(const fs::path& folder, std::vector<Problem>& out) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".pddl") continue;
    if (is_domain_file_name(entry.path().filename().string())) continue;
    if (defines_domain(entry.path())) continue;
    files.push_back(entry.path());
  }
  for (const auto& f : files) out.push_back(make_problem(f, find_domain_file(f)));
}

// `config NAME`, `config NAME = planner OPTIONS...` or `config NAME = command TEMPLATE`
// (the template is the rest of `line`). Throws std::invalid_argument with the problem.
Config parse_config_directive(const std::vector<std::string>& words, const std::string& line) {
  const std::string& name = words[1];
  if (words.size() == 2) {
    auto c = find_builtin_config(name);
    if (!c) throw std::invalid_argument("unknown configuration " + name + " (see `suite configs`)");
    return *c;
  }
  if (words[2] != "=" || words.size() < 4) {
    throw std::invalid_argument("expected `config NAME`, `config NAME = planner OPTIONS` or "
                                "`config NAME = command TEMPLATE`");
  }
  Config c;
  c.name = name;
  if (words[3] == "planner") {
    c.kind = Config::Kind::planner;
    c.planner_args.assign(words.begin() + 4, words.end());
    c.description = "planner with custom options";
  } else if (words[3] == "command") {
    if (words.size() < 5) throw std::invalid_argument("command needs a template");
    auto pos = line.find("command", line.find('=')) + 7;
    c.kind = Config::Kind::external;
    c.command_template = trim(line.substr(pos));
    c.description = "external command";
    expand_template(c.command_template, {{"domain", ""}, {"problem", ""}, {"plan", ""},
                                         {"time_limit", ""}, {"memory_limit", ""},
                                         {"planner", ""}});
  } else {
    throw std::invalid_argument("after `=`, expected `planner` or `command`, got " + words[3]);
  }
  return c;
}

// The suite file, read through the guarded reader; its errors name the file.
std::string read_suite_text(const fs::path& file) {
  try {
    return support::read_input_file(file.string());
  } catch (const support::InputFileError& e) {
    throw SuiteError(std::string(e.what()) + " (the suite file)");
  }
}

// `time-limit`, `memory-limit` and `problems-per-domain`, checked by the helpers the planner's
// options use (finite, positive, in range); throws support::OptionValueError naming the field.
void apply_limit_directive(const std::string& directive, const std::string& value, Suite& suite) {
  if (directive == "time-limit") {
    suite.time_limit_s = support::parse_duration_seconds(value, directive);
  } else if (directive == "memory-limit") {
    suite.memory_limit_mb = memory_limit_mb(value, directive);
  } else {
    suite.problems_per_domain = static_cast<int>(support::parse_integer(value, directive, 1, INT_MAX));
  }
}

}  // namespace

std::uint64_t memory_limit_mb(const std::string& text, const std::string& what) {
  const std::uint64_t bytes = support::parse_memory_bytes(text, what);
  if (bytes < (1ull << 20)) {
    throw support::OptionValueError(what + ": must be at least 1 MiB (got '" + text + "')");
  }
  return bytes >> 20;
}

bool natural_less(const std::string& a, const std::string& b) {
  std::size_t i = 0;
  std::size_t j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) &&
        std::isdigit(static_cast<unsigned char>(b[j]))) {
      std::size_t i2 = i;
      std::size_t j2 = j;
      while (i2 < a.size() && std::isdigit(static_cast<unsigned char>(a[i2]))) ++i2;
      while (j2 < b.size() && std::isdigit(static_cast<unsigned char>(b[j2]))) ++j2;
      std::string na = a.substr(i, i2 - i);
      std::string nb = b.substr(j, j2 - j);
      na.erase(0, std::min(na.find_first_not_of('0'), na.size()));
      nb.erase(0, std::min(nb.find_first_not_of('0'), nb.size()));
      if (na.size() != nb.size()) return na.size() < nb.size();
      if (na != nb) return na < nb;
      i = i2;
      j = j2;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  if ((a.size() - i) != (b.size() - j)) return (a.size() - i) < (b.size() - j);
  return a < b;
}

std::optional<long> first_number(const std::string& text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (std::isdigit(static_cast<unsigned char>(text[i]))) {
      std::size_t end = i;
      while (end < text.size() && std::isdigit(static_cast<unsigned char>(text[end]))) ++end;
      return std::stol(text.substr(i, std::min<std::size_t>(end - i, 15)));
    }
  }
  return std::nullopt;
}

int count_objects(const fs::path& problem_file) {
  std::ifstream in(problem_file);
  if (!in) return 0;
  std::string text;
  std::string line;
  while (std::getline(in, line)) {
    auto semicolon = line.find(';');
    if (semicolon != std::string::npos) line.erase(semicolon);
    text += lower(line) + "\n";
  }
  auto start = text.find("(:objects");
  if (start == std::string::npos) return 0;
  auto end = text.find(')', start);
  if (end == std::string::npos) return 0;
  auto words = split_words(text.substr(start + 9, end - start - 9));
  int count = 0;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (words[i] == "-") {
      ++i;  // skip the type name
      continue;
    }
    ++count;
  }
  return count;
}

bool is_domain_file_name(const std::string& file_name) {
  std::string n = lower(file_name);
  return n == "domain.pddl" || n.rfind("domain_", 0) == 0 || ends_with(n, "-domain.pddl") ||
         ends_with(n, "_domain.pddl");
}

fs::path find_domain_file(const fs::path& problem) {
  const fs::path folder = problem.parent_path().empty() ? fs::path(".") : problem.parent_path();
  const std::string stem = problem.stem().string();
  std::vector<std::string> candidates = {"domain_" + stem + ".pddl", stem + "-domain.pddl"};
  // psr-small style: p01-s2-n1-l2-f50.pddl goes with p01-domain.pddl.
  auto dash = stem.find('-');
  if (dash != std::string::npos) {
    std::string prefix = stem.substr(0, dash);
    candidates.push_back(prefix + "-domain.pddl");
    candidates.push_back("domain_" + prefix + ".pddl");
  }
  candidates.push_back("domain.pddl");
  for (const auto& c : candidates) {
    if (fs::is_regular_file(folder / c)) return folder / c;
  }
  throw SuiteError("no domain file for " + problem.string() +
                   " (looked for domain_NAME.pddl, NAME-domain.pddl, pNN-domain.pddl and "
                   "domain.pddl in " + folder.string() + ")");
}

std::vector<Problem> discover_problems(const std::vector<fs::path>& folders) {
  std::vector<Problem> problems;
  for (const auto& folder : folders) {
    if (!fs::is_directory(folder)) throw SuiteError("not a folder: " + folder.string());
    if (has_pddl_files(folder)) {
      add_problems_of_folder(folder, problems);
      continue;
    }
    std::vector<fs::path> subfolders;
    for (const auto& entry : fs::directory_iterator(folder)) {
      if (entry.is_directory() && has_pddl_files(entry.path())) subfolders.push_back(entry.path());
    }
    if (subfolders.empty()) throw SuiteError("no .pddl files in or under " + folder.string());
    for (const auto& sub : subfolders) add_problems_of_folder(sub, problems);
  }
  sort_and_number(problems);
  return problems;
}

void limit_problems_per_domain(std::vector<Problem>& problems, int n) {
  std::vector<Problem> kept;
  for (auto& p : problems) {
    if (p.order < static_cast<std::size_t>(n)) kept.push_back(std::move(p));
  }
  problems = std::move(kept);
}

Suite load_suite_file(const fs::path& file) {
  // The guarded reader: a directory, a device or a FIFO is refused at once, never read.
  std::istringstream in(read_suite_text(file));
  const fs::path base = fs::absolute(file).parent_path();
  auto resolve = [&base](const std::string& p) {
    fs::path path(p);
    return path.is_absolute() ? path : (base / path).lexically_normal();
  };
  Suite suite;
  std::vector<Problem> problems;
  std::set<std::string> config_names;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    auto fail = [&](const std::string& message) -> SuiteError {
      return SuiteError(file.string() + ":" + std::to_string(line_number) + ": " + message);
    };
    auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    line = trim(line);
    if (line.empty()) continue;
    auto words = split_words(line);
    const std::string& directive = words[0];
    try {
      if (directive == "time-limit" || directive == "memory-limit" ||
          directive == "problems-per-domain") {
        if (words.size() != 2) throw fail(directive + " takes one value");
        apply_limit_directive(directive, words[1], suite);
      } else if (directive == "stop-after-failure") {
        if (words.size() != 1) throw fail("stop-after-failure takes no argument");
        suite.stop_after_failure = true;
      } else if (directive == "domains") {
        if (words.size() < 2) throw fail("domains needs at least one folder");
        std::vector<fs::path> folders;
        for (std::size_t i = 1; i < words.size(); ++i) folders.push_back(resolve(words[i]));
        auto found = discover_problems(folders);
        problems.insert(problems.end(), found.begin(), found.end());
      } else if (directive == "problem") {
        if (words.size() != 3 && words.size() != 4) {
          throw fail("problem takes DOMAIN_DIR PROBLEM_FILE [DOMAIN_FILE]");
        }
        fs::path folder = resolve(words[1]);
        fs::path problem = folder / words[2];
        if (!fs::is_regular_file(problem)) throw fail("no such problem file: " + problem.string());
        fs::path domain = words.size() == 4 ? folder / words[3] : find_domain_file(problem);
        if (!fs::is_regular_file(domain)) throw fail("no such domain file: " + domain.string());
        problems.push_back(make_problem(problem, domain));
      } else if (directive == "config") {
        if (words.size() < 2) throw fail("config needs a name");
        if (!config_names.insert(words[1]).second) throw fail("config " + words[1] + " defined twice");
        suite.configs.push_back(parse_config_directive(words, line));
      } else {
        throw fail("unknown directive " + directive);
      }
    } catch (const SuiteError&) {
      throw;
    } catch (const std::exception& e) {
      throw fail(e.what());
    }
  }
  // Drop duplicates (the same problem listed twice), keep the first.
  std::set<std::pair<std::string, std::string>> seen;
  std::vector<Problem> unique;
  for (auto& p : problems) {
    if (seen.insert({p.domain, p.name}).second) unique.push_back(std::move(p));
  }
  sort_and_number(unique);
  suite.problems = std::move(unique);
  return suite;
}

}  // namespace lookahead::suite
