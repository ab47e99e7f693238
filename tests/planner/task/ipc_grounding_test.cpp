// Grounding of every problem in benchmarks/ipc (each exactly once), with structural checks
// on the result, and exact counts where they follow from a formula.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <span>

#include "../../project_paths.hpp"
#include "../../sanitized_run.hpp"
#include "lookahead/planner/planner.hpp"

namespace lookahead::planner {
namespace {

namespace fs = std::filesystem;
using lookahead::testing::kIpcDir;

// The domain file of a problem: domain.pddl, pNN-domain.pddl or domain_<problem>.
fs::path domain_of(const fs::path& problem) {
  const fs::path folder = problem.parent_path();
  if (fs::exists(folder / "domain.pddl")) return folder / "domain.pddl";
  const std::string name = problem.filename().string();
  const fs::path numbered = folder / (name.substr(0, name.find('-')) + "-domain.pddl");
  if (fs::exists(numbered)) return numbered;
  return folder / ("domain_" + name);
}

std::vector<fs::path> ipc_problems() {
  std::vector<fs::path> problems;
  for (const auto& folder : fs::directory_iterator(kIpcDir)) {
    if (!folder.is_directory()) continue;
    for (const auto& file : fs::directory_iterator(folder.path())) {
      const std::string name = file.path().filename().string();
      if (file.path().extension() == ".pddl" && name.find("domain") == std::string::npos) {
        problems.push_back(file.path());
      }
    }
  }
  std::sort(problems.begin(), problems.end());
  return problems;
}

bool sorted_unique(std::span<const FactId> facts, std::size_t num_facts) {
  for (std::size_t i = 0; i < facts.size(); ++i) {
    if (facts[i] >= num_facts) return false;
    if (i > 0 && facts[i - 1] >= facts[i]) return false;
  }
  return true;
}

TEST(IpcGrounding, EveryProblemGroundsToAWellFormedTask) {
  const auto problems = ipc_problems();
  ASSERT_GT(problems.size(), 400u);
  for (std::size_t i = 0; i < problems.size(); ++i) {
    if (!test_support::case_taken(int(i), 4)) continue;  // under the sanitizers: every fourth
    const auto& path = problems[i];
    SCOPED_TRACE(path.string());
    const PlanningProblem problem = load_files(domain_of(path).string(), path.string());
    GroundingStatistics stats;
    const GroundingResult grounded_task = ground(problem);
    stats = grounded_task.statistics;
    const GroundTask& task = grounded_task.task.value();
    // Every IPC task here is solvable, so no goal may be relaxed-unreachable.
    ASSERT_TRUE(stats.goal_relaxed_reachable);
    ASSERT_GT(task.operators.size(), 0u);
    ASSERT_EQ(stats.operators, task.operators.size());
    ASSERT_EQ(stats.fluent_facts, task.num_facts());
    ASSERT_LE(stats.fluent_facts, stats.reachable_atoms);
    const std::size_t n = task.num_facts();
    ASSERT_TRUE(sorted_unique(task.initial_state, n));
    ASSERT_TRUE(sorted_unique(task.goal, n));
    std::vector<std::string> names;
    names.reserve(task.operators.size());
    for (const auto& op : task.operators) {
      ASSERT_TRUE(sorted_unique(op.preconditions, n)) << op.name;
      ASSERT_TRUE(sorted_unique(op.add_effects, n)) << op.name;
      ASSERT_TRUE(sorted_unique(op.delete_effects, n)) << op.name;
      ASSERT_TRUE(sorted_unique(op.negative_preconditions, n)) << op.name;
      ASSERT_GE(op.cost, 0);
      for (FactId f : op.delete_effects) {
        ASSERT_FALSE(std::binary_search(op.add_effects.begin(), op.add_effects.end(), f));
      }
      names.push_back(op.name);
    }
    std::sort(names.begin(), names.end());
    ASSERT_EQ(std::adjacent_find(names.begin(), names.end()), names.end()) << "duplicate operator";
    std::vector<char> in_group(n, 0);
    for (const auto& group : task.mutex_groups) {
      ASSERT_GE(group.size(), 2u);
      for (FactId f : group) {
        ASSERT_LT(f, n);
        ASSERT_FALSE(in_group[f]) << "fact in two mutex groups";
        in_group[f] = 1;
      }
      // At most one fact of a group is true initially.
      std::size_t initially = 0;
      for (FactId f : group) {
        initially += std::binary_search(task.initial_state.begin(), task.initial_state.end(), f);
      }
      ASSERT_LE(initially, 1u);
    }
  }
}

TEST(IpcGrounding, ExactCountsFollowTheDomainStructure) {
  // gripper, n balls, 2 rooms, 2 grippers: facts at-robby 2 + at 2n + free 2 + carry 2n;
  // operators move 4 (from = to included, as in the domain) + pick 4n + drop 4n.
  {
    const auto problem = load_files((kIpcDir / "gripper/domain.pddl").string(),
                                    (kIpcDir / "gripper/prob01.pddl").string());
    const GroundTask task = ground(problem).task.value();
    const std::size_t n = 4;
    EXPECT_EQ(task.num_facts(), 4 * n + 4);
    EXPECT_EQ(task.operators.size(), 8 * n + 4);
    // (room ..), (ball ..), (gripper ..) are static and gone.
    for (const auto& name : task.fact_names) EXPECT_EQ(name.find("(room"), std::string::npos);
    // at-robby is a mutex group of the two rooms.
    auto id = [&](const std::string& name) {
      return static_cast<FactId>(
          std::find(task.fact_names.begin(), task.fact_names.end(), name) -
          task.fact_names.begin());
    };
    std::vector<FactId> robby = {id("(at-robby rooma)"), id("(at-robby roomb)")};
    std::sort(robby.begin(), robby.end());
    EXPECT_NE(std::find(task.mutex_groups.begin(), task.mutex_groups.end(), robby),
              task.mutex_groups.end());
  }
  // blocks with n blocks: on n^2 (the relaxation reaches (on a a)), ontable n, clear n,
  // holding n, handempty 1; pick-up n, put-down n, stack n^2, unstack n^2, less stack(x, x)
  // and unstack(x, x), which need two facts of the mutex group {clear x, on * x, holding x}.
  {
    const auto problem = load_files((kIpcDir / "blocks/domain.pddl").string(),
                                    (kIpcDir / "blocks/probBLOCKS-4-0.pddl").string());
    const GroundTask task = ground(problem).task.value();
    const std::size_t n = 4;
    EXPECT_EQ(task.num_facts(), n * n + 3 * n + 1);
    EXPECT_EQ(task.operators.size(), 2 * n * n);
  }
  // elevators has action costs from functions: every operator has the cost of its schema.
  {
    const auto problem = load_files((kIpcDir / "elevators-opt08-strips/domain.pddl").string(),
                                    (kIpcDir / "elevators-opt08-strips/p01.pddl").string());
    const GroundTask task = ground(problem).task.value();
    EXPECT_TRUE(task.has_action_costs);
    bool some_nonunit = false;
    for (const auto& op : task.operators) some_nonunit = some_nonunit || op.cost > 1;
    EXPECT_TRUE(some_nonunit);
  }
}

}  // namespace
}  // namespace lookahead::planner
