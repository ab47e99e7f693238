#pragma once
// Mutex groups from invariant synthesis, verified on the ground task.
//
// Candidates come from the lifted synthesis of lifted_invariants.hpp (multi-predicate
// monotonicity invariants in the spirit of Helmert 2009, e.g. in blocks, for each block X
// {(on X ?y), (ontable X), (holding X)}), plus every single predicate with one counted
// argument. Each candidate is instantiated into ground groups: the facts of its parts that
// agree on the invariant's parameters. The lifted check is only a filter; the ground check
// decides. A ground group is accepted when at most one of its facts is true initially and
// every operator that adds a fact of the group adds only one, and either requires that fact
// already or requires and deletes another fact of the group. By induction over any path,
// at most one fact of an accepted group is true in every reachable state.
//
// Accepted groups are made disjoint greedily: repeatedly the group with the most facts not
// yet taken keeps them; groups left with fewer than two facts are dropped.

#include <vector>

#include "lookahead/planner/ground_task.hpp"
#include "lookahead/planner/lifted_task.hpp"

namespace lookahead::planner {

// Every accepted ground group of at least two facts (sorted facts; groups may overlap).
// `fact_atoms[f]` is the lifted atom of fact f of `task`, grounded from `lifted`.
std::vector<std::vector<FactId>> verified_mutex_groups(const LiftedTask& lifted,
                                                       const GroundTask& task,
                                                       const std::vector<GroundAtom>& fact_atoms);

// Greedy disjoint subsets of `groups`, most facts first; each has at least two facts.
std::vector<std::vector<FactId>> disjoint_mutex_groups(
    const std::vector<std::vector<FactId>>& groups, std::size_t num_facts);

// Removes the operators that require two facts of one group (from verified_mutex_groups, so
// at most one of them is ever true): they can never be applied, yet the delete relaxation
// would use them. Keeps the others in order; returns how many were removed. (Scanalyzer
// p03 of pddl/ipc-extra: 36,280 of 61,760 operators; blocks: stack(x, x), unstack(x, x).)
std::size_t remove_operators_needing_mutex_facts(GroundTask& task,
                                                 const std::vector<std::vector<FactId>>& groups);

}  // namespace lookahead::planner
