// Invariant synthesis: the multi-predicate mutex groups found on blocks, gripper and depot,
// and that every accepted group is really mutex in the states a bounded breadth-first search
// reaches on small IPC problems.

#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <unordered_set>

#include "../../project_paths.hpp"
#include "invariants.hpp"
#include "lifted_invariants.hpp"
#include "lookahead/planner/planner.hpp"
#include "lookahead/planner/search/state_registry.hpp"

namespace lookahead::planner {
namespace {

namespace fs = std::filesystem;
using lookahead::testing::kIpcDir;

struct Loaded {
  LiftedTask lifted;
  GroundTask task;
  std::vector<GroundAtom> fact_atoms;
};

// The lifted atom of each fact, read back from its name "(pred a b)".
std::vector<GroundAtom> atoms_of(const LiftedTask& lifted, const GroundTask& task) {
  std::vector<GroundAtom> atoms;
  for (const auto& name : task.fact_names) {
    std::istringstream words(name.substr(1, name.size() - 2));
    std::string word;
    words >> word;
    GroundAtom atom;
    atom.predicate = static_cast<PredicateId>(lifted.find_predicate(word));
    while (words >> word) atom.arguments.push_back(static_cast<ObjectId>(lifted.find_object(word)));
    atoms.push_back(std::move(atom));
  }
  return atoms;
}

Loaded load(const std::string& domain, const std::string& problem) {
  const auto parsed = load_files((kIpcDir / domain / "domain.pddl").string(),
                                 (kIpcDir / domain / problem).string());
  Loaded result;
  result.lifted = translate(parsed.domain, parsed.problem);
  result.task = ground(result.lifted).task.value();
  result.fact_atoms = atoms_of(result.lifted, result.task);
  return result;
}

using NameSet = std::set<std::string>;

FactId fact_named(const GroundTask& task, const std::string& name) {
  return static_cast<FactId>(std::find(task.fact_names.begin(), task.fact_names.end(), name) -
                             task.fact_names.begin());
}

std::set<NameSet> named(const GroundTask& task, const std::vector<std::vector<FactId>>& groups) {
  std::set<NameSet> result;
  for (const auto& group : groups) {
    NameSet names;
    for (FactId f : group) names.insert(task.fact_names[f]);
    result.insert(std::move(names));
  }
  return result;
}

std::set<NameSet> verified(const Loaded& loaded) {
  return named(loaded.task, verified_mutex_groups(loaded.lifted, loaded.task, loaded.fact_atoms));
}

// "on[0,c1] ontable[0] holding[0]": each part's parameter positions and counted position.
std::set<std::string> rendered(const LiftedTask& lifted,
                               const std::vector<LiftedInvariant>& invariants) {
  std::set<std::string> result;
  for (const auto& invariant : invariants) {
    std::string text;
    for (const auto& part : invariant.parts) {
      if (!text.empty()) text += ' ';
      text += lifted.predicates[part.predicate].name;
      text += '[';
      for (std::size_t j = 0; j < part.parameter_positions.size(); ++j) {
        if (j) text += ',';
        text += std::to_string(part.parameter_positions[j]);
      }
      if (part.counted_position >= 0) {
        if (!part.parameter_positions.empty()) text += ',';
        text += 'c';
        text += std::to_string(part.counted_position);
      }
      text += ']';
    }
    result.insert(text);
  }
  return result;
}

// Every operator applicable in `state` (preconditions true, negative ones false).
bool applicable(const GroundOperator& op, const std::vector<char>& state) {
  for (FactId f : op.preconditions) {
    if (!state[f]) return false;
  }
  for (FactId f : op.negative_preconditions) {
    if (state[f]) return false;
  }
  return true;
}

// Breadth-first search over at most `limit` states; every group must have at most one true
// fact in each of them. Returns the number of states visited.
std::size_t check_groups_on_reached_states(const GroundTask& task,
                                           const std::vector<std::vector<FactId>>& groups,
                                           std::size_t limit) {
  std::vector<char> initial(task.num_facts(), 0);
  for (FactId f : task.initial_state) initial[f] = 1;
  auto key = [](const std::vector<char>& state) { return std::string(state.begin(), state.end()); };
  std::unordered_set<std::string> seen{key(initial)};
  std::deque<std::vector<char>> queue{initial};
  std::size_t visited = 0;
  while (!queue.empty() && visited < limit) {
    const std::vector<char> state = std::move(queue.front());
    queue.pop_front();
    ++visited;
    for (const auto& group : groups) {
      std::size_t true_facts = 0;
      for (FactId f : group) true_facts += state[f];
      if (true_facts > 1) {
        ADD_FAILURE() << "group with " << task.fact_names[group[0]] << " has " << true_facts
                      << " true facts in a reachable state";
        return visited;
      }
    }
    for (const auto& op : task.operators) {
      if (!applicable(op, state)) continue;
      std::vector<char> next = state;
      for (FactId f : op.delete_effects) next[f] = 0;
      for (FactId f : op.add_effects) next[f] = 1;
      if (seen.insert(key(next)).second) queue.push_back(std::move(next));
    }
  }
  return visited;
}

TEST(Invariants, BlocksFindsTheThreeFamiliesOfFastDownward) {
  const Loaded blocks = load("blocks", "probBLOCKS-4-0.pddl");
  const auto lifted = rendered(blocks.lifted, synthesize_lifted_invariants(blocks.lifted));
  EXPECT_TRUE(lifted.count("handempty[] holding[c0]")) << "handempty / holding ?x";
  EXPECT_TRUE(lifted.count("on[0,c1] ontable[0] holding[0]")) << "where block X is";
  EXPECT_TRUE(lifted.count("on[1,c0] clear[0] holding[0]")) << "what is on block Y";
  const auto groups = verified(blocks);
  EXPECT_TRUE(
      groups.count({"(handempty)", "(holding a)", "(holding b)", "(holding c)", "(holding d)"}));
  EXPECT_TRUE(
      groups.count({"(on a a)", "(on a b)", "(on a c)", "(on a d)", "(ontable a)", "(holding a)"}));
  EXPECT_TRUE(
      groups.count({"(clear b)", "(on a b)", "(on b b)", "(on c b)", "(on d b)", "(holding b)"}));
  // 4 disjoint groups of 6 facts (3 bits each) + 4 clear + handempty: 17 bits, was 29.
  EXPECT_EQ(blocks.task.num_facts(), 29u);
  EXPECT_LE(StatePacker(blocks.task).packed_bits(), 17u);
}

TEST(Invariants, GripperFindsBallAndGripperGroups) {
  const Loaded gripper = load("gripper", "prob01.pddl");
  const auto lifted = rendered(gripper.lifted, synthesize_lifted_invariants(gripper.lifted));
  EXPECT_TRUE(lifted.count("at[0,c1] carry[0,c1]")) << "where ball B is";
  EXPECT_TRUE(lifted.count("free[0] carry[1,c0]")) << "what gripper G holds";
  const auto groups = verified(gripper);
  EXPECT_TRUE(groups.count(
      {"(at ball1 rooma)", "(at ball1 roomb)", "(carry ball1 left)", "(carry ball1 right)"}));
  EXPECT_TRUE(groups.count({"(free left)", "(carry ball1 left)", "(carry ball2 left)",
                            "(carry ball3 left)", "(carry ball4 left)"}));
  EXPECT_TRUE(groups.count({"(at-robby rooma)", "(at-robby roomb)"}));
  EXPECT_LE(StatePacker(gripper.task).packed_bits(), 16u);  // 20 facts
}

TEST(Invariants, DepotFindsCrateHoistAndSurfaceGroups) {
  const Loaded depot = load("depot", "p01.pddl");
  const auto groups = verified(depot);
  // A crate is at a place, in a truck or lifted (on a surface is a second, separate fact:
  // a crate on a pallet is also at the pallet's place).
  EXPECT_TRUE(
      groups.count({"(at crate0 depot0)", "(at crate0 distributor0)", "(at crate0 distributor1)",
                    "(in crate0 truck0)", "(in crate0 truck1)", "(lifting hoist0 crate0)",
                    "(lifting hoist1 crate0)", "(lifting hoist2 crate0)"}));
  EXPECT_TRUE(groups.count({"(on crate0 crate0)", "(on crate0 crate1)", "(on crate0 pallet0)",
                            "(on crate0 pallet1)", "(on crate0 pallet2)", "(in crate0 truck0)",
                            "(in crate0 truck1)", "(lifting hoist0 crate0)",
                            "(lifting hoist1 crate0)", "(lifting hoist2 crate0)"}));
  EXPECT_TRUE(
      groups.count({"(available hoist1)", "(lifting hoist1 crate0)", "(lifting hoist1 crate1)"}));
  EXPECT_TRUE(groups.count({"(clear pallet2)", "(on crate0 pallet2)", "(on crate1 pallet2)"}));
  EXPECT_TRUE(groups.count({"(clear crate1)", "(on crate0 crate1)", "(on crate1 crate1)",
                            "(in crate1 truck0)", "(in crate1 truck1)", "(lifting hoist0 crate1)",
                            "(lifting hoist1 crate1)", "(lifting hoist2 crate1)"}));
  EXPECT_LE(StatePacker(depot.task).packed_bits(), 24u);  // 40 facts
}

TEST(Invariants, EveryAcceptedGroupIsMutexInReachedStates) {
  const std::vector<std::pair<std::string, std::string>> problems = {
      {"blocks", "probBLOCKS-4-0.pddl"},
      {"gripper", "prob01.pddl"},
      {"depot", "p01.pddl"},
      {"logistics98", "prob01.pddl"},
      {"miconic", "s2-0.pddl"},
      {"satellite", "p01-pfile1.pddl"},
      {"driverlog", "p01.pddl"},
      {"logistics00", "probLOGISTICS-4-0.pddl"}};
  for (const auto& [domain, problem] : problems) {
    SCOPED_TRACE(domain + "/" + problem);
    const Loaded loaded = load(domain, problem);
    const auto groups = verified_mutex_groups(loaded.lifted, loaded.task, loaded.fact_atoms);
    ASSERT_FALSE(groups.empty());
    EXPECT_GT(check_groups_on_reached_states(loaded.task, groups, 20000), 50u);
    // The disjoint groups the packer gets are subsets of accepted ones.
    for (const auto& group : loaded.task.mutex_groups) {
      EXPECT_TRUE(std::any_of(groups.begin(), groups.end(), [&](const auto& accepted) {
        return std::includes(accepted.begin(), accepted.end(), group.begin(), group.end());
      }));
    }
  }
}

TEST(Invariants, GroundCheckRejectsAGroupTrueTwiceInitially) {
  // The lifted invariant "a ball is in one room or held" holds for the schemas, but the
  // initial state puts ball b1 in both rooms: its group must not be accepted.
  const std::string domain = R"((define (domain balls) (:requirements :strips :typing)
    (:types ball room)
    (:predicates (at ?b - ball ?r - room) (carry ?b - ball) (free))
    (:action pick :parameters (?b - ball ?r - room) :precondition (and (at ?b ?r) (free))
      :effect (and (carry ?b) (not (at ?b ?r)) (not (free))))
    (:action drop :parameters (?b - ball ?r - room) :precondition (carry ?b)
      :effect (and (at ?b ?r) (free) (not (carry ?b))))))";
  const std::string problem = R"((define (problem two) (:domain balls)
    (:objects b1 b2 - ball r1 r2 - room) (:init (at b1 r1) (at b1 r2) (at b2 r1) (free))
    (:goal (at b2 r2))))";
  const auto parsed = load_strings(domain, problem);
  Loaded loaded;
  loaded.lifted = translate(parsed.domain, parsed.problem);
  loaded.task = ground(loaded.lifted).task.value();
  loaded.fact_atoms = atoms_of(loaded.lifted, loaded.task);
  const auto lifted = rendered(loaded.lifted, synthesize_lifted_invariants(loaded.lifted));
  EXPECT_TRUE(lifted.count("at[0,c1] carry[0]"));
  const auto groups = verified(loaded);
  EXPECT_TRUE(groups.count({"(at b2 r1)", "(at b2 r2)", "(carry b2)"}));
  EXPECT_FALSE(groups.count({"(at b1 r1)", "(at b1 r2)", "(carry b1)"}));
  for (const auto& group : loaded.task.mutex_groups) {
    EXPECT_FALSE(std::find(group.begin(), group.end(), fact_named(loaded.task, "(at b1 r1)")) !=
                     group.end() &&
                 std::find(group.begin(), group.end(), fact_named(loaded.task, "(at b1 r2)")) !=
                     group.end());
  }
  check_groups_on_reached_states(
      loaded.task, verified_mutex_groups(loaded.lifted, loaded.task, loaded.fact_atoms), 1000);
}

TEST(Invariants, StackOnItselfDoesNotBreakTheClearGroup) {
  // stack(a, a) is relaxed-reachable and adds (on a a) and (clear a) at once, but it
  // requires (holding a) and (clear a), two facts of the group: it never applies. The group
  // is verified, and grounding then drops stack(a, a) and unstack(a, a) (which requires
  // (on a a) and (clear a)).
  const Loaded blocks = load("blocks", "probBLOCKS-4-0.pddl");
  EXPECT_TRUE(verified(blocks).count(
      {"(clear a)", "(on a a)", "(on b a)", "(on c a)", "(on d a)", "(holding a)"}));
  for (const char* name : {"stack a a", "unstack a a"})
    EXPECT_EQ(std::find_if(blocks.task.operators.begin(), blocks.task.operators.end(),
                           [&](const auto& op) { return op.name == name; }),
              blocks.task.operators.end())
        << name;
  EXPECT_NE(std::find_if(blocks.task.operators.begin(), blocks.task.operators.end(),
                         [](const auto& op) { return op.name == "stack a b"; }),
            blocks.task.operators.end());
}

TEST(Invariants, OperatorsNeedingTwoFactsOfAGroupAreRemoved) {
  GroundTask task;
  task.fact_names = {"(p)", "(q)", "(r)", "(s)"};
  auto op = [&](const char* name, std::vector<FactId> pre) {
    GroundOperator o;
    o.name = name;
    o.preconditions = pre;
    o.add_effects = {3};
    task.operators.push_back(o);
  };
  op("pq", {0, 1});  // p and q are in group 0
  op("pr", {0, 2});
  op("qr", {1, 2});  // q and r are in group 1 (groups overlap)
  op("p", {0});
  op("none", {});
  EXPECT_EQ(remove_operators_needing_mutex_facts(task, {{0, 1}, {1, 2}}), 2u);
  std::vector<std::string> names;
  for (const auto& o : task.operators) names.push_back(o.name);
  EXPECT_EQ(names, (std::vector<std::string>{"pr", "p", "none"}));
}

}  // namespace
}  // namespace lookahead::planner
