// The records of a results folder indexed for the report: configurations in the suite's
// order, domains sorted, problems in natural order, and a lookup by (domain, problem, config).
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "results.hpp"

namespace lookahead::suite {

struct ReportIndex {
  std::vector<std::string> configs;  // DIR/configs.json's order, then order of appearance
  std::vector<std::string> domains;  // sorted
  std::map<std::string, std::vector<std::string>> problems;  // per domain, natural order
  std::map<RunKey, const RunRecord*> by_key;
  double time_limit = 0;             // the largest of the records'
  std::uint64_t memory_limit_mb = 0;

  const RunRecord* find(const std::string& domain, const std::string& problem,
                        const std::string& config) const;
  std::size_t problem_count() const;
};

// `records` must outlive the index.
ReportIndex make_index(const std::vector<RunRecord>& records, const std::filesystem::path& dir);

inline bool is_solved(const RunRecord* r) { return r != nullptr && r->status == RunStatus::solved; }

}  // namespace lookahead::suite
