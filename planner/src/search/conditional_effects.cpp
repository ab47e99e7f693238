// Conditional effects in successor generation (see successor_generator.hpp): every effect
// whose conditions hold in the old state fires; the operator's and the fired effects'
// deletes are applied first, then all adds, so an atom both deleted and added stays true.

#include <stdexcept>

#include "lookahead/planner/search/state.hpp"
#include "lookahead/planner/search/successor_generator.hpp"

namespace lookahead::planner {

void OperatorEffects::add_conditional_effects(const GroundTask& task) {
  auto append = [&](const FactList& facts) {
    for (FactId f : facts) {
      if (f >= task.num_facts()) throw std::invalid_argument("conditional effect out of range");
      cond_facts_.push_back(f);
    }
    return static_cast<std::uint32_t>(facts.size());
  };
  cond_op_begin_.reserve(task.operators.size() + 1);
  for (const auto& op : task.operators) {
    cond_op_begin_.push_back(static_cast<std::uint32_t>(conditional_.size()));
    for (const auto& effect : op.conditional_effects) {
      ConditionalEffect flat{static_cast<std::uint32_t>(cond_facts_.size()), 0, 0, 0, 0};
      flat.conditions = append(effect.conditions);
      flat.negative_conditions = append(effect.negative_conditions);
      flat.adds = append(effect.add_effects);
      flat.deletes = append(effect.delete_effects);
      conditional_.push_back(flat);
    }
  }
  cond_op_begin_.push_back(static_cast<std::uint32_t>(conditional_.size()));
}

void OperatorEffects::apply_conditional(OperatorId op, std::uint64_t* fact_bits) const {
  auto set = [&](FactId f) { fact_bits[f >> 6] |= std::uint64_t{1} << (f & 63); };
  auto clear = [&](FactId f) { fact_bits[f >> 6] &= ~(std::uint64_t{1} << (f & 63)); };
  fired_.clear();
  for (std::uint32_t e = cond_op_begin_[op]; e < cond_op_begin_[op + 1]; ++e) {
    const ConditionalEffect& effect = conditional_[e];
    const FactId* facts = cond_facts_.data() + effect.begin;
    bool holds = true;
    for (std::uint32_t k = 0; k < effect.conditions && holds; ++k) holds = test_fact(fact_bits, facts[k]);
    facts += effect.conditions;
    for (std::uint32_t k = 0; k < effect.negative_conditions && holds; ++k) {
      holds = !test_fact(fact_bits, facts[k]);
    }
    if (holds) fired_.push_back(e);
  }
  for (std::uint32_t i = del_begin_[op]; i < del_begin_[op + 1]; ++i) clear(del_[i]);
  for (std::uint32_t e : fired_) {
    const ConditionalEffect& effect = conditional_[e];
    const FactId* deletes = cond_facts_.data() + effect.begin + effect.conditions +
                            effect.negative_conditions + effect.adds;
    for (std::uint32_t k = 0; k < effect.deletes; ++k) clear(deletes[k]);
  }
  for (std::uint32_t i = add_begin_[op]; i < add_begin_[op + 1]; ++i) set(add_[i]);
  for (std::uint32_t e : fired_) {
    const ConditionalEffect& effect = conditional_[e];
    const FactId* adds =
        cond_facts_.data() + effect.begin + effect.conditions + effect.negative_conditions;
    for (std::uint32_t k = 0; k < effect.adds; ++k) set(adds[k]);
  }
}

void OperatorEffects::apply_general(OperatorId op, std::uint64_t* fact_bits) const {
  if (conditional_.empty()) {
    apply_strips(op, fact_bits);
  } else {
    apply_conditional(op, fact_bits);
  }
  evaluate_axioms(fact_bits);
}

}  // namespace lookahead::planner
