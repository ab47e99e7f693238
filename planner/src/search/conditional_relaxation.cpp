#include "conditional_relaxation.hpp"

#include <algorithm>
#include <stdexcept>

#include "ff.hpp"
#include "hadd.hpp"
#include "hmax.hpp"

namespace lookahead::planner::detail {

namespace {

// Axioms as free operators from their positive body to their head. Negated body literals are
// dropped (Fast Downward's relaxation does the same): the relaxed value stays admissible
// because only preconditions are removed. They are no steps of plans: origin kNoOrigin.
void add_relaxed_axioms(const GroundTask& task, GroundTask& view, std::vector<OperatorId>& origin) {
  for (const auto& axiom : task.axioms) {
    GroundOperator relaxed;
    relaxed.name = task.fact_names[axiom.head];
    relaxed.preconditions = axiom.body;
    relaxed.add_effects.push_back(axiom.head);
    relaxed.cost = 0;
    view.operators.push_back(std::move(relaxed));
    origin.push_back(kNoOrigin);
  }
  view.axioms.clear();
}

}  // namespace

GroundTask relaxed_strips_view(const GroundTask& task, std::vector<OperatorId>& origin) {
  GroundTask view = task;
  origin.clear();
  for (OperatorId o = 0; o < task.operators.size(); ++o) {
    origin.push_back(o);
    view.operators[o].conditional_effects.clear();
  }
  for (OperatorId o = 0; o < task.operators.size(); ++o) {
    const GroundOperator& op = task.operators[o];
    for (const auto& effect : op.conditional_effects) {
      if (effect.add_effects.empty()) continue;  // nothing in the relaxation
      GroundOperator relaxed;
      relaxed.name = op.name;
      relaxed.schema = op.schema;
      relaxed.arguments = op.arguments;
      std::vector<FactId> pre(op.preconditions.begin(), op.preconditions.end());
      pre.insert(pre.end(), effect.conditions.begin(), effect.conditions.end());
      std::sort(pre.begin(), pre.end());
      pre.erase(std::unique(pre.begin(), pre.end()), pre.end());
      relaxed.preconditions = pre;
      relaxed.negative_preconditions = op.negative_preconditions;
      relaxed.add_effects = effect.add_effects;
      relaxed.cost = op.cost;
      view.operators.push_back(std::move(relaxed));
      origin.push_back(o);
    }
  }
  add_relaxed_axioms(task, view, origin);
  return view;
}

namespace {

std::unique_ptr<Heuristic> make_inner(HeuristicKind kind, const GroundTask& view) {
  switch (kind) {
    case HeuristicKind::HMax: return std::make_unique<HMaxHeuristic>(view);
    case HeuristicKind::HAdd: return std::make_unique<HAddHeuristic>(view);
    case HeuristicKind::FF: return std::make_unique<FFHeuristic>(view);
    default: break;
  }
  throw std::invalid_argument("conditional effects: only hmax, hadd and ff relax them");
}

}  // namespace

ConditionalRelaxationHeuristic::ConditionalRelaxationHeuristic(const GroundTask& task,
                                                               HeuristicKind kind)
    : view_(relaxed_strips_view(task, origin_)),
      inner_(make_inner(kind, view_)),
      seen_(task.operators.size(), 0) {}

Cost ConditionalRelaxationHeuristic::evaluate(const std::uint64_t* fact_bits,
                                              std::vector<OperatorId>* preferred) {
  if (!preferred) return inner_->evaluate(fact_bits, nullptr);
  view_preferred_.clear();
  const Cost h = inner_->evaluate(fact_bits, &view_preferred_);
  for (OperatorId op : view_preferred_) {
    const OperatorId o = origin_[op];
    if (o == kNoOrigin || seen_[o]) continue;
    seen_[o] = 1;
    preferred->push_back(o);
  }
  for (OperatorId op : view_preferred_) {
    if (origin_[op] != kNoOrigin) seen_[origin_[op]] = 0;
  }
  return h;
}

}  // namespace lookahead::planner::detail
