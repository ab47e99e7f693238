#pragma once
// Successor generation: which operators are applicable in a state, and applying one.
//
// A match tree (Fast Downward's successor generator for binary variables): every operator's
// conditions are sorted (fact, polarity) pairs, positive preconditions and negative ones
// alike. A node tests one fact; operators whose next condition is "fact true" go to the
// true child, "fact false" to the false child, and operators that do not mention the fact
// to the don't-care child. Operators with no condition left sit in the node. A query walks
// the true or false child (whichever the state selects) and always the don't-care child,
// so it touches only the part of the tree consistent with the state: sub-linear in the
// number of operators on typical tasks.
//
// Exceptions: the constructor throws std::invalid_argument for an operator whose facts are out
//  of range or whose cost is negative; queries throw nothing.

#include <cstdint>
#include <memory>
#include <vector>

#include "lookahead/planner/ground_task.hpp"
#include "lookahead/planner/search/axiom_evaluator.hpp"

namespace lookahead::planner {

class SuccessorGenerator {
 public:
  explicit SuccessorGenerator(const GroundTask& task);

  // Appends the applicable operators (in increasing id order per node, tree order overall).
  void applicable(const std::uint64_t* fact_bits, std::vector<OperatorId>& out) const;
  std::size_t num_nodes() const { return nodes_.size(); }

 private:
  struct Node {
    FactId fact;
    std::int32_t if_true;    // -1: none
    std::int32_t if_false;   // -1: none
    std::int32_t dont_care;  // -1: none
    std::uint32_t ops_begin;
    std::uint32_t ops_end;
  };
  static_assert(sizeof(Node) == 24);
  struct Condition {
    FactId fact;
    bool value;
  };
  std::int32_t build(std::vector<std::uint32_t>& ops, std::size_t begin, std::size_t end,
                     std::size_t depth);

  // Per operator, only during build: its conditions are cond_[cond_begin_[o], cond_begin_[o+1]).
  std::vector<Condition> cond_;
  std::vector<std::uint32_t> cond_begin_;
  std::size_t cond_size(std::uint32_t o) const { return cond_begin_[o + 1] - cond_begin_[o]; }
  const Condition& cond(std::uint32_t o, std::size_t i) const { return cond_[cond_begin_[o] + i]; }
  std::vector<Node> nodes_;
  std::vector<OperatorId> ops_;
  std::int32_t root_ = -1;
};

// Applies an operator to a fact bitset in place: deletes first, then adds. Conditional
// effects (conditional_effects.cpp) are tested on the old state and their deletes and adds
// join the operator's; then, on a task with axioms, the derived facts of the new state are
// evaluated (axiom_evaluator.hpp). A STRIPS task never leaves the loops of apply_strips.
class OperatorEffects {
 public:
  explicit OperatorEffects(const GroundTask& task);
  void apply(OperatorId op, std::uint64_t* fact_bits) const {
    if (!plain_strips_) [[unlikely]] {
      apply_general(op, fact_bits);
      return;
    }
    apply_strips(op, fact_bits);
  }
  // Sets the derived facts of a state from its basic ones (nothing without axioms); apply()
  // does it for every successor, the caller for a state that comes from elsewhere.
  void evaluate_axioms(std::uint64_t* fact_bits) const {
    if (axioms_) axioms_->evaluate(fact_bits);
  }
  // Full applicability test (positive and negative preconditions); for validation.
  bool applicable(OperatorId op, const std::uint64_t* fact_bits) const;
  Cost cost(OperatorId op) const { return costs_[op]; }

 private:
  void apply_strips(OperatorId op, std::uint64_t* fact_bits) const {
    for (std::uint32_t i = del_begin_[op], e = del_begin_[op + 1]; i < e; ++i) {
      const FactId f = del_[i];
      fact_bits[f >> 6] &= ~(std::uint64_t{1} << (f & 63));
    }
    for (std::uint32_t i = add_begin_[op], e = add_begin_[op + 1]; i < e; ++i) {
      const FactId f = add_[i];
      fact_bits[f >> 6] |= std::uint64_t{1} << (f & 63);
    }
  }
  // Conditional effects and/or axioms: out of line, so the STRIPS path stays as it was.
  void apply_general(OperatorId op, std::uint64_t* fact_bits) const;

  bool plain_strips_ = true;                      // no conditional effects and no axioms
  std::shared_ptr<const AxiomEvaluator> axioms_;  // null without axioms
  std::vector<std::uint32_t> del_begin_, add_begin_, pre_begin_, neg_begin_;
  std::vector<FactId> del_, add_, pre_, neg_;
  std::vector<Cost> costs_;

  // Conditional effects, flat: operator o's are effects [cond_op_begin_[o], cond_op_begin_[o+1])
  // and effect e's facts are cond_facts_[cond_[e].begin ...] in the order conditions, negative
  // conditions, adds, deletes. All empty when no operator has conditional effects.
  struct ConditionalEffect {
    std::uint32_t begin, conditions, negative_conditions, adds, deletes;
  };
  void add_conditional_effects(const GroundTask& task);
  void apply_conditional(OperatorId op, std::uint64_t* fact_bits) const;
  std::vector<std::uint32_t> cond_op_begin_;
  std::vector<ConditionalEffect> conditional_;
  std::vector<FactId> cond_facts_;
  mutable std::vector<std::uint32_t> fired_;  // scratch of apply_conditional
};

}  // namespace lookahead::planner
