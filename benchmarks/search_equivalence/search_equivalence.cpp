// search_equivalence: runs a fixed set of search configurations on every problem of a PDDL
// benchmark tree under a deterministic expansion budget and prints one line per (problem,
// configuration): status, expanded, generated, evaluated, reopened, plan cost, plan length and
// a hash of the plan's operator ids. Two builds expand exactly the same states when their
// outputs are identical (benchmarks/search_equivalence/check.sh compares against a baseline).
//
//   search_equivalence [--scale N] [--configs a,b,...] DIR [DOMAIN ...]
//
// Each configuration has its own expansion budget (kConfigs), multiplied by N (default 1).
// DIR holds one folder per domain with domain.pddl (or <prefix>-domain.pddl per problem, as
// in psr-small) and problem files; DOMAIN restricts the run to those folders. Without a time
// limit the counts depend only on the code, so the output is the same on every machine.

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "lookahead/planner/planner.hpp"
#include "lookahead/planner/search.hpp"

namespace fs = std::filesystem;
using namespace lookahead::planner;

namespace {

struct Config {
  const char* name;
  SearchAlgorithm algorithm;
  HeuristicKind heuristic;
  bool preferred_operators;
  bool type_exploration;
  // Expansions at scale 1: eager searches on wide tasks evaluate thousands of states per
  // expansion, so they get fewer.
  std::uint64_t budget;
  bool anytime = false;
  bool on_request = false;  // only with --configs (not part of the equivalence check)
};

// Every algorithm, every heuristic, and the option switches that change the search.
constexpr Config kConfigs[] = {
    {"bfs", SearchAlgorithm::BreadthFirst, HeuristicKind::Blind, false, false, 2000},
    {"astar-blind", SearchAlgorithm::AStar, HeuristicKind::Blind, false, false, 2000},
    {"astar-lmcut", SearchAlgorithm::AStar, HeuristicKind::LmCut, false, false, 2},
    {"astar-hmax", SearchAlgorithm::AStar, HeuristicKind::HMax, false, false, 10},
    {"gbf-ff", SearchAlgorithm::EagerGreedy, HeuristicKind::FF, true, false, 20},
    {"gbf-ff-nopref", SearchAlgorithm::EagerGreedy, HeuristicKind::FF, false, false, 20},
    {"gbf-goalcount", SearchAlgorithm::EagerGreedy, HeuristicKind::GoalCount, true, false, 200},
    {"lazy-ff", SearchAlgorithm::LazyGreedy, HeuristicKind::FF, true, true, 500},
    {"lazy-ff-noexpl", SearchAlgorithm::LazyGreedy, HeuristicKind::FF, true, false, 500},
    {"lazy-hadd", SearchAlgorithm::LazyGreedy, HeuristicKind::HAdd, true, true, 200},
    {"wastar-ff", SearchAlgorithm::WeightedAStar, HeuristicKind::FF, true, false, 20},
    {"ehc-ff", SearchAlgorithm::EnforcedHillClimbing, HeuristicKind::FF, true, false, 50},
    {"ehc-hadd-nopref", SearchAlgorithm::EnforcedHillClimbing, HeuristicKind::HAdd, false, false,
     20},
    {"lama-first", SearchAlgorithm::LamaFirst, HeuristicKind::FF, true, false, 500, false, true},
    {"lama", SearchAlgorithm::LamaFirst, HeuristicKind::FF, true, false, 500, true, true},
};

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');)
    if (!part.empty()) parts.push_back(part);
  return parts;
}

// The problems of one domain folder, each with its domain file, in name order.
std::vector<std::pair<fs::path, fs::path>> problems_of(const fs::path& dir) {
  std::vector<std::pair<fs::path, fs::path>> out;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".pddl" || name.find("domain") != std::string::npos)
      continue;
    fs::path domain = dir / "domain.pddl";
    if (!fs::exists(domain)) domain = dir / (name.substr(0, name.find('-')) + "-domain.pddl");
    out.emplace_back(domain, entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::uint64_t plan_hash(const std::vector<OperatorId>& plan) {
  std::uint64_t h = 1469598103934665603ull;
  for (OperatorId op : plan) h = (h ^ op) * 1099511628211ull;
  return h;
}

void run_problem(const std::string& label, const GroundTask& task,
                 const std::vector<const Config*>& configs, std::uint64_t scale) {
  for (const Config* c : configs) {
    SearchOptions options;
    options.algorithm = c->algorithm;
    options.heuristic = c->heuristic;
    options.preferred_operators = c->preferred_operators;
    options.type_exploration = c->type_exploration;
    options.max_expansions = c->budget * scale;  // per iteration of an anytime search
    options.anytime = c->anytime;
    const SearchResult r = search(task, options);
    const SearchStatistics& s = r.statistics;
    std::cout << label << '\t' << c->name << '\t' << to_string(r.status) << '\t' << s.expanded
              << '\t' << s.generated << '\t' << s.evaluated << '\t' << s.reopened << '\t'
              << s.initial_h << '\t' << r.cost << '\t' << r.plan.size() << '\t' << std::hex
              << plan_hash(r.plan) << std::dec;
    if (c->anytime) {
      std::cout << "\tplans";
      for (const FoundPlan& p : r.plans) std::cout << ' ' << p.cost;
    }
    // A line as soon as it is known: one configuration of a large problem can take minutes,
    // and a run stopped part way keeps what it has done.
    std::cout << '\n' << std::flush;
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t scale = 1;
  std::vector<std::string> wanted_configs, positional;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--scale" && i + 1 < argc) {
      scale = std::stoull(argv[++i]);
    } else if (arg == "--configs" && i + 1 < argc) {
      wanted_configs = split(argv[++i]);
    } else {
      positional.push_back(arg);
    }
  }
  if (positional.empty()) {
    std::cerr << "usage: search_equivalence [--scale N] [--configs a,b] DIR [DOMAIN...]\n";
    return 2;
  }
  std::vector<const Config*> configs;
  for (const Config& c : kConfigs)
    if ((wanted_configs.empty() && !c.on_request) ||
        std::find(wanted_configs.begin(), wanted_configs.end(), c.name) != wanted_configs.end())
      configs.push_back(&c);
  const fs::path root = positional[0];
  std::vector<fs::path> domains;
  if (positional.size() > 1) {
    for (std::size_t i = 1; i < positional.size(); ++i) domains.push_back(root / positional[i]);
  } else {
    for (const auto& entry : fs::directory_iterator(root))
      if (entry.is_directory()) domains.push_back(entry.path());
    std::sort(domains.begin(), domains.end());
  }
  int failures = 0;
  for (const fs::path& dir : domains) {
    for (const auto& [domain, problem] : problems_of(dir)) {
      const std::string label = dir.filename().string() + "/" + problem.filename().string();
      try {
        GroundingResult grounding = ground(load_files(domain.string(), problem.string()));
        if (!grounding.task) {
          std::cout << label << "\tunsolvable by grounding\n";
          continue;
        }
        run_problem(label, *grounding.task, configs, scale);
      } catch (const std::exception& e) {
        std::cout << label << "\terror\t" << e.what() << '\n';
        ++failures;
      }
    }
  }
  return failures == 0 ? 0 : 1;
}
