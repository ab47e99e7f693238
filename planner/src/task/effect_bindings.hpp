#pragma once
// The bindings of a conditional effect's variables for one action instance, as grounding
// and validation enumerate them: every assignment of objects to the effect's variables
// under which its equalities and inequalities hold and its static literals are true.
// Fluent literals are left to the caller.

#include <functional>
#include <span>
#include <vector>

#include "lookahead/planner/lifted_task.hpp"

namespace lookahead::planner::grounding {

inline ObjectId term_value(const LiftedTerm& term, const ObjectId* binding) {
  return term.kind == LiftedTerm::Kind::Object ? term.index : binding[term.index];
}

// Whether a static atom (bound by `binding`) is true; supplied by the caller.
using StaticTest = std::function<bool(const LiftedAtom&, const ObjectId*)>;

class EffectBindings {
 public:
  EffectBindings(const LiftedTask& task, StaticTest is_true) : task_(task), is_true_(std::move(is_true)) {}

  // Calls visit(binding) per binding; binding = the action's arguments, then the variables.
  template <class Visit>
  void for_each(const LiftedConditionalEffect& effect, std::span<const ObjectId> action_arguments,
                Visit&& visit) {
    binding_.assign(action_arguments.begin(), action_arguments.end());
    binding_.resize(action_arguments.size() + effect.variables.size());
    assign(effect, action_arguments.size(), 0, visit);
  }

 private:
  template <class Visit>
  void assign(const LiftedConditionalEffect& effect, std::size_t base, std::size_t k, Visit& visit) {
    if (k == effect.variables.size()) {
      if (static_part_holds(effect.condition)) visit(static_cast<const ObjectId*>(binding_.data()));
      return;
    }
    for (ObjectId object : effect.variables[k].objects) {
      binding_[base + k] = object;
      assign(effect, base, k + 1, visit);
    }
  }

  bool static_part_holds(const LiftedCondition& condition) const {
    const ObjectId* b = binding_.data();
    for (const auto& [x, y] : condition.equal)
      if (term_value(x, b) != term_value(y, b)) return false;
    for (const auto& [x, y] : condition.not_equal)
      if (term_value(x, b) == term_value(y, b)) return false;
    for (const auto& atom : condition.positive)
      if (!task_.predicates[atom.predicate].fluent && !is_true_(atom, b)) return false;
    for (const auto& atom : condition.negative)
      if (!task_.predicates[atom.predicate].fluent && is_true_(atom, b)) return false;
    return true;
  }

  const LiftedTask& task_;
  StaticTest is_true_;
  std::vector<ObjectId> binding_;
};

}  // namespace lookahead::planner::grounding
