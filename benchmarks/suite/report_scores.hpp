// The scores planning competitions report, per domain and configuration:
// - coverage: problems solved;
// - quality (IPC satisficing score): best/cost per solved problem, best being the lowest cost
//   known (the reference costs, when given) or found by any configuration of the run;
// - agile (IPC 2018): 1 for a solved run within 1 s, 1 - log(t)/log(T) up to the limit T,
//   0 for an unsolved run.
// Geometric means of time and expansions are taken over the problems every configuration
// solved, so that they compare like with like.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "report_index.hpp"

namespace lookahead::suite {

using ReferenceCosts = std::map<std::pair<std::string, std::string>, double>;

double quality_score(std::optional<double> cost, double best);
double agile_score(double time_s, double time_limit_s);

struct Score {
  int coverage = 0;
  double quality = 0;
  double agile = 0;
};

struct ScoreTable {
  std::map<std::string, std::map<std::string, Score>> by_domain;  // domain -> config -> score
  std::map<std::string, Score> total;                              // config -> score
};

// `reference` may be empty.
ScoreTable compute_scores(const ReportIndex& index, const ReferenceCosts& reference);

// The lowest cost of (domain, problem): reference or any solved run; nullopt when unknown.
std::optional<double> best_cost(const ReportIndex& index, const ReferenceCosts& reference,
                                const std::string& domain, const std::string& problem);

struct CommonMeans {
  std::size_t problems = 0;                   // solved by every configuration
  std::map<std::string, double> time;         // config -> geometric mean wall time
  std::map<std::string, double> expansions;   // config -> geometric mean (when all known)
};
CommonMeans common_geometric_means(const ReportIndex& index, double time_floor);

// Geometric mean of b/a over pairs, each value floored at `floor` (so 0 s runs stay finite).
double geometric_mean_ratio(const std::vector<std::pair<double, double>>& pairs, double floor);

// CSV lines `domain,problem,cost[,...]` ('#' comments); errors name the file and line.
ReferenceCosts load_reference_costs(const std::filesystem::path& file);

}  // namespace lookahead::suite
