#pragma once
// The domain file of a lone problem file, found by Fast Downward's automatic naming rules
// (driver/util.py, find_domain_filename), tried in its order in the problem's directory:
//   domain.pddl;
//   for a name that starts with pNN (two digits, then the end or a non-word character):
//     its first 4 characters + "domain.pddl"   (p01-a.pddl -> p01-domain.pddl),
//     its first 3 characters + "-domain.pddl"  (p01.pddl   -> p01-domain.pddl),
//     "domain_" + the name                     (p01.pddl   -> domain_p01.pddl);
//   NAME-problem.pddl -> NAME-domain.pddl.

#include <optional>
#include <string>
#include <vector>

namespace lookahead::planner_cli {

// The candidate paths for `problem_path`, in the order they are tried.
std::vector<std::string> domain_candidates(const std::string& problem_path);
// The first candidate that exists.
std::optional<std::string> find_domain_file(const std::string& problem_path);

}  // namespace lookahead::planner_cli
