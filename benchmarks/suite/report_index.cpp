#include "report_index.hpp"

#include <algorithm>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "suite_spec.hpp"

namespace lookahead::suite {

namespace fs = std::filesystem;

namespace {

// Configuration names in the order the runs declared them (DIR/configs.json).
std::vector<std::string> declared_configs(const fs::path& dir) {
  std::vector<std::string> names;
  std::ifstream in(dir / "configs.json");
  if (!in) return names;
  try {
    for (const auto& c : nlohmann::json::parse(in)) names.push_back(c.at("name").get<std::string>());
  } catch (const std::exception&) {
    names.clear();  // unreadable: fall back to the order of the results
  }
  return names;
}

}  // namespace

const RunRecord* ReportIndex::find(const std::string& domain, const std::string& problem,
                                   const std::string& config) const {
  auto it = by_key.find({domain, problem, config});
  return it == by_key.end() ? nullptr : it->second;
}

std::size_t ReportIndex::problem_count() const {
  std::size_t n = 0;
  for (const auto& [domain, names] : problems) n += names.size();
  return n;
}

ReportIndex make_index(const std::vector<RunRecord>& records, const fs::path& dir) {
  ReportIndex index;
  std::set<std::string> present;
  for (const auto& r : records) present.insert(r.config);
  std::set<std::string> seen_configs;
  for (const auto& name : declared_configs(dir)) {
    if (present.count(name) && seen_configs.insert(name).second) index.configs.push_back(name);
  }
  std::map<std::string, std::set<std::string>> problems;
  for (const auto& r : records) {
    if (seen_configs.insert(r.config).second) index.configs.push_back(r.config);
    problems[r.domain].insert(r.problem);
    index.by_key[key_of(r)] = &r;
    index.time_limit = std::max(index.time_limit, r.time_limit);
    index.memory_limit_mb = std::max(index.memory_limit_mb, r.memory_limit_mb);
  }
  for (auto& [domain, names] : problems) {
    index.domains.push_back(domain);
    std::vector<std::string> sorted(names.begin(), names.end());
    std::sort(sorted.begin(), sorted.end(), natural_less);
    index.problems[domain] = sorted;
  }
  return index;
}

}  // namespace lookahead::suite
