#include "derived_atoms.hpp"

namespace lookahead::planner::validation {

DerivedAtoms::DerivedAtoms(const LiftedTask& task, const grammar::ast::Domain& domain,
                           const FormulaEvaluator& evaluator)
    : task_(task), evaluator_(evaluator) {
  for (const auto& axiom : domain.axioms) {
    const std::size_t p = task.find_predicate(axiom.predicate);
    if (p == task.predicates.size()) continue;  // translate() refused it already
    const std::uint32_t stratum = task.predicates[p].stratum;
    if (strata_.size() <= stratum) strata_.resize(stratum + 1);
    strata_[stratum].push_back(&axiom);
  }
}

// One pass of a rule over every assignment of its head; true when it added an atom.
bool DerivedAtoms::add_round(const grammar::ast::Axiom& axiom, std::set<GroundAtom>& state) const {
  const auto predicate = static_cast<PredicateId>(task_.find_predicate(axiom.predicate));
  std::vector<std::vector<ObjectId>> domains;
  for (const auto& parameter : axiom.parameters) {
    domains.push_back(evaluator_.objects_of(parameter.types));
    if (domains.back().empty()) return false;
  }
  bool added = false;
  std::vector<std::size_t> index(domains.size(), 0);
  Bindings bindings;
  for (;;) {
    GroundAtom head{predicate, {}};
    for (std::size_t k = 0; k < domains.size(); ++k) {
      head.arguments.push_back(domains[k][index[k]]);
      bindings[axiom.parameters[k].name] = domains[k][index[k]];
    }
    if (!state.count(head) && evaluator_.holds(axiom.body, bindings)) {
      state.insert(std::move(head));
      added = true;
    }
    // The next assignment, as an odometer.
    std::size_t k = 0;
    while (k < domains.size() && ++index[k] == domains[k].size()) index[k++] = 0;
    if (k == domains.size()) return added;
  }
}

void DerivedAtoms::add(std::set<GroundAtom>& state) const {
  for (const auto& rules : strata_) {
    for (bool changed = true; changed;) {
      changed = false;
      for (const auto* axiom : rules) changed = add_round(*axiom, state) || changed;
    }
  }
}

void DerivedAtoms::remove(std::set<GroundAtom>& state) const {
  for (auto it = state.begin(); it != state.end();) {
    it = task_.predicates[it->predicate].derived ? state.erase(it) : std::next(it);
  }
}

}  // namespace lookahead::planner::validation
