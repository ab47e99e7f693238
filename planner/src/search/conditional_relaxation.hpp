#pragma once
// hmax, hadd and FF on a task with conditional effects or axioms: they run on a STRIPS view of its
// delete relaxation in which each conditional effect is an operator of its own, with the
// operator's preconditions plus the effect's conditions, the effect's adds and the
// operator's cost (negative conditions and deletes are dropped, as negative preconditions
// and deletes are). Achieving a fact through an effect costs what it costs in the
// relaxation of the real operator, so hmax stays admissible. Preferred operators of the
// view are mapped back to the operators they come from.
//
// Exceptions: the constructor throws std::invalid_argument for a heuristic other than hmax,
//  hadd and FF.

#include <memory>
#include <vector>

#include "lookahead/planner/search/heuristic.hpp"

namespace lookahead::planner::detail {

// Axioms of derived predicates join the view as operators of cost 0 (their positive body as
// preconditions, their head as add effect); they come from no task operator.
inline constexpr OperatorId kNoOrigin = 0xffffffffu;

// The view; origin[k] is the task operator that view operator k comes from, or kNoOrigin.
GroundTask relaxed_strips_view(const GroundTask& task, std::vector<OperatorId>& origin);

class ConditionalRelaxationHeuristic final : public Heuristic {
 public:
  ConditionalRelaxationHeuristic(const GroundTask& task, HeuristicKind kind);
  Cost evaluate(const std::uint64_t* fact_bits, std::vector<OperatorId>* preferred) override;
  bool provides_preferred() const override { return inner_->provides_preferred(); }
  bool admissible() const override { return inner_->admissible(); }

 private:
  std::vector<OperatorId> origin_;
  GroundTask view_;  // before inner_, which refers to it
  std::unique_ptr<Heuristic> inner_;
  std::vector<OperatorId> view_preferred_;
  std::vector<char> seen_;  // by task operator, while mapping preferred operators back
};

}  // namespace lookahead::planner::detail
