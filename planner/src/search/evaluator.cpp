#include "evaluator.hpp"

#include <stdexcept>

namespace lookahead::planner::detail {

Evaluator::Evaluator(const GroundTask& task, HeuristicKind kind, bool want_preferred,
                     SearchStatistics& stats)
    : heuristic_(make_heuristic(kind, task)),
      preferred_(want_preferred && heuristic_->provides_preferred()),
      stats_(stats) {}

Cost Evaluator::evaluate_with_preferred(StateId id, StateView state) {
  scratch_.clear();
  const Cost h = heuristic_->evaluate(state.bits(), &scratch_);
  if (pool_.size() + scratch_.size() > 0xffffffffu)
    throw std::length_error("search: too many preferred operators stored");
  slices_.ensure(std::size_t{id} + 1);
  slices_[id] = Slice{static_cast<std::uint32_t>(pool_.size()),
                      static_cast<std::uint32_t>(scratch_.size())};
  pool_.insert(pool_.end(), scratch_.begin(), scratch_.end());
  return h;
}

}  // namespace lookahead::planner::detail
