#pragma once
// PDDL conditions and effects evaluated directly on a set of ground atoms, as the plan
// validator needs them: quantifiers range over the typed objects, `when` conditions and
// quantified effects are evaluated on the state before the action. Independent of the
// normalisation that translation and grounding do, so it checks them.

#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "lookahead/grammar/ast.hpp"
#include "lookahead/planner/lifted_task.hpp"

namespace lookahead::planner::validation {

using Bindings = std::unordered_map<std::string, ObjectId>;  // variable name -> object

class FormulaEvaluator {
 public:
  FormulaEvaluator(const LiftedTask& task, const std::set<GroundAtom>& state);

  bool holds(const grammar::ast::Condition& condition, Bindings& bindings) const;
  // The adds and deletes of `effect` in the state.
  void collect(const grammar::ast::Effect& effect, Bindings& bindings,
               std::vector<GroundAtom>& adds, std::vector<GroundAtom>& deletes) const;
  // The objects of a variable declared with `types` (none: every object).
  std::vector<ObjectId> objects_of(const std::vector<std::string>& types) const;

 private:
  ObjectId object(const grammar::ast::Term& term, const Bindings& bindings) const;
  GroundAtom atom(const grammar::ast::Atom& atom, const Bindings& bindings) const;
  bool quantified(const grammar::ast::Condition& condition, bool universal, Bindings& bindings) const;
  template <class Visit>
  void for_each_assignment(const std::vector<grammar::ast::TypedName>& variables, std::size_t k,
                           Bindings& bindings, Visit& visit) const;

  const LiftedTask& task_;
  const std::set<GroundAtom>& state_;
  std::unordered_map<std::string, ObjectId> objects_;
  std::unordered_map<std::string, PredicateId> predicates_;
};

}  // namespace lookahead::planner::validation
