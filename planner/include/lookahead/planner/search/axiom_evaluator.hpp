#pragma once
// Derived facts of a state from its basic facts: the ground axioms (ground_task.hpp) evaluated
// stratum by stratum to their least fixed point, as Fast Downward's AxiomEvaluator does.
//
// Each axiom counts its unsatisfied body literals. The true basic facts are queued first; a
// popped fact decrements the axioms having it in their positive body, and an axiom reaching
// zero derives its head, which is queued in turn. Axioms may fire before their stratum's turn:
// their positive bodies are monotone, and their negated derived literals, all of lower strata,
// only count as satisfied once those strata are complete. After the queue runs dry, the derived
// facts of stratum s still false are final (negation by failure) and satisfy the literals
// `(not f)` of higher strata; then the queue runs again for stratum s + 1. A negated basic fact
// is known from the start, so an axiom with a true one is disabled for the state.
//
// Cost per state: the words of the state, its true facts and the axioms' literals; nothing for a
// task without axioms, whose users never construct one.
//
// Not thread-safe: evaluate() uses scratch space of the evaluator.
//
// Exceptions: the constructor throws std::invalid_argument for an axiom whose facts are out of
//  range or whose head is not a derived fact; evaluate() throws nothing.

#include <cstdint>
#include <vector>

#include "lookahead/planner/ground_task.hpp"

namespace lookahead::planner {

class AxiomEvaluator {
 public:
  explicit AxiomEvaluator(const GroundTask& task);
  // Replaces the derived facts of the fact bitset (task.num_facts() bits) by those its basic
  // facts imply.
  void evaluate(std::uint64_t* fact_bits) const;

 private:
  void fire(std::uint32_t axiom, std::uint64_t* fact_bits) const;
  void drain(std::uint64_t* fact_bits) const;

  std::vector<FactId> derived_;
  std::vector<std::uint64_t> derived_mask_;  // per word of a state: the derived facts' bits
  std::vector<FactId> head_;                 // by axiom
  std::vector<std::int32_t> initial_count_;  // by axiom: positive body + negated derived facts
  // negative basic body facts of axiom a: basic_neg_[basic_neg_begin_[a] .. [a + 1])
  std::vector<std::uint32_t> basic_neg_begin_;
  std::vector<FactId> basic_neg_;
  std::vector<std::uint32_t> with_basic_neg_;  // the axioms that have negated basic facts
  std::vector<std::uint32_t> unconditional_;   // those with no counted literal (may fire at once)
  // by fact: the axioms with it in their positive body, and those with (not fact) in it
  std::vector<std::uint32_t> pos_begin_, pos_axioms_;
  std::vector<std::uint32_t> nbf_begin_, nbf_axioms_;
  // by stratum: its derived facts, stratum_facts_[stratum_begin_[s] .. [s + 1])
  std::vector<std::uint32_t> stratum_begin_;
  std::vector<FactId> stratum_facts_;

  mutable std::vector<std::int32_t> count_;
  mutable std::vector<FactId> queue_;
};

}  // namespace lookahead::planner
