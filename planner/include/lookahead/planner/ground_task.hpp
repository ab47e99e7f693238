#pragma once
// The grounded task (STRIPS plus conditional effects and axioms): what search and heuristics
// work on.
//
// Facts are dense ids 0..num_facts-1 and are exactly the bit positions of a packed state.
// Only fluent facts appear: static facts were evaluated away during grounding, facts that
// are always true were dropped from preconditions and goals. Operators carry sorted,
// duplicate-free fact lists. Costs are non-negative integers (1 for every operator of a
// unit-cost task). An operator's fact lists are FactLists (fact_list.hpp): short lists live
// inside the operator, so a million operators are not four million heap blocks.
//
// Identity is structural: each fact is a ground atom (predicate id, object ids) and each
// operator a schema id with argument object ids, named through the task's SymbolTable. The
// strings (fact_names, GroundOperator::name) are rendered once, for output and messages only;
// plans and predicted states are built from the ids.
//
// Exceptions: none: plain data.

#include <cstdint>
#include <string>
#include <vector>

#include "lookahead/planner/fact_list.hpp"

namespace lookahead::planner {

using OperatorId = std::uint32_t;
using Cost = std::int64_t;
using ObjectId = std::uint32_t;
using PredicateId = std::uint32_t;
using SchemaId = std::uint32_t;

// A ground atom: a predicate applied to objects.
struct GroundAtom {
  PredicateId predicate = 0;
  std::vector<ObjectId> arguments;
  auto operator<=>(const GroundAtom&) const = default;
};

// The names behind the ids, from the lifted task (empty for a task built by hand).
struct SymbolTable {
  std::vector<std::string> predicates;  // by PredicateId
  std::vector<std::string> objects;     // by ObjectId
  std::vector<std::string> schemas;     // by SchemaId
};

// Adds and deletes that happen when the conditions hold in the state the operator is
// applied in (never both empty: an unconditional effect is in the operator's own lists).
struct GroundConditionalEffect {
  FactList conditions;           // must be true, sorted
  FactList negative_conditions;  // must be false, sorted
  FactList add_effects;
  FactList delete_effects;
};

// Applying an operator: every effect whose conditions hold in the old state fires; all
// deletes happen first, then all adds (an atom both added and deleted ends up true).
struct GroundOperator {
  std::string name;                         // "pick-up b1 l1", rendered for output
  SchemaId schema = 0;                      // with the task's symbols: what this operator is
  FactList arguments;                       // its arguments' ObjectIds (the same inline vector)
  FactList preconditions;                   // must be true
  FactList negative_preconditions;          // must be false
  FactList add_effects;
  FactList delete_effects;                  // never overlaps add_effects (add wins)
  std::vector<GroundConditionalEffect> conditional_effects;  // empty for STRIPS operators
  Cost cost = 1;
  bool reaches_goal = false;  // achieves a disjunctive goal: cost 0, not a step of plans
};

// A ground axiom (PDDL 2.2 derived predicates): in every state, the head (a derived fact) holds
// when every body fact holds and no negative body fact does, evaluated stratum by stratum to
// a fixed point (axiom_evaluator.hpp). A derived fact in negative_body is of a lower stratum.
struct GroundAxiom {
  FactList body;           // must be true, sorted
  FactList negative_body;  // must be false, sorted
  FactId head = 0;
  std::uint32_t stratum = 0;
};

struct GroundTask {
  SymbolTable symbols;
  std::vector<GroundAtom> fact_atoms;       // by FactId (empty for a task built by hand)
  std::vector<std::string> fact_names;      // "(on a b)", rendered for output
  std::vector<GroundOperator> operators;
  std::vector<FactId> initial_state;        // the facts true initially, sorted
  std::vector<FactId> goal;                 // must be true, sorted
  std::vector<FactId> negative_goal;        // must be false, sorted
  bool has_action_costs = false;            // true when the metric is (total-cost)
  // Groups of facts of which at most one is true in any reachable state (from invariant
  // synthesis); may be empty. Every fact is in at most one group. Used to pack states.
  std::vector<std::vector<FactId>> mutex_groups;
  // Every verified invariant group, overlapping (a fact may be in several): the mutex relation
  // that the disjoint groups above keep only part of. Used by the landmark orderings; may be
  // empty (then mutex_groups stand in).
  std::vector<std::vector<FactId>> mutex_invariants;
  // Derived predicates: the facts that axioms define (sorted; never in initial_state nor in an
  // effect, and not stored by the state registry, which keeps only the other, basic facts),
  // and the ground axioms, sorted by stratum. Both empty for a task without `:derived`.
  std::vector<FactId> derived_facts;
  std::vector<GroundAxiom> axioms;
  // Complements of facts that operators or the goal need false (sorted): each true exactly
  // when its fact is false, so negative conditions become positive ones that the relaxation
  // heuristics see. Named "(not ATOM)"; fact_atoms holds the atom it negates. Empty for a task
  // built by hand and for tasks with conditional effects or derived predicates.
  std::vector<FactId> negated_facts;

  std::size_t num_facts() const { return fact_names.size(); }
  bool has_conditional_effects() const;  // some operator has conditional effects
  bool has_axioms() const { return !derived_facts.empty(); }
  bool is_negated_fact(FactId f) const;  // one of negated_facts
};

}  // namespace lookahead::planner
