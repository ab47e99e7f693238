// End to end: PDDL -> facade (load, ground) -> every search x heuristic -> plan validated on
// the lifted task by planner::validate(). A* with the admissible heuristics (blind, hmax,
// LM-cut) must agree on the cost and match benchmarks/ipc/optimal-costs.csv.

#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <map>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "lookahead/planner/planner.hpp"

namespace lookahead::planner {
namespace {

const std::string kSource = LOOKAHEAD_SOURCE_DIR;

struct Case {
  std::string domain;  // path relative to the repository
  std::string problem;
  std::string csv_key;  // "domain-folder,problem-file" in optimal-costs.csv, or empty
  // Full: every configuration, blind ones included. Otherwise only informed heuristics
  // (hadd, FF, LM-cut; blind, goal count and breadth-first take minutes on these).
  bool full = true;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.problem;
}

std::map<std::string, Cost> optimal_costs() {
  std::map<std::string, Cost> out;
  std::ifstream in(kSource + "/benchmarks/ipc/optimal-costs.csv");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream fields(line);
    std::string domain, problem, cost;
    std::getline(fields, domain, ',');
    std::getline(fields, problem, ',');
    std::getline(fields, cost, ',');
    out[domain + "," + problem] = std::stoll(cost);
  }
  return out;
}

Case ipc(const std::string& folder, const std::string& problem,
         const std::string& domain = "domain.pddl", bool full = true) {
  return {"benchmarks/ipc/" + folder + "/" + domain, "benchmarks/ipc/" + folder + "/" + problem,
          folder + "," + problem, full};
}

// Small problems of every IPC domain in the repository, and the project's own domains.
std::vector<Case> cases() {
  return {
      ipc("blocks", "probBLOCKS-4-0.pddl"),
      ipc("blocks", "probBLOCKS-5-1.pddl"),
      ipc("gripper", "prob01.pddl"),
      ipc("logistics00", "probLOGISTICS-4-2.pddl"),
      ipc("logistics98", "prob05.pddl", "domain.pddl", false),
      ipc("miconic", "s2-0.pddl"),
      ipc("miconic", "s3-0.pddl"),
      ipc("depot", "p01.pddl"),
      ipc("driverlog", "p01.pddl"),
      ipc("satellite", "p01-pfile1.pddl"),
      ipc("visitall-opt11-strips", "problem03-full.pddl"),
      ipc("elevators-opt08-strips", "p02.pddl", "domain.pddl", false),
      ipc("sokoban-opt08-strips", "p05.pddl", "domain.pddl", false),
      ipc("movie", "prob01.pddl"),
      ipc("psr-small", "p01-s2-n1-l2-f50.pddl", "p01-domain.pddl"),
      {"pddl/fruits/domain.pddl", "pddl/fruits/problem.pddl", ""},
      {"pddl/fruit-stacking/domain.pddl", "pddl/fruit-stacking/problem.pddl", ""},
      {"pddl/boxes-doors/domain.pddl", "pddl/boxes-doors/simple.pddl", ""},
      {"pddl/boxes-doors/domain.pddl", "pddl/boxes-doors/p01.pddl", ""},
  };
}

struct Config {
  SearchAlgorithm algorithm;
  HeuristicKind heuristic;
  bool preferred;
};

std::vector<Config> configs(bool full) {
  std::vector<Config> out;
  if (full) out.push_back({SearchAlgorithm::BreadthFirst, HeuristicKind::Blind, false});
  for (auto a :
       {SearchAlgorithm::AStar, SearchAlgorithm::WeightedAStar, SearchAlgorithm::EagerGreedy,
        SearchAlgorithm::LazyGreedy, SearchAlgorithm::EnforcedHillClimbing})
    for (auto h : {HeuristicKind::Blind, HeuristicKind::GoalCount, HeuristicKind::HMax,
                   HeuristicKind::HAdd, HeuristicKind::FF, HeuristicKind::LmCut})
      if (full || h == HeuristicKind::HAdd || h == HeuristicKind::FF || h == HeuristicKind::LmCut)
        out.push_back({a, h, true});
  // Preferred operators off, for the searches that use them.
  for (auto a : {SearchAlgorithm::EagerGreedy, SearchAlgorithm::LazyGreedy,
                 SearchAlgorithm::EnforcedHillClimbing})
    out.push_back({a, HeuristicKind::FF, false});
  return out;
}

class EndToEnd : public ::testing::TestWithParam<Case> {};

TEST_P(EndToEnd, EverySearchAndHeuristicGivesAValidPlan) {
  const Case& c = GetParam();
  const PlanningProblem problem = load_files(kSource + "/" + c.domain, kSource + "/" + c.problem);
  const GroundTask task = ground(problem).task.value();
  const auto optimal = optimal_costs();
  std::optional<Cost> admissible_cost;
  for (const Config& config : configs(c.full)) {
    SolveOptions options;
    options.search.algorithm = config.algorithm;
    options.search.heuristic = config.heuristic;
    options.search.preferred_operators = config.preferred;
    options.search.time_limit = std::chrono::seconds(20);
    const std::string name = to_string(config.algorithm) + "/" + to_string(config.heuristic) +
                             (config.preferred ? "" : "/no-pref");
    const SolveResult result = solve(task, options);
    if (config.algorithm == SearchAlgorithm::EnforcedHillClimbing &&
        result.status == SearchStatus::Exhausted)
      continue;  // incomplete search: may get stuck, never wrong
    ASSERT_EQ(result.status, SearchStatus::Solved) << c.problem << " " << name;
    const ValidationResult validation = validate(problem, result.plan.steps);
    EXPECT_TRUE(validation.valid) << c.problem << " " << name << ": " << validation.message;
    EXPECT_EQ(validation.cost, result.plan.cost) << c.problem << " " << name;
    if (config.algorithm == SearchAlgorithm::AStar &&
        (config.heuristic == HeuristicKind::Blind || config.heuristic == HeuristicKind::HMax ||
         config.heuristic == HeuristicKind::LmCut)) {
      if (!admissible_cost) admissible_cost = result.plan.cost;
      EXPECT_EQ(result.plan.cost, *admissible_cost) << c.problem << " " << name;
      auto it = optimal.find(c.csv_key);
      if (it != optimal.end()) {
        EXPECT_EQ(result.plan.cost, it->second) << c.problem << " " << name;
      }
    }
  }
  EXPECT_TRUE(admissible_cost.has_value());
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  std::string name = info.param.problem;
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Problems, EndToEnd, ::testing::ValuesIn(cases()), case_name);

TEST(EndToEndLimits, UnsolvableOnlyBySearchIsReportedAsUnsolvable) {
  // Two blocks, the goal is a cycle: (on a b) and (on b a) at once. The relaxation reaches
  // both atoms, so only exhaustive search proves it unsolvable.
  const std::string domain = kSource + "/benchmarks/ipc/blocks/domain.pddl";
  std::ifstream in(domain);
  std::stringstream text;
  text << in.rdbuf();
  const std::string problem_text =
      "(define (problem cycle) (:domain BLOCKS) (:objects a b)"
      " (:init (clear a) (clear b) (ontable a) (ontable b) (handempty))"
      " (:goal (and (on a b) (on b a))))";
  const PlanningProblem problem = load_strings(text.str(), problem_text);
  const GroundTask task = ground(problem).task.value();
  for (auto a :
       {SearchAlgorithm::BreadthFirst, SearchAlgorithm::AStar, SearchAlgorithm::EagerGreedy,
        SearchAlgorithm::LazyGreedy, SearchAlgorithm::WeightedAStar}) {
    SolveOptions options;
    options.search.algorithm = a;
    options.search.heuristic = HeuristicKind::LmCut;
    EXPECT_EQ(solve(task, options).status, SearchStatus::Unsolvable) << to_string(a);
  }
}

TEST(EndToEndLimits, TimeLimitStopsABigBlindSearch) {
  const PlanningProblem problem = load_files(kSource + "/benchmarks/ipc/gripper/domain.pddl",
                                             kSource + "/benchmarks/ipc/gripper/prob07.pddl");
  SolveOptions options;
  options.search.algorithm = SearchAlgorithm::AStar;
  options.search.heuristic = HeuristicKind::Blind;
  options.search.time_limit = std::chrono::milliseconds(300);
  const auto start = std::chrono::steady_clock::now();
  const SolveResult result = solve(problem, options);
  EXPECT_EQ(result.status, SearchStatus::OutOfTime);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 3.0);
}

}  // namespace
}  // namespace lookahead::planner
