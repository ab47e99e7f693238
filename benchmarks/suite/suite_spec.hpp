// What a suite is: (domain, problem) pairs crossed with configurations, plus limits.
//
// Problems come from domain folders (every .pddl file that is not a domain file, paired with
// its domain file as in benchmarks/ipc: domain_NAME.pddl, NAME-domain.pddl, pNN-domain.pddl
// for a problem named pNN-..., or the folder's domain.pddl) or from a suite file.
//
// Suite file format (one directive per line, '#' starts a comment, paths are relative to the
// suite file's folder):
//   time-limit SECONDS             or with a unit: 30s, 5m, 2h (positive, at most a year)
//   memory-limit MEGABYTES         or with a unit: 512M, 2G (at least 1 MiB, at most 1 PiB)
//   problems-per-domain N          keep the first N problems of each domain (natural order)
// The limits are checked as the planner's --time-limit and --memory-limit are
// (support/option_values.hpp); the file is read through support::read_input_file.
//   domains DIR...                 problem folders, or folders of problem folders
//   problem DOMAIN_DIR PROBLEM_FILE [DOMAIN_FILE]   files relative to DOMAIN_DIR
//   config NAME                    a named configuration (see `suite configs`)
//   config NAME = planner OPTION...  our planner with these `solve` options
//   config NAME = command TEMPLATE   an external planner; {domain} {problem} {plan}
//                                    {time_limit} {memory_limit} {planner} are replaced
//   stop-after-failure             once a configuration fails on a problem of a domain, skip
//                                  the later (larger) problems of that domain for it
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "configs.hpp"

namespace lookahead::suite {

struct Problem {
  std::string domain;  // the domain folder's name
  std::filesystem::path domain_file;
  std::filesystem::path problem_file;
  std::string name;           // the problem file's name, e.g. p01.pddl
  std::optional<long> size;   // the first number in the problem's name
  int objects = 0;            // objects declared in the problem file
  std::size_t order = 0;      // position within its domain, in natural order
};

struct Suite {
  std::optional<double> time_limit_s;
  std::optional<std::uint64_t> memory_limit_mb;
  std::optional<int> problems_per_domain;
  bool stop_after_failure = false;
  std::vector<Problem> problems;
  std::vector<Config> configs;
};

// A suite file error, rendered "file:line: message".
class SuiteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws SuiteError ("file:line: message"; an unreadable file or one that is not a regular
// file: "file: reason").
Suite load_suite_file(const std::filesystem::path& file);

// A memory limit in MiB from "512", "512M", "2G" (no unit: MiB); throws
// support::OptionValueError naming `what` for a value that is not finite, not positive, under
// 1 MiB or over 1 PiB.
std::uint64_t memory_limit_mb(const std::string& text, const std::string& what);

// Every problem of the given folders (a folder with no .pddl files but with subfolders stands
// for its subfolders), sorted by domain and natural order.
std::vector<Problem> discover_problems(const std::vector<std::filesystem::path>& folders);

// Keeps the first `n` problems per domain (in order) and renumbers `order`.
void limit_problems_per_domain(std::vector<Problem>& problems, int n);

// The domain file beside `problem` (see above); throws SuiteError when none exists.
std::filesystem::path find_domain_file(const std::filesystem::path& problem);
bool is_domain_file_name(const std::string& file_name);

// "p2" < "p10": digit runs compare as numbers.
bool natural_less(const std::string& a, const std::string& b);
std::optional<long> first_number(const std::string& text);
// Objects declared in a PDDL problem's :objects section (0 when it has none).
int count_objects(const std::filesystem::path& problem_file);

}  // namespace lookahead::suite
