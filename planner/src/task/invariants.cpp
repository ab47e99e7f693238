// See invariants.hpp.

#include "invariants.hpp"

#include <algorithm>
#include <map>
#include <queue>
#include <set>
#include <utility>

#include "lifted_invariants.hpp"

namespace lookahead::planner {

std::vector<std::vector<FactId>> verified_mutex_groups(const LiftedTask& lifted,
                                                       const GroundTask& task,
                                                       const std::vector<GroundAtom>& fact_atoms) {
  const std::size_t num_facts = task.num_facts();

  // Lifted candidates, and the single-predicate ones whatever the lifted check said: the
  // ground check may still accept some of their instances.
  std::set<LiftedInvariant> unique;
  for (auto& invariant : synthesize_lifted_invariants(lifted)) unique.insert(std::move(invariant));
  for (auto& invariant : single_predicate_candidates(lifted)) unique.insert(canonical(invariant));
  const std::vector<LiftedInvariant> invariants(unique.begin(), unique.end());

  // The parts of each predicate: (invariant, part).
  std::vector<std::vector<std::pair<std::uint32_t, const InvariantPart*>>> parts_of(
      lifted.predicates.size());
  for (std::uint32_t i = 0; i < invariants.size(); ++i) {
    for (const auto& part : invariants[i].parts) parts_of[part.predicate].emplace_back(i, &part);
  }

  // Ground groups: one per invariant and binding of its parameters.
  std::vector<std::map<std::vector<ObjectId>, std::uint32_t>> group_ids(invariants.size());
  std::vector<std::vector<FactId>> members;
  std::vector<std::vector<std::uint32_t>> groups_of(num_facts);
  std::vector<ObjectId> key;
  for (FactId f = 0; f < num_facts; ++f) {
    const GroundAtom& atom = fact_atoms[f];
    for (const auto& [i, part] : parts_of[atom.predicate]) {
      key.clear();
      for (auto position : part->parameter_positions) key.push_back(atom.arguments[position]);
      auto [it, inserted] = group_ids[i].emplace(key, static_cast<std::uint32_t>(members.size()));
      if (inserted) members.emplace_back();
      members[it->second].push_back(f);
      groups_of[f].push_back(it->second);
    }
  }

  // The ground check.
  const std::size_t num_groups = members.size();
  std::vector<char> valid(num_groups, 1);
  for (std::size_t g = 0; g < num_groups; ++g) valid[g] = members[g].size() >= 2;
  std::vector<std::uint32_t> initially_true(num_groups, 0);
  for (FactId f : task.initial_state) {
    for (auto g : groups_of[f]) {
      if (++initially_true[g] > 1) valid[g] = 0;
    }
  }
  // Per-operator scratch: required facts per group, groups balanced by a required and
  // deleted fact, adds per group. An operator that requires two facts of a group never
  // applies while the group's invariant holds, so it cannot break it and is skipped.
  std::vector<std::uint32_t> required_stamp(num_groups, UINT32_MAX);
  std::vector<std::uint32_t> required_count(num_groups, 0);
  std::vector<std::uint32_t> balanced_stamp(num_groups, UINT32_MAX);
  std::vector<std::uint32_t> add_stamp(num_groups, UINT32_MAX);
  for (std::uint32_t o = 0; o < task.operators.size(); ++o) {
    const auto& op = task.operators[o];
    for (FactId f : op.preconditions) {
      const bool deleted =
          std::binary_search(op.delete_effects.begin(), op.delete_effects.end(), f);
      for (auto g : groups_of[f]) {
        if (required_stamp[g] != o) {
          required_stamp[g] = o;
          required_count[g] = 0;
        }
        ++required_count[g];
        if (deleted) balanced_stamp[g] = o;
      }
    }
    for (FactId f : op.add_effects) {
      const bool required = std::binary_search(op.preconditions.begin(), op.preconditions.end(), f);
      for (auto g : groups_of[f]) {
        if (required_stamp[g] == o && required_count[g] >= 2) continue;  // never applicable
        if (add_stamp[g] == o) valid[g] = 0;  // two facts of the group added at once
        add_stamp[g] = o;
        if (!required && balanced_stamp[g] != o) valid[g] = 0;
      }
    }
  }
  std::vector<std::vector<FactId>> result;
  for (std::size_t g = 0; g < num_groups; ++g) {
    if (valid[g]) result.push_back(std::move(members[g]));
  }
  std::sort(result.begin(), result.end());
  result.erase(std::unique(result.begin(), result.end()), result.end());
  return result;
}

std::vector<std::vector<FactId>> disjoint_mutex_groups(
    const std::vector<std::vector<FactId>>& groups, std::size_t num_facts) {
  const std::size_t num_groups = groups.size();
  // Disjoint groups, lazily greedy: a group's count of free facts only shrinks, so a popped
  // entry whose count is still current is the largest.
  std::priority_queue<std::pair<std::size_t, std::uint32_t>> queue;  // (free facts, -index)
  for (std::uint32_t g = 0; g < num_groups; ++g) {
    queue.emplace(groups[g].size(), static_cast<std::uint32_t>(num_groups - g));
  }
  std::vector<char> assigned(num_facts, 0);
  std::vector<std::vector<FactId>> result;
  while (!queue.empty()) {
    const auto [size, inverted] = queue.top();
    queue.pop();
    const std::uint32_t g = static_cast<std::uint32_t>(num_groups - inverted);
    std::vector<FactId> group;
    for (FactId f : groups[g]) {
      if (!assigned[f]) group.push_back(f);
    }
    if (group.size() < 2) continue;
    if (group.size() < size) {
      queue.emplace(group.size(), inverted);
      continue;
    }
    for (FactId f : group) assigned[f] = 1;
    result.push_back(std::move(group));
  }
  return result;
}

std::size_t remove_operators_needing_mutex_facts(GroundTask& task,
                                                 const std::vector<std::vector<FactId>>& groups) {
  // Facts may be in several (overlapping) groups: fact -> its groups, as offset lists.
  std::vector<std::uint32_t> begin(task.num_facts() + 1, 0), of;
  for (const auto& group : groups)
    for (FactId f : group) ++begin[f + 1];
  for (std::size_t f = 0; f < task.num_facts(); ++f) begin[f + 1] += begin[f];
  of.resize(begin.back());
  {
    std::vector<std::uint32_t> next(begin.begin(), begin.end() - 1);
    for (std::uint32_t g = 0; g < groups.size(); ++g)
      for (FactId f : groups[g]) of[next[f]++] = g;
  }
  std::vector<std::size_t> seen_by(groups.size(), static_cast<std::size_t>(-1));
  auto needs_two = [&](const GroundOperator& op, std::size_t me) {
    for (FactId f : op.preconditions)
      for (std::uint32_t k = begin[f]; k < begin[f + 1]; ++k) {
        if (seen_by[of[k]] == me) return true;
        seen_by[of[k]] = me;
      }
    return false;
  };
  std::size_t kept = 0;
  for (std::size_t i = 0; i < task.operators.size(); ++i) {
    if (needs_two(task.operators[i], i)) continue;
    if (kept != i) task.operators[kept] = std::move(task.operators[i]);
    ++kept;
  }
  const std::size_t removed = task.operators.size() - kept;
  task.operators.resize(kept);
  return removed;
}

}  // namespace lookahead::planner
