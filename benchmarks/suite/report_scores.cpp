#include "report_scores.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace lookahead::suite {

double quality_score(std::optional<double> cost, double best) {
  if (!cost) return 0;
  if (*cost <= 0) return 1;  // a zero-cost plan is the best possible
  return std::min(1.0, std::max(0.0, best) / *cost);
}

double agile_score(double time_s, double time_limit_s) {
  if (time_s > time_limit_s) return 0;
  if (time_s <= 1 || time_limit_s <= 1) return 1;
  return 1 - std::log(time_s) / std::log(time_limit_s);
}

std::optional<double> best_cost(const ReportIndex& index, const ReferenceCosts& reference,
                                const std::string& domain, const std::string& problem) {
  std::optional<double> best;
  auto it = reference.find({domain, problem});
  if (it != reference.end()) best = it->second;
  for (const auto& c : index.configs) {
    const RunRecord* r = index.find(domain, problem, c);
    if (!is_solved(r) || !r->cost) continue;
    if (!best || *r->cost < *best) best = *r->cost;
  }
  return best;
}

ScoreTable compute_scores(const ReportIndex& index, const ReferenceCosts& reference) {
  ScoreTable table;
  for (const auto& d : index.domains) {
    for (const auto& c : index.configs) table.by_domain[d][c] = Score{};
    for (const auto& p : index.problems.at(d)) {
      const std::optional<double> best = best_cost(index, reference, d, p);
      for (const auto& c : index.configs) {
        const RunRecord* r = index.find(d, p, c);
        if (!is_solved(r)) continue;
        Score& s = table.by_domain[d][c];
        ++s.coverage;
        s.quality += best ? quality_score(r->cost, *best) : 1.0;
        s.agile += agile_score(r->wall_time, r->time_limit > 0 ? r->time_limit : index.time_limit);
      }
    }
    for (const auto& c : index.configs) {
      const Score& s = table.by_domain[d][c];
      Score& t = table.total[c];
      t.coverage += s.coverage;
      t.quality += s.quality;
      t.agile += s.agile;
    }
  }
  return table;
}

CommonMeans common_geometric_means(const ReportIndex& index, double time_floor) {
  CommonMeans means;
  std::map<std::string, double> log_time;
  std::map<std::string, double> log_expansions;
  bool expansions_known = true;
  for (const auto& d : index.domains) {
    for (const auto& p : index.problems.at(d)) {
      bool all = !index.configs.empty();
      for (const auto& c : index.configs) all = all && is_solved(index.find(d, p, c));
      if (!all) continue;
      ++means.problems;
      for (const auto& c : index.configs) {
        const RunRecord* r = index.find(d, p, c);
        log_time[c] += std::log(std::max(r->wall_time, time_floor));
        if (r->expansions) {
          log_expansions[c] += std::log(std::max(1.0, static_cast<double>(*r->expansions)));
        } else {
          expansions_known = false;
        }
      }
    }
  }
  if (means.problems == 0) return means;
  const double n = static_cast<double>(means.problems);
  for (const auto& c : index.configs) {
    means.time[c] = std::exp(log_time[c] / n);
    if (expansions_known) means.expansions[c] = std::exp(log_expansions[c] / n);
  }
  return means;
}

double geometric_mean_ratio(const std::vector<std::pair<double, double>>& pairs, double floor) {
  if (pairs.empty()) return std::nan("");
  double log_sum = 0;
  for (auto [a, b] : pairs) log_sum += std::log(std::max(b, floor) / std::max(a, floor));
  return std::exp(log_sum / static_cast<double>(pairs.size()));
}

ReferenceCosts load_reference_costs(const std::filesystem::path& file) {
  ReferenceCosts costs;
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read reference costs " + file.string());
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream row(line);
    std::string field;
    while (std::getline(row, field, ',')) fields.push_back(field);
    try {
      if (fields.size() < 3) throw std::invalid_argument("too few fields");
      costs[{fields[0], fields[1]}] = std::stod(fields[2]);
    } catch (const std::exception&) {
      throw std::runtime_error(file.string() + ":" + std::to_string(number) +
                               ": expected domain,problem,cost");
    }
  }
  return costs;
}

}  // namespace lookahead::suite
