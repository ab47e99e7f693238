#pragma once
// Lifted invariant candidates, in the spirit of Helmert 2009 ("Concise finite-domain
// representations for PDDL planning tasks", monotonicity invariants).
//
// An invariant has k parameters and a set of parts, one per predicate. A part says at which
// argument position of its predicate each invariant parameter sits; the at most one other
// position is "counted". An instance of the invariant fixes the parameters to objects; its
// facts are all atoms of its parts that agree with them. The claim is that at most one fact
// of each instance is true in every reachable state, e.g. in blocks, for each block X:
// {(on X ?y), (ontable X), (holding X)}.
//
// Synthesis starts from every fluent predicate with no or one counted position and checks
// each action schema: a schema is "too heavy" when it may add two facts of one instance
// (the candidate is dropped), "unbalanced" when it adds a fact of an instance without
// requiring and deleting another fact of the same instance (the candidate is refined by
// adding a part made from one of the schema's required delete effects). Matching is
// syntactic on schema terms, which errs towards rejecting. The result is only a candidate
// list: every ground group is verified on the ground task afterwards (invariants.cpp), so a
// mistake here costs compression, never soundness.
//
// Limits bound the work: at most `max_parts` parts per invariant, `max_candidates`
// candidates examined and `max_schema_checks` schema checks, so synthesis always ends
// quickly. Candidates are examined breadth-first: smaller invariants come first.

#include <cstdint>
#include <vector>

#include "lookahead/planner/lifted_task.hpp"

namespace lookahead::planner {

struct InvariantPart {
  PredicateId predicate = 0;
  // parameter_positions[j]: the argument position of invariant parameter j.
  std::vector<std::uint32_t> parameter_positions;
  std::int32_t counted_position = -1;  // -1: every position is a parameter
  auto operator<=>(const InvariantPart&) const = default;
};

struct LiftedInvariant {
  std::uint32_t num_parameters = 0;
  std::vector<InvariantPart> parts;  // sorted by predicate; predicates are distinct
  auto operator<=>(const LiftedInvariant&) const = default;
};

struct InvariantSynthesisLimits {
  std::size_t max_parts = 4;
  std::size_t max_candidates = 2000;
  // Candidate x relevant-schema checks; bounds the cost on tasks given as thousands of
  // already-ground schemas (psr-small).
  std::size_t max_schema_checks = 100000;
};

// The same invariant with its parts sorted and its parameters numbered in order of first
// appearance, so equal invariants compare equal.
LiftedInvariant canonical(LiftedInvariant invariant);

// One-part candidates: every fluent predicate with exactly one counted position.
std::vector<LiftedInvariant> single_predicate_candidates(const LiftedTask& task);

// Candidates that no schema makes too heavy or unbalanced (canonical, unique, sorted).
std::vector<LiftedInvariant> synthesize_lifted_invariants(
    const LiftedTask& task, const InvariantSynthesisLimits& limits = {});

}  // namespace lookahead::planner
