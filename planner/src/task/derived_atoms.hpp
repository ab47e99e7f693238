#pragma once
// The derived atoms of a state for the plan validator, from the domain's `(:derived ...)` rules
// as written (not from their normalised or ground form, which this checks): stratum by stratum,
// every rule under every assignment of typed objects to its head's variables is evaluated on
// the state by the FormulaEvaluator, adding the heads that hold, until nothing changes. A
// negated derived atom of a lower stratum is then final: negation by failure. Naive but
// independent; cost per state: rules x assignments x rounds.

#include <set>
#include <vector>

#include "formula_evaluator.hpp"

namespace lookahead::planner::validation {

class DerivedAtoms {
 public:
  DerivedAtoms(const LiftedTask& task, const grammar::ast::Domain& domain,
               const FormulaEvaluator& evaluator);
  // Adds the derived atoms that `state` implies to it (it must hold none yet). `state` is the
  // set the evaluator reads.
  void add(std::set<GroundAtom>& state) const;
  // Removes every derived atom from `state`.
  void remove(std::set<GroundAtom>& state) const;

 private:
  bool add_round(const grammar::ast::Axiom& axiom, std::set<GroundAtom>& state) const;

  const LiftedTask& task_;
  const FormulaEvaluator& evaluator_;
  std::vector<std::vector<const grammar::ast::Axiom*>> strata_;  // rules by stratum
};

}  // namespace lookahead::planner::validation
